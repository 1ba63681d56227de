// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_PROFILE_SLICER_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_PROFILE_SLICER_H

#include <CGAL/Generalized_cylinder_decomposition/Invalid_input.h>
#include <CGAL/Generalized_cylinder_decomposition/Profile.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/1_slicing/AABB_tree_types.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/1_slicing/Plane_section_walker.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/1_slicing/first_ray_hit.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Default.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/container/small_vector.hpp>
#include <boost/variant/get.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {

/*!
\ingroup PkgGeneralizedCylinderDecompositionRef

Cuts a triangle mesh by planes into profiles: the connected cross-section around a
point, every cross-section of a plane, or the cross-section around an axis point.

The side of each vertex with respect to the plane is decided with the traits' exact
predicate `Oriented_side_3`, so that profiles are well formed also where the plane goes
through vertices, along edges or contains faces: a closed profile has no gap and no
repeated point. Only the points where the profile crosses an edge are constructed, in
double precision.

An AABB tree over the faces, built once by the constructor, finds where a profile
starts; the profile is then followed from face to face across shared edges, so the cost
of one profile grows with its length, not with the size of the mesh. Queries are
`const` and may run concurrently.

The mesh need not be closed: where the surface has a border, a profile is open.

\tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` whose faces are
        triangles.
\tparam GeomTraits a model of `GeneralizedCylinderDecompositionTraits`; by default the
        kernel of the point type of `VertexPointMap`.
\tparam VertexPointMap a model of `ReadablePropertyMap` from vertices to `GeomTraits::Point_3`;
        by default the internal vertex point map of `TriangleMesh`.
*/
template <class TriangleMesh, class GeomTraits = Default, class VertexPointMap = Default>
class Profile_slicer
{
public:
  /// \name Types
  /// @{

  /// the vertex point map type
  using Vertex_point_map = typename Default::Get<
      VertexPointMap, typename boost::property_map<TriangleMesh, vertex_point_t>::const_type>::type;
  /// the geometric traits type
  using Geom_traits = typename Default::Get<
      GeomTraits,
      typename Kernel_traits<typename boost::property_traits<Vertex_point_map>::value_type>::Kernel>::type;
  /// the point type
  using Point_3 = typename Geom_traits::Point_3;
  /// the vector type
  using Vector_3 = typename Geom_traits::Vector_3;
  /// the plane type
  using Plane_3 = typename Geom_traits::Plane_3;
  /// the face descriptor of the mesh
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  /// the profile type
  using Profile = Generalized_cylinder_decomposition::Profile<Point_3, face_descriptor>;
  /// the AABB tree over the faces of the mesh
  using AABB_tree = typename internal::Face_tree_types<TriangleMesh, Vertex_point_map, Geom_traits>::Tree;
  /// @}

  /// an initialized readable property map from faces to their index
  using Face_index_map = typename GetInitializedFaceIndexMap<TriangleMesh>::const_type;

private:
  using Walker = internal::Plane_section_walker<TriangleMesh, Vertex_point_map, Geom_traits, Face_index_map>;
  using Segment = typename Walker::Segment;

public:
  /// \name Creation
  /// @{

  /*!
  builds the AABB tree over the faces of `tm`, with its internal vertex point map.
  The mesh must stay unchanged and alive while the slicer is used.
  */
  explicit Profile_slicer(const TriangleMesh& tm) : Profile_slicer(tm, get(CGAL::vertex_point, tm)) {}

  /*!
  builds the AABB tree over the faces of `tm`, with the points of `vpm`.
  The mesh must stay unchanged and alive while the slicer is used.

  \throws Invalid_input if a face of `tm` is not a triangle or a coordinate is not finite.
  */
  Profile_slicer(const TriangleMesh& tm, const Vertex_point_map& vpm, const Geom_traits& gt = Geom_traits())
    : tm_(tm), vpm_(vpm), gt_(gt),
      face_index_(get_initialized_face_index_map(tm)),
      tree_(checked(tm, vpm).first, faces(tm).second, tm, vpm)
  {
    tree_.build();
    if (!tree_.empty()) {
      tree_.accelerate_distance_queries();
      ray_length_ = ray_length(tree_.bbox());
    }
  }
  /// @}

  /// \name Queries
  /// @{

  /*!
  returns the connected cross-section of the mesh by `plane` that passes nearest to
  `point`, which is expected to lie on the surface and near the plane; none if the plane
  misses the mesh.
  */
  std::optional<Profile> profile_through(const Plane_3& plane, const Point_3& point) const
  {
    if (tree_.empty()) return std::nullopt;
    return profile_from(plane, point, tree_.closest_point_and_primitive(point).second);
  }

