// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_1_SLICING_PLANE_SECTION_WALKER_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_1_SLICING_PLANE_SECTION_WALKER_H

// Paper section 3 (the profiles every measure and stage cuts): the intersection of a
// plane with a triangle mesh, as directed segments that are followed from face to face. The side of every vertex is decided by the traits'
// exact predicate, so two faces that share an edge or a vertex always agree on where
// the section crosses it, and profiles close where the surface closes.
//
// A segment is either the crossing of one face (from the place where the face's
// boundary goes from the positive to the negative side, to the place where it comes
// back), or an edge that lies on the plane and on the boundary of what the plane cuts.
// Directed so, segments follow the surface orientation: a closed outward oriented
// surface gives profiles counterclockwise about the plane normal.

#include <CGAL/Generalized_cylinder_decomposition/Profile.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/enum.h>

#include <boost/container/small_vector.hpp>
#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <array>
#include <optional>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

template <class TriangleMesh, class VertexPointMap, class GeomTraits, class FaceIndexMap>
class Plane_section_walker
{
public:
  using Graph_traits = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename Graph_traits::vertex_descriptor;
  using halfedge_descriptor = typename Graph_traits::halfedge_descriptor;
  using edge_descriptor = typename Graph_traits::edge_descriptor;
  using face_descriptor = typename Graph_traits::face_descriptor;
  using Point_3 = typename GeomTraits::Point_3;
  using Plane_3 = typename GeomTraits::Plane_3;
  using Profile_type = Profile<Point_3, face_descriptor>;

  // A place the section passes: a vertex on the plane, or the crossing of an edge whose
  // ends are strictly on both sides (then `halfedge` is the halfedge of the segment's face).
  struct Node
  {
    vertex_descriptor vertex = Graph_traits::null_vertex();
    halfedge_descriptor halfedge = Graph_traits::null_halfedge();
    bool is_vertex() const { return vertex != Graph_traits::null_vertex(); }
  };

  struct Segment
  {
    face_descriptor face = Graph_traits::null_face();
    // For a segment along an edge on the plane: its halfedge, directed as the segment.
    halfedge_descriptor along = Graph_traits::null_halfedge();
    Node source, target;
    bool is_on_edge() const { return along != Graph_traits::null_halfedge(); }
  };

  // The face index map must be initialized; it is taken once by the caller, so that a
  // section costs nothing in proportion to the size of the mesh.
  Plane_section_walker(const TriangleMesh& tm, const VertexPointMap& vpm, const GeomTraits& gt,
                       const Plane_3& plane, const FaceIndexMap& face_index)
    : tm_(tm), vpm_(vpm), gt_(gt), plane_(plane), face_index_(face_index)
  {
    const double a = CGAL::to_double(plane.a()), b = CGAL::to_double(plane.b());
    const double c = CGAL::to_double(plane.c()), d = CGAL::to_double(plane.d());
    plane_coefficients_ = {a, b, c, d};
  }

  // The exact side of v. With double coordinates, the plane is evaluated in floating
  // point first and that sign is taken when it is certified by an error bound (a
  // semi-static filter, much faster than the kernel's interval filter); otherwise, and
  // for other number types, the kernel's exact predicate decides.
  Oriented_side side(vertex_descriptor v) const
  {
    const Point_3& p = get(vpm_, v);
    if constexpr (std::is_same<typename GeomTraits::FT, double>::value) {
      const double ax = plane_coefficients_[0] * p.x(), by = plane_coefficients_[1] * p.y();
      const double cz = plane_coefficients_[2] * p.z(), d = plane_coefficients_[3];
      const double value = ax + by + cz + d;
      // Three products and three sums, each rounded by at most 2^-53 relative to the sum
      // of magnitudes: about 4.4e-16 of it, taken with a margin.
      const double bound = 1e-15 * (std::abs(ax) + std::abs(by) + std::abs(cz) + std::abs(d));
      if (value > bound) return ON_POSITIVE_SIDE;
      if (value < -bound) return ON_NEGATIVE_SIDE;
    }
    return gt_.oriented_side_3_object()(plane_, p);
  }

