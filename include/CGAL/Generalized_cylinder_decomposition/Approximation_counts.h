// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_APPROXIMATION_COUNTS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_APPROXIMATION_COUNTS_H

#include <cstddef>

namespace CGAL {
namespace Generalized_cylinder_decomposition {

/*!
\ingroup PkgGeneralizedCylinderDecompositionRef

What `approximate_shape()` built, in the terms of the paper's Table 2: the number of
generalized cylinders `#G`, of profile curves `#P` and of profile control points `#C`.
*/
struct Approximation_counts
{
  std::size_t cylinders = 0;       ///< `#G`, the parts described by a swept surface
  std::size_t profiles = 0;        ///< `#P`, the profile curves, over all parts
  std::size_t control_points = 0;  ///< `#C`, the control points of the profile curves, over all parts
  /// the parts left out: without an axis (a joint, or a part the measure could not
  /// describe), or without two profiles along their axis
  std::size_t parts_left_out = 0;
  std::size_t requested_profiles = 0;        ///< the budget of profile curves asked for
  std::size_t requested_control_points = 0;  ///< the budget of control points asked for
};

}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_APPROXIMATION_COUNTS_H
