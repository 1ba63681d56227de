// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_CURVE_SKELETON_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_CURVE_SKELETON_H

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {

/*!
\ingroup PkgGeneralizedCylinderDecompositionRef

What a vertex of a `Curve_skeleton` holds: its point and the mesh vertices it stands
for, with the same member names as the vertices of CGAL's
`Mean_curvature_flow_skeletonization::Skeleton`.

\tparam TriangleMesh the mesh the skeleton was extracted from
\tparam Point the point type
*/
template <class TriangleMesh, class Point>
struct Curve_skeleton_vertex
{
  /// the mesh's vertex descriptor
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// the point of the skeleton vertex
  Point point;
  /// the mesh vertices nearest to this skeleton vertex among those of its part
  std::vector<vertex_descriptor> vertices;
};

/*!
\ingroup PkgGeneralizedCylinderDecompositionRef

A curve skeleton: an undirected graph whose vertices carry a `Curve_skeleton_vertex`.
It is the same `boost::adjacency_list` as CGAL's
`Mean_curvature_flow_skeletonization<TriangleMesh>::Skeleton`, so that code written for
those skeletons takes it, and `extract_curve_skeleton()` writes into either.

\tparam TriangleMesh the mesh the skeleton was extracted from
\tparam Point the point type
*/
template <class TriangleMesh, class Point>
using Curve_skeleton = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS,
                                             Curve_skeleton_vertex<TriangleMesh, Point>>;

/*!
\ingroup PkgGeneralizedCylinderDecompositionRef

returns the branches of a skeleton graph: its maximal paths whose inner vertices have
two neighbours, each as the sequence of its vertices. A branch runs between two vertices
that are ends (one neighbour) or junctions (three or more); a cycle with no such vertex
is one branch whose first and last vertices are the same. A vertex with no neighbour is
a branch of one vertex. Branches come in the order of their first vertex, then of its
edges, so that the same graph gives the same branches.

\tparam SkeletonGraph a `boost::adjacency_list` with `boost::vecS` vertices, such as
        `Curve_skeleton` or `Mean_curvature_flow_skeletonization::Skeleton`
*/
template <class SkeletonGraph>
std::vector<std::vector<typename boost::graph_traits<SkeletonGraph>::vertex_descriptor>>
skeleton_branches(const SkeletonGraph& skeleton)
{
  using vertex_descriptor = typename boost::graph_traits<SkeletonGraph>::vertex_descriptor;
  const std::size_t count = num_vertices(skeleton);
  std::vector<std::vector<vertex_descriptor>> branches;
  std::vector<std::vector<bool>> walked(count);
  std::vector<std::vector<vertex_descriptor>> neighbours(count);
  for (vertex_descriptor v = 0; v < count; ++v) {
    for (auto [e, end] = out_edges(v, skeleton); e != end; ++e) neighbours[v].push_back(target(*e, skeleton));
    walked[v].assign(neighbours[v].size(), false);
  }
  // Marks the edge u-w walked from both of its ends.
  const auto mark = [&](vertex_descriptor u, vertex_descriptor w) {
    for (std::size_t k = 0; k < neighbours[u].size(); ++k)
      if (neighbours[u][k] == w && !walked[u][k]) {
        walked[u][k] = true;
        break;
      }
    for (std::size_t k = 0; k < neighbours[w].size(); ++k)
      if (neighbours[w][k] == u && !walked[w][k]) {
        walked[w][k] = true;
        break;
      }
  };
  const auto walk_from = [&](vertex_descriptor start, std::size_t k) {
    std::vector<vertex_descriptor> branch{start};
    vertex_descriptor previous = start, current = neighbours[start][k];
    mark(previous, current);
    branch.push_back(current);
    while (neighbours[current].size() == 2 && current != start) {
      std::size_t next = 0;
      while (next < 2 && walked[current][next]) ++next;
      if (next == 2) break;
      previous = current;
      current = neighbours[current][next];
      mark(previous, current);
      branch.push_back(current);
    }
    branches.push_back(std::move(branch));
  };
  for (vertex_descriptor v = 0; v < count; ++v) {
    if (neighbours[v].empty()) branches.push_back({v});
    if (neighbours[v].size() == 2) continue;
    for (std::size_t k = 0; k < neighbours[v].size(); ++k)
      if (!walked[v][k]) walk_from(v, k);
  }
  // what is left are cycles of vertices with two neighbours each
  for (vertex_descriptor v = 0; v < count; ++v)
    for (std::size_t k = 0; k < neighbours[v].size(); ++k)
      if (!walked[v][k]) walk_from(v, k);
  return branches;
}

}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_CURVE_SKELETON_H
