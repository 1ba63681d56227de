// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_BOUNDING_BOX_DIAGONAL_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_BOUNDING_BOX_DIAGONAL_H

// The length the package's parameters are in units of: the diagonal of the bounding box
// of a mesh's vertices (not finite when a coordinate is not).

#include <CGAL/Bbox_3.h>
#include <CGAL/number_utils.h>

#include <cmath>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

template <class TriangleMesh, class VertexPointMap>
double bounding_box_diagonal(const TriangleMesh& tm, const VertexPointMap& vpm)
{
  Bbox_3 box;
  for (auto v : vertices(tm)) box += get(vpm, v).bbox();
  return std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                   CGAL::square(box.zmax() - box.zmin()));
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_0_COMMON_BOUNDING_BOX_DIAGONAL_H