  // The segment that the plane cuts in the interior of `f`, if any.
  std::optional<Segment> face_segment(face_descriptor f) const
  {
    const halfedge_descriptor h0 = halfedge(f, tm_);
    const std::array<halfedge_descriptor, 3> h = {h0, next(h0, tm_), next(next(h0, tm_), tm_)};
    // sign[i]: side of target(h[i]); h[i] goes from target(h[i-1]) to target(h[i]).
    std::array<Oriented_side, 3> sign;
    int zeros = 0;
    for (int i = 0; i < 3; ++i) {
      sign[i] = side(target(h[i], tm_));
      zeros += sign[i] == ON_ORIENTED_BOUNDARY;
    }
    if (zeros >= 2) return std::nullopt;
    Segment segment;
    segment.face = f;
    bool has_source = false, has_target = false;
    for (int i = 0; i < 3; ++i) {
      const Oriented_side before = sign[(i + 2) % 3];
      const Oriented_side here = sign[i];
      if (here == ON_ORIENTED_BOUNDARY) {
        // Through the vertex target(h[i]): look at the vertices on both sides of it.
        const Oriented_side after = sign[(i + 1) % 3];
        if (before == ON_POSITIVE_SIDE && after == ON_NEGATIVE_SIDE) {
          segment.source.vertex = target(h[i], tm_);
          segment.source.halfedge = h[i];
          has_source = true;
        } else if (before == ON_NEGATIVE_SIDE && after == ON_POSITIVE_SIDE) {
          segment.target.vertex = target(h[i], tm_);
          segment.target.halfedge = h[i];
          has_target = true;
        }
      } else if (before == ON_POSITIVE_SIDE && here == ON_NEGATIVE_SIDE) {
        segment.source.halfedge = h[i];
        has_source = true;
      } else if (before == ON_NEGATIVE_SIDE && here == ON_POSITIVE_SIDE) {
        segment.target.halfedge = h[i];
        has_target = true;
      }
    }
    if (!has_source || !has_target) return std::nullopt;
    return segment;
  }

  // The segment along edge `e` when both its ends are on the plane and the edge bounds
  // what the plane cuts: the faces on its two sides are on opposite sides of the plane,
  // or one of them lies in the plane, or the edge is on the border of the mesh.
  std::optional<Segment> edge_segment(edge_descriptor e) const
  {
    const halfedge_descriptor h = canonical_halfedge(e);
    if (side(source(h, tm_)) != ON_ORIENTED_BOUNDARY || side(target(h, tm_)) != ON_ORIENTED_BOUNDARY)
      return std::nullopt;
    const halfedge_descriptor o = opposite(h, tm_);
    const std::optional<Oriented_side> apex_h = apex_side(h), apex_o = apex_side(o);
    const bool coplanar_h = apex_h && *apex_h == ON_ORIENTED_BOUNDARY;
    const bool coplanar_o = apex_o && *apex_o == ON_ORIENTED_BOUNDARY;
    if (!apex_h && !apex_o) return std::nullopt;
    if (coplanar_h && coplanar_o) return std::nullopt;
    if (apex_h && apex_o && !coplanar_h && !coplanar_o && *apex_h == *apex_o) return std::nullopt;
    if ((!apex_h && coplanar_o) || (!apex_o && coplanar_h)) {
      // A face in the plane on the border: the border edge is the section.
      return along_halfedge(coplanar_h ? h : o, coplanar_h ? face(h, tm_) : face(o, tm_));
    }
    // The face that is cut on one side decides the direction: along its halfedge when
    // its apex is on the positive side, against it otherwise.
    const halfedge_descriptor decider = (apex_h && !coplanar_h) ? h : o;
    const bool positive = *apex_side(decider) == ON_POSITIVE_SIDE;
    const halfedge_descriptor direction = positive ? decider : opposite(decider, tm_);
    return along_halfedge(direction, face(decider, tm_));
  }

