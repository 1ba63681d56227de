// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_2_CYLINDRICITY_STRAIGHTNESS_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_2_CYLINDRICITY_STRAIGHTNESS_H

// Paper section 3, equation (2): the straightness term Es: Douglas-Peucker on the axis
// polyline, each inserted control point adding its distance to the approximation.

#include <CGAL/Generalized_cylinder_decomposition/internal/2_cylindricity/recursive_insertion.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>

#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// `axis` in normalized units. Es = C + sum of the distances d_i of the inserted points,
// each d_i the largest distance of the axis to the current polyline, inserted while it
// exceeds `tolerance`. Computed in `insertion` (its `control`: the control points, sorted,
// both ends included) with `pending` as its stack, both reused from one call to the next.
inline double straightness_in(const std::vector<Vec3>& axis, double description_length, double tolerance,
                              Insertion& insertion, std::vector<std::pair<std::size_t, std::size_t>>& pending)
{
  insertion.control.clear();
  if (axis.empty()) return description_length;
  const auto worst_between = [&](std::size_t first, std::size_t last) {
    std::pair<std::size_t, double> worst{first, 0.};
    for (std::size_t i = first + 1; i < last; ++i) {
      const double d = std::sqrt(squared_distance_to_segment(axis[i], axis[first], axis[last]));
      if (d > worst.second) worst = {i, d};
    }
    return worst;
  };
  recursive_insertion_into(0, axis.size() - 1, tolerance, worst_between, Unbounded(), insertion, pending);
  return description_length + insertion.inserted_error;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_2_CYLINDRICITY_STRAIGHTNESS_H
