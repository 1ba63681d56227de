// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_9_LABELS_BOUNDARY_REFINEMENT_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_9_LABELS_BOUNDARY_REFINEMENT_H

// Beyond the paper, which does no boundary optimization: the boundaries between the parts
// of an exact cover are moved by a graph cut (CGAL's alpha expansion) over the faces
// near them. The blocks of the cover follow the covers of the cylinders, whose edges are
// wherever the last profile of a cylinder happened to be cut; a person draws the boundary
// at the crease where the parts meet.
//
// - Data term: how badly each part describes a face: the face is taken to the plane of
//   the part's nearest dense profile (along the axis), where its distance to that profile
//   is the error of the swept surface, plus how much farther than half a section spacing
//   it had to travel (beyond the ends of the part, or across a gap between its profiles),
//   plus how squarely the face looks along the part's axis: a swept surface runs along
//   its axis, so its normals are across it, and a face whose normal runs along the axis
//   lies parallel to the profiles' planes, not on the surface swept through them. That
//   face is the top of a handle where it leaves a cup's wall, the plate around a peg, the
//   shoulder beside an arm: it is on the profiles of the part it is attached to only
//   because their planes cut through it. All in units of the part's own section spacing,
//   capped (a face that far is not described by it), times the face's area. A part the
//   measure could not describe costs the cap everywhere.
// - Smoothness term: the length of the edges cut, each weighted down where the edge is a
//   concave crease, so that the cut moves to where the surface folds inwards.
// - Only the faces within `rings` rings of a boundary may change part, and only to a part
//   found within `rings + 1` rings of them; the ring around them holds its parts.
// - The alpha expansion runs its moves one part at a time, each over the part's region:
//   the faces that may take that part and another. CGAL's alpha_expansion_graphcut
//   would build each move's max-flow over the whole band, where each face may take two
//   or three of the twenty parts a human's band holds; here a move is CGAL's alpha
//   expansion on two labels (keep the face's part, or take the moving one) over the
//   region alone, the faces around it held in their parts, which is the same move. A
//   part moves again when a face in or beside its region changed part, until none does.
//
// The max-flow is Boost's Boykov-Kolmogorov on an adjacency list, CGAL's default. Not
// CGAL 5.5's Alpha_expansion_MaxFlow_tag: its graph keeps the flow of the previous
// expansion move (MaxFlow::Graph::clear does not reset it), so every move after the first
// is rejected as no better, and only the first label ever grows. Not the compressed
// sparse row variant: it finds each reverse edge by scanning its source's out edges, the
// terminals' among them, which costs the square of the nodes (five times the time of the
// adjacency list on PSB model 361, with a band of 8 rings, for the same labels).

#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/mesh_faces.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/sorted_sets.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>

// GCC 12 reports maybe-uninitialized values inside the Boykov-Kolmogorov max-flow of
// Boost's adjacency lists, which CGAL's default alpha expansion runs on: the edge
// descriptors it flags are written before they are read.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <CGAL/boost/graph/alpha_expansion_graphcut.h>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#include <boost/graph/detail/adj_list_edge_iterator.hpp>
#include <boost/property_map/property_map.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/adjacency_list.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

struct Boundary_refinement_parameters
{
  /// whether the graph cut runs (the named parameter `boundary_refinement`); without, the
  /// parts are still cut at their steps and waists, as far as those are asked for
  bool graph_cut = true;
  /// the faces within this many rings of a part boundary may change part
  std::size_t rings = 12;
  /// the most passes of expansion moves over the parts: after the first, a part moves
  /// only if a face in or beside its region changed part
  std::size_t passes = 8;
  /// the weight of the cut length (in mean edge lengths) against the data term (in mean
  /// face areas times section spacings)
  double smoothness = 1.;
  /// a concave edge whose normals turn by this much (radians) or more costs 5% to cut
  double crease_angle = 3.14159265358979323846 / 3.;
  /// the most a face costs, in section spacings: a face that far from a part's profiles is
  /// not described by it
  double distance_cap = 2.;
  /// what a face costs in a part, in section spacings, for the cosine of the angle between
  /// its normal and the part's axis (see the data term): at this weight, a face turned
  /// 30 degrees from the part's swept surface costs the cap
  double alignment_weight = 4.;
};

// What the data term needs of a part: its dense profiles, each with its axis point and
// direction, the points of profile k being points[begin[k] .. begin[k + 1]), and their
// spacing.
struct Part_profiles
{
  std::vector<Vec3> points;
  std::vector<Vec3> axis_points, directions;
  std::vector<std::size_t> begin;  // one more than there are profiles
  double spacing = 0.;             // 0 for a part the measure could not describe
};