  /*!
  returns the connected cross-section of the mesh by `plane` that passes nearest to
  `point`, a point of the face `face` (a surface sample, say) near the plane. The AABB
  tree is not queried unless no face around `face` meets the plane, so the cost is that
  of following the profile alone.
  */
  std::optional<Profile> profile_through(const Plane_3& plane, const Point_3& point, face_descriptor face) const
  {
    if (tree_.empty()) return std::nullopt;
    return profile_from(plane, point, face);
  }

  /*!
  calls `visitor(source, target, face)` for every segment of the profile that
  `profile_through(plane, point, face)` returns, without building it: for callers that
  only accumulate something along the profile, many times. Segments come in no
  particular order; zero-length ones may come too. Returns whether the profile is closed,
  or none when there is no profile.
  */
  template <class SegmentVisitor>
  std::optional<bool> visit_profile_through(const Plane_3& plane, const Point_3& point, face_descriptor face,
                                            SegmentVisitor&& visitor) const
  {
    if (tree_.empty()) return std::nullopt;
    const Walker walker = make_walker(plane);
    const std::optional<Segment> start = start_segment(walker, plane, point, face);
    if (!start) return std::nullopt;
    // Consecutive segments share a node: its point, computed for one, serves the next
    // (forward, the next one's source; backward, the previous one's target).
    Point_3 shared_point;
    typename Walker::Node shared_node;
    bool has_shared = false;
    const auto point_of = [&](const typename Walker::Node& node) {
      if (has_shared && walker.same_node(node, shared_node)) return shared_point;
      return walker.point(node);
    };
    const auto visit_forward = [&](const Segment& s) {
      const Point_3 source = point_of(s.source);
      shared_point = walker.point(s.target);
      shared_node = s.target;
      has_shared = true;
      visitor(source, shared_point, s.face);
    };
    const auto visit_backward = [&](const Segment& s) {
      const Point_3 target = point_of(s.target);
      shared_point = walker.point(s.source);
      shared_node = s.source;
      has_shared = true;
      visitor(shared_point, target, s.face);
    };
    return walker.traverse(*start, visit_forward, visit_backward);
  }

  /*!
  writes every connected cross-section of the mesh by `plane` to `out`, a model of
  `OutputIterator` accepting `Profile`. Their order depends only on the face indices of
  the mesh. The cost grows with the number of faces the plane crosses.
  */
  template <class OutputIterator>
  OutputIterator all_profiles(const Plane_3& plane, OutputIterator out) const
  {
    const Walker walker = make_walker(plane);
    std::vector<face_descriptor> crossed;
    tree_.all_intersected_primitives(plane, std::back_inserter(crossed));
    std::sort(crossed.begin(), crossed.end(), [this](face_descriptor a, face_descriptor b) {
      return get(face_index_, a) < get(face_index_, b);
    });
    std::unordered_set<std::size_t> visited;
    for (face_descriptor f : crossed) {
      for (const Segment& s : segments_of_face(walker, f)) {
        if (visited.count(walker.id(s))) continue;
        *out++ = walker.walk(s, &visited);
      }
    }
    return out;
  }

  /*!
  returns the cross-section of the mesh by `plane` around `axis_point`, a point that is
  usually inside the shape: the closed profile enclosing the projection of `axis_point`
  on `plane` (the innermost one when several do) or, when none encloses it, the profile
  nearest to it. Profiles are found by casting rays from that point in the plane, so the
  cost does not grow with the mesh either. If `encloses` is not null, it tells whether
  the returned profile encloses the axis point.
  */
  std::optional<Profile> profile_around(const Plane_3& plane, const Point_3& axis_point,
                                        bool* encloses = nullptr) const
  {
    thread_local Profile found;
    if (!profile_around(plane, axis_point, found, encloses)) return std::nullopt;
    return Profile(found);  // a copy holds no more storage than its points take
  }