  // The segment that follows `segment` (forward) or precedes it, if the section goes on.
  std::optional<Segment> adjacent(const Segment& segment, bool forward) const
  {
    const Node& node = forward ? segment.target : segment.source;
    if (!node.is_vertex()) return across_edge(node.halfedge, forward);
    return adjacent_at_vertex(segment, node.vertex, forward);
  }

  // Index of a segment among all the possible segments of the mesh: a face's crossing
  // by the face, an edge on the plane by its place in the face it was given. Edge
  // indices are not used, since not every mesh type provides them.
  std::size_t id(const Segment& segment) const
  {
    const std::size_t f = get(face_index_, segment.face);
    if (!segment.is_on_edge()) return f;
    std::size_t position = 0;
    for (halfedge_descriptor h : halfedges_around_face(halfedge(segment.face, tm_), tm_)) {
      if (edge(h, tm_) == edge(segment.along, tm_)) break;
      ++position;
    }
    return num_faces(tm_) + 3 * f + position;
  }

  // Whether two nodes are the same place: the same vertex, or crossings of the same edge.
  bool same_node(const Node& a, const Node& b) const
  {
    if (a.is_vertex() || b.is_vertex()) return a.vertex == b.vertex;
    return edge(a.halfedge, tm_) == edge(b.halfedge, tm_);
  }

  Point_3 point(const Node& node) const
  {
    if (node.is_vertex()) return get(vpm_, node.vertex);
    // Computed from the edge's canonical halfedge, so that both faces give the same point.
    const halfedge_descriptor h = canonical_halfedge(edge(node.halfedge, tm_));
    const Point_3& a = get(vpm_, source(h, tm_));
    const Point_3& b = get(vpm_, target(h, tm_));
    const double da = signed_value(a), db = signed_value(b);
    const double t = (da == db) ? 0.5 : std::clamp(da / (da - db), 0., 1.);
    return gt_.construct_translated_point_3_object()(
        a, gt_.construct_scaled_vector_3_object()(gt_.construct_vector_3_object()(a, b), t));
  }

  // Follows the section both ways from `start`, calling `forward(segment)` for `start`
  // and the segments after it, in order, then, unless the section closed,
  // `backward(segment)` for the segments before it, in reverse order. Returns whether
  // the section closed. When `visited` is given, the ids of the segments used are added
  // to it and the walk stops at one already in it (all_profiles walks every loop once so).
  //
  // The walk stops on its own when it comes back to `start`. It could also enter a loop
  // that does not pass `start`, but only through a segment that leaves a vertex on the
  // plane, the one place where two walks can merge: those segments alone are remembered.
  template <class Forward, class Backward>
  bool traverse(const Segment& start, Forward&& forward, Backward&& backward,
                std::unordered_set<std::size_t>* visited = nullptr) const
  {
    // a section passes few vertices on the plane: on the stack
    boost::container::small_vector<std::size_t, 16> from_vertices;
    const auto seen_before = [&](const Segment& s) {
      if (visited && !visited->insert(id(s)).second) return true;
      if (!s.source.is_vertex() && !s.target.is_vertex()) return false;
      const std::size_t i = id(s);
      if (std::find(from_vertices.begin(), from_vertices.end(), i) != from_vertices.end()) return true;
      from_vertices.push_back(i);
      return false;
    };
    forward(start);
    seen_before(start);
    const std::size_t start_id = id(start);
    for (std::optional<Segment> s = adjacent(start, true); s; s = adjacent(*s, true)) {
      if (id(*s) == start_id) return true;
      if (seen_before(*s)) break;
      forward(*s);
    }
    for (std::optional<Segment> s = adjacent(start, false); s; s = adjacent(*s, false)) {
      if (seen_before(*s)) break;
      backward(*s);
    }
    return false;
  }