// The profile of `part` whose axis point is nearest to `point`, among those `skipped`
// (if given) does not mark; 0 for a part of none.
inline std::size_t nearest_profile(const Part_profiles& part, const Vec3& point,
                                   const std::vector<bool>* skipped = nullptr)
{
  std::size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < part.axis_points.size(); ++k) {
    if (skipped && (*skipped)[k]) continue;
    const Vec3 d = sub(point, part.axis_points[k]);
    if (dot(d, d) < best) {
      best = dot(d, d);
      nearest = k;
    }
  }
  return nearest;
}

template <class TriangleMesh, class VertexPointMap, class FaceIndexMap>
class Boundary_refinement
{
  struct Node { std::vector<double> costs; std::size_t label = 0; };
  struct Link { double cost = 0.; };
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, Node, Link>;

public:
  Boundary_refinement(const TriangleMesh& tm, const VertexPointMap& vpm, const FaceIndexMap& face_index,
                      const std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>& face_list,
                      const std::vector<std::vector<std::size_t>>& neighbours, const std::vector<double>& area,
                      const std::vector<Vec3>& centroid, const std::vector<Vec3>& normal,
                      const Boundary_refinement_parameters& parameters)
    : tm_(tm), vpm_(vpm), face_index_(face_index), face_list_(face_list), neighbours_(neighbours), area_(area),
      centroid_(centroid), normal_(normal), parameters_(parameters), mean_area_(mean_of(area)),
      mean_edge_length_(edge_length_mean())
  {}

  // Moves the boundaries of `face_part` (a part per face index, ids 0 .. parts.size() - 1).
  void refine(std::vector<std::size_t>& face_part, const std::vector<Part_profiles>& parts) const
  {
    if (parts.size() < 2) return;
    const std::vector<std::size_t> initial = face_part;
    const std::vector<std::size_t> depth = ring_depths(initial);
    const std::vector<std::vector<std::size_t>> labels = nearby_parts(initial, depth);  // none: off the band
    const std::vector<std::vector<std::size_t>> regions = part_regions(labels, depth, parts.size());
    const std::vector<std::vector<std::size_t>> touching = regions_touching(regions);
    std::vector<bool> pending(parts.size());
    for (std::size_t part = 0; part < parts.size(); ++part) pending[part] = !regions[part].empty();
    for (std::size_t pass = 0; pass < parameters_.passes; ++pass) {
      bool moved = false;
      for (std::size_t part = 0; part < parts.size(); ++part) {
        if (!pending[part]) continue;
        pending[part] = false;
        moved = true;
        for (std::size_t f : expand_part(part, regions[part], initial, parts, face_part))
          for (std::size_t other : touching[f])
            if (other != part) pending[other] = true;
      }
      if (!moved) break;
    }
  }

private:
  // per part, the faces of the band that may take it and at least one other part: the
  // faces an expansion move of that part's label may change
  std::vector<std::vector<std::size_t>> part_regions(const std::vector<std::vector<std::size_t>>& labels,
                                                     const std::vector<std::size_t>& depth,
                                                     std::size_t part_count) const
  {
    std::vector<std::vector<std::size_t>> regions(part_count);
    for (std::size_t f = 0; f < labels.size(); ++f)
      if (depth[f] <= parameters_.rings && labels[f].size() > 1)
        for (std::size_t part : labels[f]) regions[part].push_back(f);
    return regions;
  }

  // per face, the parts whose region holds or borders it: the parts whose expansion move
  // depends on the face's part
  std::vector<std::vector<std::size_t>> regions_touching(const std::vector<std::vector<std::size_t>>& regions) const
  {
    std::vector<std::vector<std::size_t>> touching(neighbours_.size());
    for (std::size_t part = 0; part < regions.size(); ++part)
      for (std::size_t f : regions[part]) {
        touching[f].push_back(part);
        for (std::size_t g : neighbours_[f]) touching[g].push_back(part);
      }
    for (std::vector<std::size_t>& parts : touching) sort_unique(parts);
    return touching;
  }

