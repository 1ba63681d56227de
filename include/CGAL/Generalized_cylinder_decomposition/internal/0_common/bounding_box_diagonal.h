// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_BOUNDING_BOX_DIAGONAL_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_BOUNDING_BOX_DIAGONAL_H

// The length the package's parameters are in units of: the diagonal of the bounding box
// of a mesh's vertices (not finite when a coordinate is not).

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>

#include <algorithm>
#include <limits>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

template <class TriangleMesh, class VertexPointMap>
double bounding_box_diagonal(const TriangleMesh& tm, const VertexPointMap& vpm)
{
  constexpr double infinity = std::numeric_limits<double>::infinity();
  Vec3 low{infinity, infinity, infinity};
  Vec3 high = scale(low, -1.);
  for (auto v : vertices(tm)) {
    const Vec3 p = to_array(get(vpm, v));
    for (int k = 0; k < 3; ++k) {
      low[k] = std::min(low[k], p[k]);
      high[k] = std::max(high[k], p[k]);
    }
  }
  return norm(sub(high, low));
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_BOUNDING_BOX_DIAGONAL_H