  /*!
  the profile that `profile_around(plane, axis_point, encloses)` returns, written to
  `profile`, whose storage is reused: for callers that cut many profiles and keep few,
  which then allocate nothing once `profile` has grown to the largest. Returns whether
  there is a profile; when there is none, `profile` is left in an unspecified state.
  */
  bool profile_around(const Plane_3& plane, const Point_3& axis_point, Profile& profile,
                      bool* encloses = nullptr) const
  {
    if (encloses) *encloses = false;
    if (tree_.empty()) return false;
    const Point_3 center = gt_.construct_projected_point_3_object()(plane, axis_point);
    const internal::Plane_frame frame(internal::to_array(plane.orthogonal_vector()));
    const internal::Vec3 c = internal::to_array(center);
    const Walker walker = make_walker(plane);

    constexpr int directions = 8;
    bool found = false;
    double nearest_distance = std::numeric_limits<double>::infinity();
    bool nearest_encloses = false;
    // The profiles walked and not kept, and the faces they cross (sorted: a few profiles,
    // searched by every ray after them), in buffers of the thread.
    thread_local Profile candidate;
    thread_local std::vector<std::size_t> faces_seen;
    faces_seen.clear();
    for (int k = 0; k < directions; ++k) {
      const double angle = 2. * 3.14159265358979323846 * k / directions;
      const internal::Vec3 d = internal::add(internal::scale(frame.u, std::cos(angle)),
                                             internal::scale(frame.v, std::sin(angle)));
      const typename Geom_traits::Ray_3 ray(center,
                                            Vector_3(ray_length_ * d[0], ray_length_ * d[1], ray_length_ * d[2]));
      const auto hit = internal::first_ray_hit(tree_, ray, face_index_);
      if (!hit) continue;
      const Point_3* hit_point = boost::get<Point_3>(&hit->first);
      const Point_3 start = hit_point ? *hit_point : boost::get<typename Geom_traits::Segment_3>(hit->first).source();
      if (std::binary_search(faces_seen.begin(), faces_seen.end(), get(face_index_, hit->second))) continue;
      const std::optional<Segment> first = start_segment(walker, plane, start, hit->second);
      if (!first) continue;
      walker.walk(*first, candidate);
      const double distance = internal::norm(internal::sub(internal::to_array(start), c));
      const bool around = candidate.closed && internal::winding_number(candidate, frame, c) != 0;
      if (!around) {  // an enclosing profile ends the search, and no ray looks at its faces
        for (face_descriptor f : candidate.faces) faces_seen.push_back(get(face_index_, f));
        std::sort(faces_seen.begin(), faces_seen.end());
      }
      const bool better = (around && !nearest_encloses) ||
                          (around == nearest_encloses && distance < nearest_distance);
      if (better) {
        std::swap(profile, candidate);
        found = true;
        nearest_distance = distance;
        nearest_encloses = around;
      }
      // The first hit along any ray is on the innermost loop that encloses the point, if
      // that loop encloses it at all: the other rays can only find loops that do not.
      if (around) break;
    }
    if (encloses) *encloses = nearest_encloses;
    return found;
  }

  /*!
  the closed profile of `plane` that is wall number `wall` around `axis_point`, counted
  from the innermost of those that enclose the projection of `axis_point` (0), written to
  `profile`: where a hollow part (a cup, a pipe) is cut, the innermost is its inner wall
  and the next its outer wall. Where fewer profiles enclose the point, the outermost of
  them; where none does, the profile `profile_around()` returns. With `wall` 0, exactly
  what `profile_around()` returns. Returns whether there is a profile; `encloses`, if not
  null, tells whether it encloses the axis point.
  */
  bool profile_of_wall(const Plane_3& plane, const Point_3& axis_point, std::size_t wall, Profile& profile,
                       bool* encloses = nullptr) const
  {
    if (wall == 0 || tree_.empty()) return profile_around(plane, axis_point, profile, encloses);
    const Point_3 center = gt_.construct_projected_point_3_object()(plane, axis_point);
    const internal::Plane_frame frame(internal::to_array(plane.orthogonal_vector()));
    thread_local std::vector<Crossed_loop> loops;
    enclosing_loops_along(plane, center, frame, frame.u, wall + 1, std::numeric_limits<double>::infinity(), loops);
    if (loops.empty()) return profile_around(plane, axis_point, profile, encloses);
    std::swap(profile, loops[std::min(wall, loops.size() - 1)].profile);
    if (encloses) *encloses = true;
    return true;
  }

