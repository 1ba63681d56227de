// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_CROSS_SECTION_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_CROSS_SECTION_H

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {

/*!
\ingroup PkgGeneralizedCylinderDecompositionRef

A profile of a generalized cylinder at one point of its axis: the polyline cut by the
plane through `axis_point` orthogonal to `axis_direction`.

The points are expected to lie in that plane; a closed profile may turn either way
about the axis (the measure orients it).

\tparam GeomTraits a model of `GeneralizedCylinderDecompositionTraits`
*/
template <class GeomTraits>
struct Cross_section
{
  /// the point type
  using Point_3 = typename GeomTraits::Point_3;
  /// the vector type
  using Vector_3 = typename GeomTraits::Vector_3;

  /// the point of the axis
  Point_3 axis_point;
  /// the tangent of the axis there, the normal of the cutting plane (need not be unit)
  Vector_3 axis_direction;
  /// the vertices of the profile polyline
  std::vector<Point_3> points;
  /// whether the polyline is closed
  bool closed = true;
  /// which wall around the axis point the profile is, counted from the innermost closed
  /// profile that encloses it (0): the outer wall of a hollow part is 1 (see
  /// `Profile_slicer::profile_of_wall()`)
  std::size_t wall = 0;
};

}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_CROSS_SECTION_H