  // The profile of the section through `start` (see traverse()).
  Profile_type walk(const Segment& start, std::unordered_set<std::size_t>* visited = nullptr) const
  {
    Profile_type profile;
    walk(start, profile, visited);
    return profile;
  }

  // The same, written to `profile`, whose storage is reused. The paths are followed in
  // buffers of the thread, which nothing calls back from while they are in use.
  void walk(const Segment& start, Profile_type& profile, std::unordered_set<std::size_t>* visited = nullptr) const
  {
    thread_local std::vector<Segment> forward_path, backward_path;
    forward_path.clear();
    backward_path.clear();
    const bool closed = traverse(
        start, [&](const Segment& s) { forward_path.push_back(s); },
        [&](const Segment& s) { backward_path.push_back(s); }, visited);
    if (backward_path.empty()) return to_profile(forward_path, closed, profile);  // closed, or open at `start`
    std::reverse(backward_path.begin(), backward_path.end());
    backward_path.insert(backward_path.end(), forward_path.begin(), forward_path.end());
    to_profile(backward_path, closed, profile);
  }

  double signed_value(const Point_3& p) const
  {
    return plane_coefficients_[0] * CGAL::to_double(p.x()) + plane_coefficients_[1] * CGAL::to_double(p.y()) +
           plane_coefficients_[2] * CGAL::to_double(p.z()) + plane_coefficients_[3];
  }

  const TriangleMesh& mesh() const { return tm_; }

private:
  // One halfedge of `e` chosen by the faces' indices: `halfedge(e, tm)` may return either
  // of the two, depending on how the edge descriptor was made (it does with Surface_mesh).
  halfedge_descriptor canonical_halfedge(edge_descriptor e) const
  {
    const halfedge_descriptor h = halfedge(e, tm_), o = opposite(h, tm_);
    if (is_border(h, tm_)) return o;
    if (is_border(o, tm_)) return h;
    return get(face_index_, face(h, tm_)) < get(face_index_, face(o, tm_)) ? h : o;
  }

  // Side of the vertex opposite to `h` in its face; none on the border.
  std::optional<Oriented_side> apex_side(halfedge_descriptor h) const
  {
    if (is_border(h, tm_)) return std::nullopt;
    return side(target(next(h, tm_), tm_));
  }

  Segment along_halfedge(halfedge_descriptor h, face_descriptor f) const
  {
    Segment segment;
    segment.face = f;
    segment.along = h;
    segment.source.vertex = source(h, tm_);
    segment.source.halfedge = opposite(h, tm_);
    segment.target.vertex = target(h, tm_);
    segment.target.halfedge = h;
    return segment;
  }

  // Around a vertex on the plane, the segments that leave it (forward) or reach it are
  // searched in the rotation order of the faces and edges around it, starting from the
  // current segment: forward one way, backward the other, so that both walks pair the
  // same segments even where the section touches itself at the vertex.
  std::optional<Segment> adjacent_at_vertex(const Segment& segment, vertex_descriptor v, bool forward) const
  {
    const halfedge_descriptor start = segment.is_on_edge()
                                          ? (forward ? segment.along : opposite(segment.along, tm_))
                                          : halfedge_to(v, segment.face);
    // The faces and edges around v in rotation order: edge(h0), face(h0), edge(h1), ...
    // (is the face, halfedge), on the stack for all but the rare vertex of degree over 16
    boost::container::small_vector<std::pair<bool, halfedge_descriptor>, 32> around;
    for (halfedge_descriptor h : halfedges_around_target(start, tm_)) {
      around.emplace_back(false, h);
      around.emplace_back(true, h);
    }
    const std::size_t n = around.size();
    const std::size_t current = segment.is_on_edge() ? 0 : 1;
    for (std::size_t step = 1; step < n; ++step) {
      const std::size_t k = forward ? (current + step) % n : (current + n - step) % n;
      std::optional<Segment> candidate;
      if (around[k].first) {
        const face_descriptor f = face(around[k].second, tm_);
        if (f != Graph_traits::null_face()) candidate = face_segment(f);
      } else {
        candidate = edge_segment(edge(around[k].second, tm_));
      }
      if (!candidate || id(*candidate) == id(segment)) continue;
      const Node& joined = forward ? candidate->source : candidate->target;
      if (joined.is_vertex() && joined.vertex == v) return candidate;
    }
    return std::nullopt;
  }