  /*!
  the number of the wall around `axis_point` that passes nearest to `point`, a point of
  the surface on `plane` (as `profile_of_wall()` counts walls): 0 for a part that is not
  hollow there, 1 for the outer wall of a hollow one. It is 0 also where no closed
  profile of `plane` encloses the projection of `axis_point`.
  */
  std::size_t wall_through(const Plane_3& plane, const Point_3& axis_point, const Point_3& point) const
  {
    if (tree_.empty()) return 0;
    const Point_3 center = gt_.construct_projected_point_3_object()(plane, axis_point);
    const internal::Plane_frame frame(internal::to_array(plane.orthogonal_vector()));
    const internal::Vec3 c = internal::to_array(center);
    const internal::Vec3 towards =
        internal::sub(internal::to_array(gt_.construct_projected_point_3_object()(plane, point)), c);
    const double distance = internal::norm(towards);
    if (!(distance > 0.)) return 0;
    thread_local std::vector<Crossed_loop> loops;
    // the point's own loop is crossed at its distance: the loops crossed well past it
    // cannot be nearer, and are not walked
    enclosing_loops_along(plane, center, frame, internal::scale(towards, 1. / distance),
                          std::numeric_limits<std::size_t>::max(), 1.5 * distance, loops);
    std::size_t nearest = 0;
    for (std::size_t k = 1; k < loops.size(); ++k)
      if (std::abs(loops[k].distance - distance) < std::abs(loops[nearest].distance - distance)) nearest = k;
    return nearest;
  }
  /// @}

  /// \name Access
  /// @{

  /// the mesh
  const TriangleMesh& mesh() const { return tm_; }
  /// the vertex point map
  const Vertex_point_map& vertex_point_map() const { return vpm_; }
  /// the geometric traits
  const Geom_traits& geom_traits() const { return gt_; }
  /// the AABB tree over the faces
  const AABB_tree& aabb_tree() const { return tree_; }
  /// the face index map the slicer uses, initialized
  const Face_index_map& face_index_map() const { return face_index_; }
  /// @}

private:
  // The faces of `tm`, once checked: run before the tree is built from them.
  static auto checked(const TriangleMesh& tm, const Vertex_point_map& vpm)
  {
    if (!is_triangle_mesh(tm))
      throw Invalid_input("Profile_slicer: the mesh has a face that is not a triangle; triangulate it first "
                          "(CGAL::Polygon_mesh_processing::triangulate_faces(), or read the file with "
                          "Generalized_cylinder_decomposition::read_and_repair_mesh())");
    for (auto v : vertices(tm)) {
      const Point_3& p = get(vpm, v);
      if (!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
          !std::isfinite(CGAL::to_double(p.z())))
        throw Invalid_input("Profile_slicer: a vertex has a coordinate that is not finite; remove the faces "
                            "that use it (read_and_repair_mesh() does)");
    }
    return faces(tm);
  }

  // A ray is stored as two points: its direction is scaled to reach past the mesh from
  // any point of it, so that the second point differs from the first at any magnitude of
  // the coordinates (a unit step from 1e30 is lost to rounding).
  static double ray_length(const Bbox_3& box)
  {
    double length = 0.;
    for (int k = 0; k < 3; ++k)
      length += (box.max(k) - box.min(k)) + std::max(std::abs(box.min(k)), std::abs(box.max(k)));
    return length > 0. ? length : 1.;
  }

  // A closed profile that encloses a point, and the distance from the point, along a ray,
  // at which the ray crosses it first.
  struct Crossed_loop
  {
    Profile profile;
    double distance;
  };

  // The closed profiles of `plane` that enclose `center`, innermost first, as the ray from
  // `center` along `direction` (in the plane) crosses them: at most `most` of them, and
  // none first crossed farther than `far`. Hits are taken by distance, ties by face index,
  // so that the result does not depend on the tree's order.
  void enclosing_loops_along(const Plane_3& plane, const Point_3& center, const internal::Plane_frame& frame,
                             const internal::Vec3& direction, std::size_t most, double far,
                             std::vector<Crossed_loop>& loops) const
  {
    loops.clear();
    const internal::Vec3 c = internal::to_array(center);
    // the faces crossed past `far` are never walked, so a finite `far` bounds the query
    std::vector<std::pair<Point_3, face_descriptor>> hits;
    const double reach = std::isfinite(far) ? far : ray_length_;
    const Vector_3 along(reach * direction[0], reach * direction[1], reach * direction[2]);
    if (std::isfinite(far)) crossings(typename Geom_traits::Segment_3(center, center + along), hits);
    else crossings(typename Geom_traits::Ray_3(center, along), hits);
    std::vector<std::tuple<double, std::size_t, std::size_t>> order;  // distance, face index, hit
    for (std::size_t i = 0; i < hits.size(); ++i)
      order.emplace_back(internal::norm(internal::sub(internal::to_array(hits[i].first), c)),
                         get(face_index_, hits[i].second), i);
    std::sort(order.begin(), order.end());
    const Walker walker = make_walker(plane);
    std::vector<std::size_t> faces_seen;
    Profile candidate;
    for (const auto& [distance, face, i] : order) {
      if (loops.size() >= most || distance > far) break;
      if (std::binary_search(faces_seen.begin(), faces_seen.end(), face)) continue;
      const std::optional<Segment> first = start_segment(walker, plane, hits[i].first, hits[i].second);
      if (!first) continue;
      walker.walk(*first, candidate);
      for (face_descriptor f : candidate.faces) faces_seen.push_back(get(face_index_, f));
      std::sort(faces_seen.begin(), faces_seen.end());
      if (candidate.closed && internal::winding_number(candidate, frame, c) != 0)
        loops.push_back(Crossed_loop{candidate, distance});
    }
  }

