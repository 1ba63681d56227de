// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_APPROXIMATION_ERRORS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_APPROXIMATION_ERRORS_H

namespace CGAL {
namespace Generalized_cylinder_decomposition {

/*!
\ingroup PkgGeneralizedCylinderDecompositionRef

How far an approximation is from the original surface, as the paper's Table 2 (after
Thiery et al. 2013) reports it: in percent of the length of the original's bounding-box
diagonal. Filled by `measure_approximation_errors()`.
*/
struct Approximation_errors
{
  double hausdorff = 0.;                    ///< `H`, the symmetric Hausdorff distance
  double mean_original_to_approximation = 0.;  ///< `M12`, the mean distance from the original to the approximation
  double mean_approximation_to_original = 0.;  ///< `M21`, the mean distance from the approximation to the original
};

}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_APPROXIMATION_ERRORS_H
