// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_10_SKELETON_PART_BOUNDARIES_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_10_SKELETON_PART_BOUNDARIES_H

// Where the parts of a decomposition meet: the mesh edges between faces of two parts,
// grouped into connected curves, one per place the two parts touch (a handle meets its
// cup twice), each with its length-weighted centroid. The skeleton joins the axes of two
// parts once per such curve.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/Union_find.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

struct Part_boundary
{
  std::size_t first_part = 0;   // the smaller part id
  std::size_t second_part = 0;  // the larger
  Vec3 centroid{0., 0., 0.};
  double length = 0.;
};

struct Boundary_edge
{
  std::size_t source = 0, target = 0;  // vertex indices
  Vec3 midpoint{0., 0., 0.};
  double length = 0.;
};

// Groups the edges of one pair of parts into connected curves, in the order of their
// first edge.
inline std::vector<Part_boundary> connected_curves(std::size_t first, std::size_t second,
                                                   const std::vector<Boundary_edge>& edges)
{
  std::map<std::size_t, std::size_t> local;  // vertex index -> index among these edges' vertices
  for (const Boundary_edge& e : edges) {
    local.emplace(e.source, local.size());
    local.emplace(e.target, local.size());
  }
  Union_find curves(local.size());
  for (const Boundary_edge& e : edges) curves.unite(local[e.source], local[e.target]);
  std::map<std::size_t, std::size_t> curve_of_root;
  std::vector<Part_boundary> result;
  std::vector<Vec3> weighted;
  for (const Boundary_edge& e : edges) {
    const auto [it, is_new] = curve_of_root.emplace(curves.find(local[e.source]), result.size());
    if (is_new) {
      result.push_back({first, second, {0., 0., 0.}, 0.});
      weighted.push_back({0., 0., 0.});
    }
    Part_boundary& curve = result[it->second];
    weighted[it->second] = add(weighted[it->second], scale(e.midpoint, e.length));
    curve.length += e.length;
  }
  for (std::size_t c = 0; c < result.size(); ++c)
    result[c].centroid = result[c].length > 0. ? scale(weighted[c], 1. / result[c].length) : edges.front().midpoint;
  return result;
}

// Every place two parts touch, ordered by the pair of parts, then by first edge.
// `part_of(f)` is the part of face `f`; `vertex_index(v)` an index of vertex `v`.
template <class TriangleMesh, class VertexPointMap, class PartOf, class VertexIndex>
std::vector<Part_boundary> part_boundaries(const TriangleMesh& tm, const VertexPointMap& vpm, const PartOf& part_of,
                                           const VertexIndex& vertex_index)
{
  using Graph_traits = boost::graph_traits<TriangleMesh>;
  std::map<std::pair<std::size_t, std::size_t>, std::vector<Boundary_edge>> edges_of_pair;
  for (auto e : edges(tm)) {
    const auto h = halfedge(e, tm);
    const auto f = face(h, tm), g = face(opposite(h, tm), tm);
    if (f == Graph_traits::null_face() || g == Graph_traits::null_face()) continue;
    const std::size_t a = part_of(f), b = part_of(g);
    if (a == b) continue;
    const Vec3 p = to_array(get(vpm, source(h, tm))), q = to_array(get(vpm, target(h, tm)));
    edges_of_pair[{std::min(a, b), std::max(a, b)}].push_back(
        {vertex_index(source(h, tm)), vertex_index(target(h, tm)), lerp(p, q, 0.5), norm(sub(q, p))});
  }
  std::vector<Part_boundary> boundaries;
  for (const auto& [pair, edges] : edges_of_pair)
    for (const Part_boundary& curve : connected_curves(pair.first, pair.second, edges)) boundaries.push_back(curve);
  return boundaries;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_10_SKELETON_PART_BOUNDARIES_H