  // The expansion move of `part` over its region: each face of the region in another
  // part keeps it or takes `part`, whichever costs less over the region, the faces around
  // it held in their parts. That choice of two is CGAL's alpha expansion on two labels
  // (0 keeps, 1 takes the part), which solves it exactly; the faces that took it.
  std::vector<std::size_t> expand_part(std::size_t part, const std::vector<std::size_t>& region,
                                       const std::vector<std::size_t>& initial, const std::vector<Part_profiles>& parts,
                                       std::vector<std::size_t>& face_part) const
  {
    // the faces the move may change, in the region's order, so that the graph is the same
    // in every run; face movable[k] is node k
    std::vector<std::size_t> movable;
    for (std::size_t f : region)
      if (face_part[f] != part) movable.push_back(f);
    if (movable.empty()) return {};
    Graph graph;
    std::unordered_map<std::size_t, std::size_t> node_of;
    for (std::size_t f : movable) {
      Node node;
      node.costs = {label_cost(f, face_part[f], initial, parts), label_cost(f, part, initial, parts)};
      node_of.emplace(f, add_vertex(node, graph));
    }
    for (std::size_t k = 0; k < movable.size(); ++k) add_links(graph, movable[k], k, node_of, part, face_part);
    CGAL::alpha_expansion_graphcut(graph, get(&Link::cost, graph), get(&Node::costs, graph), get(&Node::label, graph),
                                   CGAL::parameters::vertex_index_map(get(boost::vertex_index, graph))
                                       .implementation_tag(CGAL::Alpha_expansion_boost_adjacency_list_tag()));
    std::vector<std::size_t> changed;
    for (std::size_t k = 0; k < movable.size(); ++k)
      if (graph[k].label == 1) changed.push_back(movable[k]);
    for (std::size_t f : changed) face_part[f] = part;
    return changed;
  }

  // the number of rings from each face to the nearest face of another part (0 on a
  // boundary), up to rings + 1; past that, -1
  std::vector<std::size_t> ring_depths(const std::vector<std::size_t>& face_part) const
  {
    std::vector<std::size_t> depth(face_part.size(), std::size_t(-1)), frontier;
    for (std::size_t f = 0; f < face_part.size(); ++f)
      for (std::size_t g : neighbours_[f])
        if (face_part[g] != face_part[f] && depth[f] != 0) {
          depth[f] = 0;
          frontier.push_back(f);
        }
    for (std::size_t ring = 1; ring <= parameters_.rings + 1; ++ring) {
      std::vector<std::size_t> next;
      for (std::size_t f : frontier)
        for (std::size_t g : neighbours_[f])
          if (depth[g] == std::size_t(-1)) {
            depth[g] = ring;
            next.push_back(g);
          }
      frontier = std::move(next);
    }
    return depth;
  }

  // the parts found within `rings + 1` rings of each face of the band (sorted; none off
  // the band): a breadth-first search from the faces of each part near a boundary, which
  // reaches every face of the band that the part may take
  std::vector<std::vector<std::size_t>> nearby_parts(const std::vector<std::size_t>& face_part,
                                                     const std::vector<std::size_t>& depth) const
  {
    const std::size_t band = parameters_.rings + 1;
    std::vector<std::vector<std::size_t>> labels(face_part.size()), sources;
    for (std::size_t f = 0; f < face_part.size(); ++f) {
      if (depth[f] > band) continue;
      if (face_part[f] >= sources.size()) sources.resize(face_part[f] + 1);
      sources[face_part[f]].push_back(f);
    }
    std::vector<std::size_t> reached_by(face_part.size(), std::size_t(-1));
    for (std::size_t part = 0; part < sources.size(); ++part) {
      std::vector<std::size_t> reached = sources[part], frontier = sources[part];
      for (std::size_t f : frontier) reached_by[f] = part;
      for (std::size_t ring = 0; ring < band && !frontier.empty(); ++ring) {
        std::vector<std::size_t> next;
        for (std::size_t a : frontier)
          for (std::size_t g : neighbours_[a])
            if (reached_by[g] != part) {
              reached_by[g] = part;
              next.push_back(g);
            }
        reached.insert(reached.end(), next.begin(), next.end());
        frontier = std::move(next);
      }
      for (std::size_t f : reached)
        if (depth[f] <= band) labels[f].push_back(part);
    }
    return labels;
  }

