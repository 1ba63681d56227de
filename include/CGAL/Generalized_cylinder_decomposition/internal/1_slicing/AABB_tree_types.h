// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_1_SLICING_AABB_TREE_TYPES_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_1_SLICING_AABB_TREE_TYPES_H

// The AABB tree over the faces that finds where a profile starts: the one place that
// knows the names of its classes, which CGAL 6 renamed.

#include <CGAL/version.h>
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_tree.h>

#if CGAL_VERSION_NR >= 1060000000
#include <CGAL/AABB_traits_3.h>
#include <CGAL/AABB_triangle_primitive_3.h>
#else
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_triangle_primitive.h>
#endif

#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

template <class TriangleMesh, class VertexPointMap, class GeomTraits>
struct Face_tree_types
{
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, VertexPointMap>;
#if CGAL_VERSION_NR >= 1060000000
  using Traits = CGAL::AABB_traits_3<GeomTraits, Primitive>;
#else
  using Traits = CGAL::AABB_traits<GeomTraits, Primitive>;
#endif
  using Tree = CGAL::AABB_tree<Traits>;
};

// The tree of a range of triangles held in a std::vector.
template <class GeomTraits>
struct Triangle_tree_types
{
  using Triangles = std::vector<typename GeomTraits::Triangle_3>;
#if CGAL_VERSION_NR >= 1060000000
  using Primitive = CGAL::AABB_triangle_primitive_3<GeomTraits, typename Triangles::const_iterator>;
  using Traits = CGAL::AABB_traits_3<GeomTraits, Primitive>;
#else
  using Primitive = CGAL::AABB_triangle_primitive<GeomTraits, typename Triangles::const_iterator>;
  using Traits = CGAL::AABB_traits<GeomTraits, Primitive>;
#endif
  using Tree = CGAL::AABB_tree<Traits>;
};

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_1_SLICING_AABB_TREE_TYPES_H
