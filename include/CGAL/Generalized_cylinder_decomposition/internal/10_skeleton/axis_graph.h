// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_10_SKELETON_AXIS_GRAPH_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_10_SKELETON_AXIS_GRAPH_H

// Paper section 6, curve skeleton extraction: the axes of the parts, joined where the
// parts meet, then smoothed.
//
// Where two parts touch, each is anchored at the point of its axis nearest to the
// centroid of the curve where they touch, and the anchors are joined. For an axis that
// ends there (a limb on a body, two parts of one chain) that is the paper's rule, an end
// joined to the nearest point of the other axis; it also joins two axes that cross. A
// part with no axis (a joint, or a region no cylinder describes) is one vertex, at the
// centroid of the curves around it, so that the axes around a joint meet at a junction.
// Joins are made shortest first, and a join is left out when the skeleton already links
// its two anchors by a path at most twice as long: around a joint where three parts meet
// pairwise, the third join would only close a small triangle. A handle's second join is
// kept, its path through the handle being much longer. Every pair of touching parts gets
// a join or already has a path, so each connected component of the mesh gets one
// connected skeleton.

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/10_skeleton/part_boundaries.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

struct Axis_graph
{
  std::vector<Vec3> points;
  std::vector<std::size_t> part_of_vertex;
  std::vector<std::vector<std::size_t>> neighbours;

  std::size_t add_vertex(const Vec3& p, std::size_t part)
  {
    points.push_back(p);
    part_of_vertex.push_back(part);
    neighbours.emplace_back();
    return points.size() - 1;
  }
  void add_edge(std::size_t a, std::size_t b)
  {
    neighbours[a].push_back(b);
    neighbours[b].push_back(a);
  }
  // whether a path from `a` to `b` at most `bound` long exists (Dijkstra cut at `bound`)
  bool has_path_within(std::size_t a, std::size_t b, double bound) const
  {
    std::vector<double> distance(points.size(), std::numeric_limits<double>::infinity());
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    distance[a] = 0.;
    queue.push({0., a});
    while (!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if (v == b) return true;
      if (d > distance[v]) continue;
      for (std::size_t w : neighbours[v]) {
        const double dw = d + norm(sub(points[w], points[v]));
        if (dw <= bound && dw < distance[w]) {
          distance[w] = dw;
          queue.push({dw, w});
        }
      }
    }
    return false;
  }
};

// The part's description for the skeleton: its axis, or no axis and the point that stands
// for it (used only when no curve touches it).
struct Part_axis
{
  std::vector<Vec3> axis;
  Vec3 centroid{0., 0., 0.};
  bool has_faces = false;
};

// Where an anchor lies on an axis polyline: on segment `segment` at parameter `t`.
struct Axis_position
{
  std::size_t segment = 0;
  double t = 0.;
  Vec3 point{0., 0., 0.};
};

inline Axis_position nearest_on_polyline(const std::vector<Vec3>& polyline, const Vec3& p)
{
  Axis_position best{0, 0., polyline.front()};
  double best_distance = norm(sub(p, polyline.front()));
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    const Vec3 ab = sub(polyline[i + 1], polyline[i]);
    const double length2 = dot(ab, ab);
    const double t = length2 > 0. ? std::clamp(dot(sub(p, polyline[i]), ab) / length2, 0., 1.) : 0.;
    const Vec3 q = add(polyline[i], scale(ab, t));
    const double d = norm(sub(p, q));
    if (d < best_distance) {
      best_distance = d;
      best = {i, t, q};
    }
  }
  return best;
}

inline std::vector<Vec3> without_repeated_points(const std::vector<Vec3>& polyline)
{
  std::vector<Vec3> result;
  for (const Vec3& p : polyline)
    if (result.empty() || norm(sub(p, result.back())) > 0.) result.push_back(p);
  return result;
}

// The vertices of one part: its axis points with the anchors inserted where they fall;
// an anchor within `snap` of an axis point is that point. Returns the vertex of each anchor.
inline std::vector<std::size_t> add_part_axis(Axis_graph& graph, std::size_t part, const std::vector<Vec3>& axis,
                                              const std::vector<Axis_position>& anchors, double snap)
{
  std::vector<std::size_t> order(anchors.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::make_pair(anchors[a].segment, anchors[a].t) < std::make_pair(anchors[b].segment, anchors[b].t);
  });
  std::vector<std::size_t> vertex_of_anchor(anchors.size());
  std::size_t previous = graph.add_vertex(axis[0], part);
  std::size_t next_anchor = 0;
  const auto place_anchors_before = [&](std::size_t segment_end) {
    // anchors on the segment ending at axis point `segment_end`, before that point
    while (next_anchor < order.size() && anchors[order[next_anchor]].segment + 1 == segment_end) {
      const Axis_position& anchor = anchors[order[next_anchor]];
      if (norm(sub(anchor.point, axis[segment_end])) <= snap) break;
      if (norm(sub(anchor.point, graph.points[previous])) > snap) {
        const std::size_t v = graph.add_vertex(anchor.point, part);
        graph.add_edge(previous, v);
        previous = v;
      }
      vertex_of_anchor[order[next_anchor++]] = previous;
    }
  };
  for (std::size_t i = 1; i < axis.size(); ++i) {
    place_anchors_before(i);
    const std::size_t v = graph.add_vertex(axis[i], part);
    graph.add_edge(previous, v);
    previous = v;
    while (next_anchor < order.size() && anchors[order[next_anchor]].segment + 1 == i)
      vertex_of_anchor[order[next_anchor++]] = previous;  // snapped to axis point i
  }
  while (next_anchor < order.size()) vertex_of_anchor[order[next_anchor++]] = previous;  // a one-point axis
  return vertex_of_anchor;
}