  // The segment of the face across the crossing at `crossed`, the same as face_segment()
  // of that face gives. The crossed edge's ends are strictly on both sides, so only the
  // apex's side is evaluated: a section step costs one predicate instead of three.
  std::optional<Segment> across_edge(halfedge_descriptor crossed, bool forward) const
  {
    const halfedge_descriptor entry = opposite(crossed, tm_);
    const face_descriptor f = face(entry, tm_);
    if (f == Graph_traits::null_face()) return std::nullopt;
    // forward, `entry` goes from the positive to the negative side; backward, the reverse
    const halfedge_descriptor to_apex = next(entry, tm_), from_apex = next(to_apex, tm_);
    const Oriented_side apex = side(target(to_apex, tm_));
    const Oriented_side entered = forward ? ON_NEGATIVE_SIDE : ON_POSITIVE_SIDE;
    Segment segment;
    segment.face = f;
    Node& joined = forward ? segment.source : segment.target;
    Node& leaving = forward ? segment.target : segment.source;
    joined.halfedge = entry;
    if (apex == ON_ORIENTED_BOUNDARY) {
      leaving.vertex = target(to_apex, tm_);
      leaving.halfedge = to_apex;
    } else {
      // the section leaves through the edge whose ends are on both sides
      leaving.halfedge = apex == entered ? from_apex : to_apex;
    }
    return segment;
  }

  halfedge_descriptor halfedge_to(vertex_descriptor v, face_descriptor f) const
  {
    for (halfedge_descriptor h : halfedges_around_face(halfedge(f, tm_), tm_))
      if (target(h, tm_) == v) return h;
    return halfedge(f, tm_);
  }

  // The points of the path, without its zero-length segments (where the plane passes a
  // hair away from a vertex, two crossings may round to the same point), compacted in
  // place rather than copied: the writes stay behind the reads, and the first point, which
  // a closed path's last one is compared with, is kept aside.
  void to_profile(const std::vector<Segment>& path, bool closed, Profile_type& profile) const
  {
    profile.closed = closed;
    std::vector<Point_3>& points = profile.points;
    points.clear();
    profile.faces.clear();
    points.reserve(path.size() + 1);
    for (const Segment& s : path) points.push_back(point(s.source));
    if (!closed) points.push_back(point(path.back().target));
    profile.faces.reserve(path.size());
    const std::size_t n = points.size();
    const Point_3 first = points.front();
    std::size_t kept = 0;
    for (std::size_t i = 0; i < path.size(); ++i) {
      const std::size_t after = closed ? (i + 1) % n : i + 1;
      if (points[i] == (after == 0 ? first : points[after])) continue;
      points[kept++] = points[i];
      profile.faces.push_back(path[i].face);
    }
    if (!closed) points[kept++] = points[n - 1];
    points.resize(kept);
    if (closed && profile.points.size() < 3) {
      profile.closed = false;
      profile.faces.resize(profile.points.empty() ? 0 : profile.points.size() - 1);
    }
  }

  const TriangleMesh& tm_;
  VertexPointMap vpm_;
  const GeomTraits& gt_;
  Plane_3 plane_;
  std::array<double, 4> plane_coefficients_;
  FaceIndexMap face_index_;
};

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_INTERNAL_1_SLICING_PLANE_SECTION_WALKER_H