  // how badly `part` describes face `f`, in section spacings, at most the cap (see the
  // data term above)
  double description_cost(std::size_t f, const Part_profiles& part) const
  {
    if (!(part.spacing > 0.) || part.axis_points.empty()) return parameters_.distance_cap;
    const Vec3& c = centroid_[f];
    const std::size_t k = nearest_profile(part, c);
    const double along = dot(sub(c, part.axis_points[k]), part.directions[k]);
    const Vec3 in_plane = sub(c, scale(part.directions[k], along));
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = part.begin[k]; i < part.begin[k + 1]; ++i) {
      const Vec3 d = sub(in_plane, part.points[i]);
      nearest = std::min(nearest, dot(d, d));
    }
    const double travel = std::max(0., std::abs(along) - 0.5 * part.spacing);
    const double distance = (std::sqrt(nearest) + travel) / part.spacing;
    const double alignment = parameters_.alignment_weight * std::abs(dot(normal_[f], part.directions[k]));
    return std::min(distance + alignment, parameters_.distance_cap);
  }

  // what face `f` of the band, whose part was `initial[f]` before the cut, costs in `part`
  double label_cost(std::size_t f, std::size_t part, const std::vector<std::size_t>& initial,
                    const std::vector<Part_profiles>& parts) const
  {
    // a face that two parts describe alike stays where it is, whichever way the max-flow
    // solver breaks the tie
    const double change = part == initial[f] ? 0. : 0.01 * parameters_.distance_cap;
    return area_[f] / mean_area_ * (description_cost(f, parts[part]) + change);
  }

  // The links of face `f` (node `node`) in the expansion move of `part`, as costs of the
  // move's two labels. An edge to a face held in its part costs its weight w on the side
  // that differs from that part. An edge between two faces of the move whose parts differ
  // costs w unless both take `part`: half of w on each face that keeps its part, and half
  // of w between them when one takes it and the other does not. An edge between faces of
  // the same part is the usual w when they end in different parts.
  void add_links(Graph& graph, std::size_t f, std::size_t node,
                 const std::unordered_map<std::size_t, std::size_t>& node_of, std::size_t part,
                 const std::vector<std::size_t>& face_part) const
  {
    std::vector<double>& costs = graph[node].costs;
    for (auto h : halfedges_around_face(halfedge(face_list_[f], tm_), tm_)) {
      const auto other = face(opposite(h, tm_), tm_);
      if (other == boost::graph_traits<TriangleMesh>::null_face()) continue;
      const std::size_t g = get(face_index_, other);
      const double w = parameters_.smoothness * edge_length(h) / mean_edge_length_ * crease_weight(h);
      const auto inside = node_of.find(g);
      if (inside == node_of.end()) {
        costs[0] += face_part[f] != face_part[g] ? w : 0.;
        costs[1] += part != face_part[g] ? w : 0.;
        continue;
      }
      const bool same = face_part[f] == face_part[g];
      if (!same) costs[0] += 0.5 * w;
      if (g < f) continue;
      Link link;
      link.cost = same ? w : 0.5 * w;
      add_edge(node, inside->second, link, graph);
    }
  }

  // 1 on a flat or convex edge, down to 0.05 on a concave crease of `crease_angle` or more
  double crease_weight(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h) const
  {
    const auto points_of = [&](auto g) { return face_points(face(g, tm_), tm_, vpm_); };
    const Vec3 n0 = triangle_normal(points_of(h)), n1 = triangle_normal(points_of(opposite(h, tm_)));
    const Vec3 beyond = to_array(get(vpm_, target(next(opposite(h, tm_), tm_), tm_)));
    const bool concave = dot(n0, sub(beyond, to_array(get(vpm_, source(h, tm_))))) > 0.;
    if (!concave) return 1.;
    const double turn = std::acos(std::clamp(dot(n0, n1), -1., 1.));
    return std::max(0.05, 1. - turn / parameters_.crease_angle);
  }

  double edge_length(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h) const
  {
    return norm(sub(to_array(get(vpm_, target(h, tm_))), to_array(get(vpm_, source(h, tm_)))));
  }

  static double mean_of(const std::vector<double>& values)
  {
    double total = 0.;
    for (double v : values) total += v;
    return total > 0. ? total / double(values.size()) : 1.;
  }

  double edge_length_mean() const
  {
    std::vector<double> lengths;
    for (auto h : halfedges(tm_)) lengths.push_back(edge_length(h));
    return mean_of(lengths);
  }

  const TriangleMesh& tm_;
  VertexPointMap vpm_;
  FaceIndexMap face_index_;
  const std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>& face_list_;
  const std::vector<std::vector<std::size_t>>& neighbours_;
  const std::vector<double>& area_;
  const std::vector<Vec3>& centroid_;
  const std::vector<Vec3>& normal_;  // unit, per face index; 0 for a degenerate face
  Boundary_refinement_parameters parameters_;
  double mean_area_;
  double mean_edge_length_;
};

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_9_LABELS_BOUNDARY_REFINEMENT_H