  // Where `query` (a ray or a segment) meets the faces: a point of each face it meets (the
  // first end of the intersection, where it is a segment), and the face.
  template <class Query>
  void crossings(const Query& query, std::vector<std::pair<Point_3, face_descriptor>>& out) const
  {
    using Hit = typename AABB_tree::template Intersection_and_primitive_id<Query>::Type;
    std::vector<Hit> hits;
    tree_.all_intersections(query, std::back_inserter(hits));
    for (const Hit& hit : hits) {
      const Point_3* point = boost::get<Point_3>(&hit.first);
      out.emplace_back(point ? *point : boost::get<typename Geom_traits::Segment_3>(hit.first).source(), hit.second);
    }
  }

  Walker make_walker(const Plane_3& plane) const
  {
    return Walker(tm_, vpm_, gt_, plane, face_index_);
  }

  // The segments that lie in face f: its own crossing, and its edges on the plane.
  // At most four: a face's crossing and its three edges; kept on the stack.
  using Face_segments = boost::container::small_vector<Segment, 4>;

  Face_segments segments_of_face(const Walker& walker, face_descriptor f) const
  {
    Face_segments segments;
    if (std::optional<Segment> s = walker.face_segment(f)) segments.push_back(*s);
    for (auto h : halfedges_around_face(halfedge(f, tm_), tm_))
      if (std::optional<Segment> s = walker.edge_segment(edge(h, tm_))) segments.push_back(*s);
    return segments;
  }

  // The profile through the segment nearest to `point` among those of `hint`; failing
  // that, among those of the faces around its vertices; failing that, among all the faces
  // the plane crosses (start_segment).
  std::optional<Profile> profile_from(const Plane_3& plane, const Point_3& point, face_descriptor hint) const
  {
    const Walker walker = make_walker(plane);
    const std::optional<Segment> start = start_segment(walker, plane, point, hint);
    if (!start) return std::nullopt;
    return walker.walk(*start);
  }

  std::optional<Segment> start_segment(const Walker& walker, const Plane_3& plane, const Point_3& point,
                                       face_descriptor hint) const
  {
    std::optional<Segment> start = nearest_segment(walker, &hint, &hint + 1, point);
    if (!start) {
      // the faces around a triangle's vertices: a few dozen, on the stack
      boost::container::small_vector<face_descriptor, 48> near_faces;
      for (auto h : halfedges_around_face(halfedge(hint, tm_), tm_))
        for (face_descriptor f : faces_around_target(h, tm_))
          if (f != boost::graph_traits<TriangleMesh>::null_face()) near_faces.push_back(f);
      start = nearest_segment(walker, near_faces.begin(), near_faces.end(), point);
    }
    if (!start) {
      std::vector<face_descriptor> crossed;
      tree_.all_intersected_primitives(plane, std::back_inserter(crossed));
      start = nearest_segment(walker, crossed.begin(), crossed.end(), point);
    }
    return start;
  }

  template <class FaceIterator>
  std::optional<Segment> nearest_segment(const Walker& walker, FaceIterator first, FaceIterator last,
                                         const Point_3& point) const
  {
    std::optional<Segment> best;
    double best_distance = std::numeric_limits<double>::infinity();
    std::size_t best_id = 0;
    const internal::Vec3 p = internal::to_array(point);
    for (; first != last; ++first) {
      for (const Segment& s : segments_of_face(walker, *first)) {
        const double d = internal::squared_distance_to_segment(
            p, internal::to_array(walker.point(s.source)), internal::to_array(walker.point(s.target)));
        // Ties go to the smallest id, so that the start does not depend on the order.
        if (d < best_distance || (d == best_distance && walker.id(s) < best_id)) {
          best = s;
          best_distance = d;
          best_id = walker.id(s);
        }
      }
    }
    return best;
  }

  const TriangleMesh& tm_;
  Vertex_point_map vpm_;
  Geom_traits gt_;
  Face_index_map face_index_;
  AABB_tree tree_;
  double ray_length_ = 1.;
};

}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_PROFILE_SLICER_H