struct Join
{
  std::size_t first = 0, second = 0;
  double length = 0.;
};

// The joined axes of the parts; `snap` is the distance under which two anchors are one.
inline Axis_graph joined_axes(const std::vector<Part_axis>& parts, const std::vector<Part_boundary>& boundaries,
                              double snap)
{
  const std::size_t part_count = parts.size();
  std::vector<Vec3> centre_sum(part_count, Vec3{0., 0., 0.});
  std::vector<double> centre_weight(part_count, 0.);
  for (const Part_boundary& b : boundaries)
    for (std::size_t p : {b.first_part, b.second_part}) {
      centre_sum[p] = add(centre_sum[p], scale(b.centroid, b.length));
      centre_weight[p] += b.length;
    }

  // anchors[p]: the positions on part p's axis, one per boundary of p, in boundary order
  std::vector<std::vector<Axis_position>> anchors(part_count);
  std::vector<std::vector<std::size_t>> anchor_boundary(part_count);
  std::vector<std::vector<Vec3>> axes(part_count);
  for (std::size_t p = 0; p < part_count; ++p) axes[p] = without_repeated_points(parts[p].axis);
  for (std::size_t b = 0; b < boundaries.size(); ++b)
    for (std::size_t p : {boundaries[b].first_part, boundaries[b].second_part})
      if (!axes[p].empty()) {
        anchors[p].push_back(nearest_on_polyline(axes[p], boundaries[b].centroid));
        anchor_boundary[p].push_back(b);
      }

  Axis_graph graph;
  // vertex_at[b] = {anchor vertex on the first part, on the second}
  std::vector<std::array<std::size_t, 2>> vertex_at(boundaries.size());
  for (std::size_t p = 0; p < part_count; ++p) {
    if (!parts[p].has_faces) continue;
    std::vector<std::size_t> anchor_vertices;
    if (axes[p].empty()) {
      const Vec3 centre = centre_weight[p] > 0. ? scale(centre_sum[p], 1. / centre_weight[p]) : parts[p].centroid;
      const std::size_t hub = graph.add_vertex(centre, p);
      for (std::size_t b = 0; b < boundaries.size(); ++b)
        if (boundaries[b].first_part == p || boundaries[b].second_part == p)
          vertex_at[b][boundaries[b].first_part == p ? 0 : 1] = hub;
      continue;
    }
    anchor_vertices = add_part_axis(graph, p, axes[p], anchors[p], snap);
    for (std::size_t k = 0; k < anchor_vertices.size(); ++k) {
      const Part_boundary& b = boundaries[anchor_boundary[p][k]];
      vertex_at[anchor_boundary[p][k]][b.first_part == p ? 0 : 1] = anchor_vertices[k];
    }
  }

  std::vector<Join> joins;
  for (std::size_t b = 0; b < boundaries.size(); ++b) {
    const auto [u, w] = vertex_at[b];
    joins.push_back({u, w, norm(sub(graph.points[u], graph.points[w]))});
  }
  std::stable_sort(joins.begin(), joins.end(), [](const Join& a, const Join& b) { return a.length < b.length; });
  for (const Join& join : joins) {
    if (join.first == join.second) continue;
    if (graph.has_path_within(join.first, join.second, 2. * join.length + snap)) continue;
    graph.add_edge(join.first, join.second);
  }
  return graph;
}

// `iterations` rounds of Laplacian smoothing of the vertices with two neighbours; ends
// and junctions stay where they are.
inline void smooth(Axis_graph& graph, std::size_t iterations)
{
  for (std::size_t round = 0; round < iterations; ++round) {
    std::vector<Vec3> smoothed = graph.points;
    for (std::size_t v = 0; v < graph.points.size(); ++v) {
      const auto& n = graph.neighbours[v];
      if (n.size() != 2) continue;
      smoothed[v] = add(scale(graph.points[v], 0.5), scale(add(graph.points[n[0]], graph.points[n[1]]), 0.25));
    }
    graph.points = std::move(smoothed);
  }
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_10_SKELETON_AXIS_GRAPH_H
