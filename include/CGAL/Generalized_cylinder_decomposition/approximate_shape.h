// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_APPROXIMATE_SHAPE_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_APPROXIMATE_SHAPE_H

#include <CGAL/Generalized_cylinder_decomposition/Approximation_counts.h>
#include <CGAL/Generalized_cylinder_decomposition/Invalid_input.h>
#include <CGAL/Generalized_cylinder_decomposition/Named_parameters.h>
#include <CGAL/Generalized_cylinder_decomposition/Profile_slicer.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/bounding_box_diagonal.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/mesh_faces.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/parallel_loop.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/11_approximation/candidate_axes.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/11_approximation/control_points.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/11_approximation/non_crossing_sections.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/11_approximation/profile_selection.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/11_approximation/swept_surface.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/11_approximation/union_of_parts.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/1_slicing/AABB_tree_types.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/1_slicing/first_ray_hit.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/1_slicing/part_sections.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/9_labels/inner_walls.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <optional>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// How far the part's own faces reach past the end `end` of its axis along `direction`,
// counting only the vertices within `radius` of the axis line there.
template <class TriangleMesh, class VertexPointMap, class FaceRange>
double reach_past_end(const TriangleMesh& tm, const VertexPointMap& vpm, const FaceRange& part_faces, const Vec3& end,
                      const Vec3& direction, double radius)
{
  double reach = 0.;
  for (auto f : part_faces)
    for (auto v : vertices_around_face(halfedge(f, tm), tm)) {
      const Vec3 d = sub(to_array(get(vpm, v)), end);
      const double along = dot(d, direction);
      if (along <= reach) continue;
      if (norm(sub(d, scale(direction, along))) <= radius) reach = along;
    }
  return reach;
}

// How wide the part is at each of `steps` equal steps past the end `end` of its axis up to
// `reach` along `direction`, over `end_radius`, the width of its end profile: the largest
// distance from the axis line of the part's vertices within half a step of each (and
// within `radius` of the line); a step with no vertex keeps the width before it. `reach`
// is positive.
template <class TriangleMesh, class VertexPointMap, class FaceRange>
std::vector<double> widths_past_end(const TriangleMesh& tm, const VertexPointMap& vpm, const FaceRange& part_faces,
                                    const Vec3& end, const Vec3& direction, double radius, double reach,
                                    double end_radius, std::size_t steps)
{
  std::vector<double> widest(steps, -1.);
  const double step = reach / double(steps);
  for (auto f : part_faces)
    for (auto v : vertices_around_face(halfedge(f, tm), tm)) {
      const Vec3 d = sub(to_array(get(vpm, v)), end);
      const double along = dot(d, direction), across = norm(sub(d, scale(direction, along)));
      if (along < 0.5 * step || across > radius) continue;
      const std::size_t k = std::min(steps, std::size_t(std::lround(along / step)));
      if (k >= 1 && std::abs(along - double(k) * step) <= 0.5 * step) widest[k - 1] = std::max(widest[k - 1], across);
    }
  std::vector<double> widths(steps);
  double previous = 1.;
  for (std::size_t k = 0; k < steps; ++k)
    previous = widths[k] = widest[k] >= 0. && end_radius > 0. ? widest[k] / end_radius : previous;
  return widths;
}

inline double curve_radius(const Rectified_curve& curve)
{
  double radius = 0.;
  for (const Vec2& q : curve.samples) radius = std::max(radius, norm(q));
  return radius;
}

// The part's sections along its axis: those that lie mostly (half their length) on the
// part's own faces, each cut down to its stretches on them. Near a junction, a plane
// across the axis also cuts the neighbouring part; the part's own stretches there still
// describe it (a body's flanks where its legs leave it), joined across the neighbour,
// whose own sweep covers it.
template <class Slicer, class TriangleMesh, class VertexPointMap, class FaceRange, class PointRange>
std::vector<Section_points> cross_sections_of_part(const Slicer& slicer, const TriangleMesh& tm,
                                                   const VertexPointMap& vpm, const FaceRange& part_faces,
                                                   const PointRange& axis, double spacing, std::size_t wall)
{
  constexpr double own_share = 0.5;
  return own_stretches_of(part_sections(slicer, tm, vpm, part_faces, axis, spacing, wall), own_share);
}

// Whether the axis of a part, carried on from its end `end` along `direction`, leaves the
// shape through one of the part's own faces `part_faces`: an end on the surface, a flat
// cap or a rounded tip. Where it leaves through another part's face, the end is inside
// the shape, where the part meets another; a fan there would lie across the other part.
// Asked only where the two closures of an end score the same, so the part's faces are
// searched as they are rather than indexed for every sweep.
template <class Slicer, class FaceRange>
bool leaves_through_own_faces(const Slicer& slicer, const FaceRange& part_faces, const Vec3& end,
                              const Vec3& direction)
{
  using Geom_traits = typename Slicer::Geom_traits;
  const typename Geom_traits::Ray_3 ray(typename Geom_traits::Point_3(end[0], end[1], end[2]),
                                        typename Geom_traits::Vector_3(direction[0], direction[1], direction[2]));
  const auto hit = first_ray_hit(slicer.aabb_tree(), ray, slicer.face_index_map());
  return hit && std::find(part_faces.begin(), part_faces.end(), hit->second) != part_faces.end();
}

// The triangles of `soup`, as the AABB trees of Triangle_tree_types take them.
template <class GeomTraits>
typename Triangle_tree_types<GeomTraits>::Triangles soup_triangles(const Triangle_soup& soup)
{
  const auto point = [](const Vec3& q) { return typename GeomTraits::Point_3(q[0], q[1], q[2]); };
  typename Triangle_tree_types<GeomTraits>::Triangles triangles;
  for (const auto& t : soup.triangles)
    triangles.emplace_back(point(soup.points[t[0]]), point(soup.points[t[1]]), point(soup.points[t[2]]));
  return triangles;
}

// The sums, over every `stride`-th of `triangles` (at most about `distances` of them), of
// their areas and of their areas times the distances of their centroids to the mesh.
struct Distance_to_mesh
{
  double weighted_distance = 0., area = 0.;
  std::size_t stride = 1;
};

// The sums of Distance_to_mesh for `triangles`.
template <class Slicer, class Triangles>
Distance_to_mesh distance_to_mesh(const Slicer& slicer, const Triangles& triangles, std::size_t distances)
{
  Distance_to_mesh sums;
  sums.stride = std::max<std::size_t>(1, triangles.size() / distances);
  for (std::size_t i = 0; i < triangles.size(); i += sums.stride) {
    const auto& t = triangles[i];
    const double area = std::sqrt(CGAL::to_double(t.squared_area()));
    sums.weighted_distance +=
        area * std::sqrt(CGAL::to_double(slicer.aabb_tree().squared_distance(CGAL::centroid(t[0], t[1], t[2]))));
    sums.area += area;
  }
  return sums;
}

// The three ways to close an end of a part's swept surface: the end ring repeated where
// the part's faces end, left open (`open`); the rings past it that carry it on and narrow
// it as the part narrows there, left open (`narrowed`); the same rings closed by a fan
// (`capped`). Both sets of rings are empty where no face reaches past the end.
enum class End_closure { open, narrowed, capped };

struct End_closures
{
  Vec3 end, outward;
  double radius = 0.;  // of the part's faces counted past the end, from the axis line
  std::vector<Vec3> ring;
  std::vector<std::vector<Vec3>> narrowed, open;
};

// The surface that closes an end: its end ring, the rings past it, and the fan when capped.
inline Triangle_soup closure_surface(const End_closures& closures, End_closure closure)
{
  Triangle_soup piece;
  std::vector<std::vector<Vec3>> rings{closures.ring};
  const auto& past = closure == End_closure::open ? closures.open : closures.narrowed;
  rings.insert(rings.end(), past.begin(), past.end());
  const std::optional<Vec3> apex =
      closure == End_closure::capped ? std::optional<Vec3>(ring_centre(rings.back())) : std::nullopt;
  add_swept_surface(piece, rings, true, {std::nullopt, apex});
  return piece;
}

// How badly a closure `piece` of a part's end fits there, the two halves of the errors
// M12 and M21 at that end: the area-weighted distance from the part's faces past the end
// (`past`: their centroids and areas) to the piece, plus that from the piece's triangles to
// the mesh; each sum over at most `distances` of them, evenly spread, scaled up.
template <class Slicer>
double closure_misfit(const Slicer& slicer, const std::vector<std::pair<Vec3, double>>& past,
                      const Triangle_soup& piece)
{
  constexpr std::size_t distances = 256;
  using Geom_traits = typename Slicer::Geom_traits;
  using Point_3 = typename Geom_traits::Point_3;
  using Tree_types = Triangle_tree_types<Geom_traits>;
  const auto point = [](const Vec3& q) { return Point_3(q[0], q[1], q[2]); };
  const typename Tree_types::Triangles triangles = soup_triangles<Geom_traits>(piece);
  double to_piece = 0.;
  if (!triangles.empty()) {
    typename Tree_types::Tree tree(triangles.begin(), triangles.end());
    tree.accelerate_distance_queries();
    const std::size_t stride = std::max<std::size_t>(1, past.size() / distances);
    for (std::size_t i = 0; i < past.size(); i += stride)
      to_piece += past[i].second * std::sqrt(CGAL::to_double(tree.squared_distance(point(past[i].first))));
    to_piece *= double(stride);
  }
  const Distance_to_mesh to_mesh = distance_to_mesh(slicer, triangles, distances);
  return to_piece + double(to_mesh.stride) * to_mesh.weighted_distance;
}

// The centroids and areas of the faces of `part_faces` past the plane through `end`
// across `outward`, within `radius` of the axis line.
template <class TriangleMesh, class VertexPointMap, class FaceRange>
std::vector<std::pair<Vec3, double>> faces_past_end(const TriangleMesh& tm, const VertexPointMap& vpm,
                                                    const FaceRange& part_faces, const Vec3& end,
                                                    const Vec3& outward, double radius)
{
  std::vector<std::pair<Vec3, double>> past;
  for (auto f : part_faces) {
    const auto corners = face_points(f, tm, vpm);
    const Vec3 centroid = triangle_centroid(corners);
    const Vec3 d = sub(centroid, end);
    const double along = dot(d, outward);
    if (along > 0. && norm(sub(d, scale(outward, along))) <= radius)
      past.emplace_back(centroid, triangle_area(corners));
  }
  return past;
}

// How an end of a part is best closed: of the closures, the one that fits the part's faces
// past the end and the mesh best (closure_misfit), the first of equals in the order
// capped (only for a closed part), narrowed, open; where they all score the same, capped
// where the axis carried on leaves the shape through the part's own faces
// (leaves_through_own_faces), and open otherwise. Where no face reaches past the end, the
// open ends add nothing and the fan is kept only if it lies on the mesh.
template <class Slicer, class TriangleMesh, class VertexPointMap, class FaceRange>
End_closure best_end_closure(const Slicer& slicer, const TriangleMesh& tm, const VertexPointMap& vpm,
                             const FaceRange& part_faces, const End_closures& closures, bool closed)
{
  const auto past = faces_past_end(tm, vpm, part_faces, closures.end, closures.outward, closures.radius);
  const double open = closure_misfit(slicer, past, closure_surface(closures, End_closure::open));
  const double narrowed = closure_misfit(slicer, past, closure_surface(closures, End_closure::narrowed));
  if (!closed) return narrowed < open ? End_closure::narrowed : End_closure::open;
  const double capped = closure_misfit(slicer, past, closure_surface(closures, End_closure::capped));
  if (capped == open && capped == narrowed)
    return leaves_through_own_faces(slicer, part_faces, closures.end, closures.outward) ? End_closure::capped
                                                                                        : End_closure::open;
  if (capped <= narrowed && capped <= open) return End_closure::capped;
  return narrowed <= open ? End_closure::narrowed : End_closure::open;
}

// The rings of a part's swept surface, and which of its ends are capped.
struct Part_rings
{
  std::vector<std::vector<Vec3>> rings;
  std::array<bool, 2> capped{false, false};
};

// The rings of the swept surface of a part: its interpolated rings and, at each end, up to
// where the part's own faces end along the axis, a cap (an end on the surface: the end
// ring carried on and narrowed as the part narrows there, then closed by a fan, so that a
// flat end is closed flat and a rounded one rounded), the same narrowed rings left open (an
// end inside the shape where the part narrows into another) or the end ring repeated
// there and left open (an end inside the shape, where the part meets another), as
// best_end_closure chooses.
template <class Slicer, class TriangleMesh, class VertexPointMap, class FaceRange>
Part_rings part_rings(const Slicer& slicer, const TriangleMesh& tm, const VertexPointMap& vpm,
                      const FaceRange& part_faces, const Sliced_part& part,
                      const std::vector<Rectified_curve>& simplified)
{
  constexpr std::size_t narrowing_steps = 4;
  Part_rings result{interpolated_rings(part, simplified)};
  auto& rings = result.rings;
  const std::array<Vec3, 2> outwards{scale(part.frames.front().n, -1.), part.frames.back().n};
  const std::array<Vec3, 2> ends{part.axis_points.front(), part.axis_points.back()};
  const std::array<double, 2> end_radius{curve_radius(part.curves.front()), curve_radius(part.curves.back())};
  std::array<std::vector<std::vector<Vec3>>, 2> past_ends;
  for (int end = 0; end < 2; ++end) {
    End_closures closures{ends[end], outwards[end], 1.5 * end_radius[end], end == 0 ? rings.front() : rings.back(),
                          {}, {}};
    const double reach = reach_past_end(tm, vpm, part_faces, closures.end, closures.outward, closures.radius);
    if (reach > 0.) {
      closures.open.push_back(moved_ring(closures.ring, closures.outward, reach));
      const std::vector<double> widths = widths_past_end(tm, vpm, part_faces, closures.end, closures.outward,
                                                         closures.radius, reach, end_radius[end], narrowing_steps);
      for (std::size_t k = 0; k < narrowing_steps; ++k)
        closures.narrowed.push_back(narrowed_ring(closures.ring, closures.end, closures.outward,
                                                  reach * double(k + 1) / double(narrowing_steps), widths[k]));
    }
    const End_closure closure = best_end_closure(slicer, tm, vpm, part_faces, closures, part.closed);
    result.capped[end] = closure == End_closure::capped;
    past_ends[end] = closure == End_closure::open ? std::move(closures.open) : std::move(closures.narrowed);
  }
  rings.insert(rings.begin(), past_ends[0].rbegin(), past_ends[0].rend());
  rings.insert(rings.end(), past_ends[1].begin(), past_ends[1].end());
  return result;
}

// The fans that close the ends of `rings`: at the capped ones (`all_ends` false) or at
// both (true).
inline std::array<std::optional<Vec3>, 2> end_apexes(const Part_rings& rings, bool all_ends)
{
  std::array<std::optional<Vec3>, 2> apexes;
  if (all_ends || rings.capped[0]) apexes[0] = ring_centre(rings.rings.front());
  if (all_ends || rings.capped[1]) apexes[1] = ring_centre(rings.rings.back());
  return apexes;
}

// Adds the surface swept through `rings` to `soup`, with the fans of its capped ends;
// returns false, adding nothing, when there is nothing to sweep.
inline bool add_rings_surface(Triangle_soup& soup, const Part_rings& rings, bool closed)
{
  if (rings.rings.size() < 2 && !rings.capped[0] && !rings.capped[1]) return false;
  add_swept_surface(soup, rings.rings, closed, end_apexes(rings, false));
  return true;
}

// How far the surface of `part` swept through `simplified` (its chosen curves, through
// their control points) is from the part: the mean distance from the part's faces (their
// centroids) to it, plus the mean distance, by area, from its triangles (their centroids)
// to the mesh; infinite when nothing can be swept.
template <class Slicer, class TriangleMesh, class VertexPointMap, class FaceRange>
double sweep_misfit(const Slicer& slicer, const TriangleMesh& tm, const VertexPointMap& vpm,
                    const FaceRange& part_faces, const Sliced_part& part,
                    const std::vector<Rectified_curve>& simplified)
{
  using Geom_traits = typename Slicer::Geom_traits;
  using Point_3 = typename Geom_traits::Point_3;
  using Tree_types = Triangle_tree_types<Geom_traits>;
  constexpr std::size_t distances = 2000;
  if (part.curves.empty()) return std::numeric_limits<double>::infinity();
  const auto point = [](const Vec3& q) { return Point_3(q[0], q[1], q[2]); };
  Triangle_soup soup;
  add_rings_surface(soup, part_rings(slicer, tm, vpm, part_faces, part, simplified), part.closed);
  if (soup.triangles.empty()) return std::numeric_limits<double>::infinity();
  const typename Tree_types::Triangles triangles = soup_triangles<Geom_traits>(soup);
  typename Tree_types::Tree sweep(triangles.begin(), triangles.end());
  sweep.accelerate_distance_queries();

  const std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor> faces_of_part(part_faces.begin(),
                                                                                               part_faces.end());
  const std::size_t face_stride = std::max<std::size_t>(1, faces_of_part.size() / distances);
  double part_to_sweep = 0.;
  std::size_t counted = 0;
  for (std::size_t i = 0; i < faces_of_part.size(); i += face_stride, ++counted) {
    const Vec3 centroid = triangle_centroid(face_points(faces_of_part[i], tm, vpm));
    part_to_sweep += std::sqrt(CGAL::to_double(sweep.squared_distance(point(centroid))));
  }
  part_to_sweep /= double(std::max<std::size_t>(counted, 1));

  const Distance_to_mesh sweep_to_mesh = distance_to_mesh(slicer, triangles, distances);
  return part_to_sweep + (sweep_to_mesh.area > 0. ? sweep_to_mesh.weighted_distance / sweep_to_mesh.area : 0.);
}

// The curves of `part` under a budget of its own, `profiles` profile curves and
// `control_points` control points, as the whole shape's budget chooses them; the profiles
// are recorded in `part.chosen`.
inline std::vector<Rectified_curve> budgeted_curves(Sliced_part& part, std::size_t profiles, std::size_t control_points)
{
  std::vector<Sliced_part> alone(1, std::move(part));
  choose_profiles(alone, profiles);
  part = std::move(alone.front());
  std::vector<Controlled_curve> curves;
  for (std::size_t i : part.chosen) curves.push_back({&part.curves[i], {}});
  choose_control_points(curves, control_points);
  std::vector<Rectified_curve> simplified;
  for (const Controlled_curve& c : curves) simplified.push_back(curve_through_controls(c));
  return simplified;
}

// A part with the ways it can be swept: along each candidate axis, its sections free of
// folds, rectified.
template <class Cylinder>
struct Part_sweeps
{
  const Cylinder* cylinder = nullptr;
  std::vector<Sliced_part> candidates;
};

// The ways the part `gc` can be swept: along the decomposition's axis, the part's three
// principal axes, and the axes through the centroids of each one's sections, twice over,
// the sections free of folds along each; those with no section are left out.
template <class Slicer, class TriangleMesh, class VertexPointMap, class Cylinder>
Part_sweeps<Cylinder> part_sweeps(const Slicer& slicer, const TriangleMesh& tm, const VertexPointMap& vpm,
                                  const Cylinder& gc, double spacing)
{
  constexpr int centring_rounds = 2;
  constexpr std::size_t samples_per_profile = 64;
  std::vector<std::vector<Vec3>> axes(1);
  for (const auto& p : gc.axis) axes.front().push_back(to_array(p));
  for (auto& axis : principal_axes(tm, vpm, gc.faces)) axes.push_back(std::move(axis));
  Part_sweeps<Cylinder> sweeps;
  sweeps.cylinder = &gc;
  for (std::vector<Vec3>& axis : axes)
    for (int round = 0; round <= centring_rounds && axis.size() >= 2; ++round) {
      const std::vector<Section_points> sections =
          non_crossing_sections(cross_sections_of_part(slicer, tm, vpm, gc.faces, axis, spacing, part_wall(gc)));
      axis = axis_through_centroids(sections);
      if (!sections.empty()) sweeps.candidates.push_back(rectified_about_axis(sections, samples_per_profile));
    }
  return sweeps;
}

// The index of the candidate of `sweeps` that sweeps the surface nearest to the part
// (`sweep_misfit`; ties to the first) with `profiles` profile curves and `control_points`
// control points, or with every profile and control point when `profiles` is 0.
template <class Slicer, class TriangleMesh, class VertexPointMap, class Cylinder>
std::size_t best_sweep(const Slicer& slicer, const TriangleMesh& tm, const VertexPointMap& vpm,
                       Part_sweeps<Cylinder>& sweeps, std::size_t profiles, std::size_t control_points)
{
  std::size_t best = 0;
  double best_misfit = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < sweeps.candidates.size(); ++c) {
    Sliced_part& part = sweeps.candidates[c];
    std::vector<Rectified_curve> simplified;
    if (profiles == 0) {
      part.chosen.clear();
      for (std::size_t i = 0; i < part.curves.size(); ++i) part.chosen.push_back(i);
      simplified = part.curves;
    } else {
      simplified = budgeted_curves(part, profiles, control_points);
    }
    const double misfit = sweep_misfit(slicer, tm, vpm, sweeps.cylinder->faces, part, simplified);
    if (misfit < best_misfit) {
      best_misfit = misfit;
      best = c;
    }
  }
  return best;
}

// The control points of the parts' chosen profile curves over the whole shape, as many as
// `counts` asks for, recorded in it; returns the curves, part after part.
inline std::vector<Controlled_curve> controlled_curves(const std::vector<Sliced_part>& parts,
                                                       Approximation_counts& counts)
{
  std::vector<Controlled_curve> curves;
  for (const auto& part : parts)
    for (std::size_t i : part.chosen) curves.push_back({&part.curves[i], {}});
  counts.control_points = choose_control_points(curves, counts.requested_control_points);
  return curves;
}

// Fills `parts` with the parts swept as their share of the budget describes them best,
// `described[k]` the cylinder of part k, and `curves` with their chosen curves
// (`controlled_curves`); the budget is `profiles` and `control_points`, by default 10 profiles
// per part and 10 control points per profile, and `counts` records it. An axis is chosen
// twice: at full resolution first, which shares the budget out among the parts, then
// under each part's share, since a part given one or two profiles is described best
// along an axis whose chosen profiles say the most of it, not the one whose dense sections do
// (a bent, flat trunk is swept best through its lengthwise silhouettes, but its two end
// silhouettes are slivers).
template <class ConcurrencyTag, class Slicer, class TriangleMesh, class VertexPointMap, class CylinderRange>
void budgeted_parts(const Slicer& slicer, const TriangleMesh& tm, const VertexPointMap& vpm,
                    const CylinderRange& cylinders, double spacing, std::optional<std::size_t> profiles,
                    std::optional<std::size_t> control_points, Approximation_counts& counts,
                    std::vector<Sliced_part>& parts, std::vector<Controlled_curve>& curves,
                    std::vector<const typename CylinderRange::value_type*>& described)
{
  using Cylinder = typename CylinderRange::value_type;
  std::vector<const Cylinder*> with_axis;
  for (const Cylinder& gc : cylinders)
    if (gc.is_measured && gc.axis.size() >= 2) with_axis.push_back(&gc);
  std::vector<Part_sweeps<Cylinder>> all_sweeps(with_axis.size());
  std::vector<std::size_t> choice(with_axis.size(), 0);
  parallel_loop_without_progress<ConcurrencyTag>(with_axis.size(), [&](std::size_t k) {
    all_sweeps[k] = part_sweeps(slicer, tm, vpm, *with_axis[k], spacing);
    if (!all_sweeps[k].candidates.empty()) choice[k] = best_sweep(slicer, tm, vpm, all_sweeps[k], 0, 0);
  });
  std::vector<Part_sweeps<Cylinder>> sweeps;
  for (std::size_t k = 0; k < with_axis.size(); ++k) {
    if (all_sweeps[k].candidates.empty()) continue;
    parts.push_back(all_sweeps[k].candidates[choice[k]]);
    described.push_back(with_axis[k]);
    sweeps.push_back(std::move(all_sweeps[k]));
  }
  counts.requested_profiles = profiles ? *profiles : 10 * parts.size();
  counts.profiles = choose_profiles(parts, counts.requested_profiles);
  counts.requested_control_points = control_points ? *control_points : 10 * counts.profiles;
  curves = controlled_curves(parts, counts);

  std::vector<std::size_t> profile_share(parts.size()), control_share(parts.size());
  for (std::size_t p = 0, next_curve = 0; p < parts.size(); ++p) {
    profile_share[p] = parts[p].chosen.size();
    for (std::size_t k = 0; k < profile_share[p]; ++k) control_share[p] += curves[next_curve++].controls.size();
  }
  choice.assign(parts.size(), 0);
  parallel_loop_without_progress<ConcurrencyTag>(parts.size(), [&](std::size_t p) {
    choice[p] = best_sweep(slicer, tm, vpm, sweeps[p], profile_share[p], control_share[p]);
  });
  for (std::size_t p = 0; p < parts.size(); ++p) parts[p] = sweeps[p].candidates[choice[p]];
  counts.profiles = choose_profiles(parts, counts.requested_profiles);
  curves = controlled_curves(parts, counts);
}

// The swept surfaces of the parts, each with the solid it bounds (see union_of_parts.h);
// `curves` are the chosen profile curves of all parts, in part order, with their control
// points.
template <class Slicer, class TriangleMesh, class VertexPointMap, class Cylinder>
std::vector<Swept_part> swept_parts(const Slicer& slicer, const TriangleMesh& tm, const VertexPointMap& vpm,
                                    const std::vector<Sliced_part>& parts,
                                    const std::vector<Controlled_curve>& curves,
                                    const std::vector<const Cylinder*>& described)
{
  std::vector<Swept_part> swept(parts.size());
  std::size_t next_curve = 0;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    std::vector<Rectified_curve> simplified;
    for (std::size_t k = 0; k < parts[p].chosen.size(); ++k)
      simplified.push_back(curve_through_controls(curves[next_curve++]));
    const Part_rings rings = part_rings(slicer, tm, vpm, described[p]->faces, parts[p], simplified);
    if (!add_rings_surface(swept[p].surface, rings, parts[p].closed)) continue;
    swept[p].is_cavity_wall = part_wall(*described[p]) > 0;
    if (parts[p].closed && !swept[p].is_cavity_wall) {
      swept[p].solid.emplace();
      add_swept_surface(*swept[p].solid, rings.rings, true, end_apexes(rings, true));
    }
  }
  return swept;
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition

/*!
\ingroup PkgGeneralizedCylinderDecompositionRef

builds the skeleton+profile approximation of a decomposed mesh (paper section 6, the
progressive approximation of its Figure 22 and Table 2) under a budget of profile curves
`#P` and control points `#C` over the whole shape.

Each part with an axis is cut by planes orthogonal to an axis, every 0.01 of the
bounding-box diagonal, and the profiles rectified in a frame carried along the axis. The
axis is, of the decomposition's axis of the part, the part's three principal axes (those
of its faces' covariance, straight through its extent) and the axes through the centroids
of each one's sections (twice over, as ROSA centres its points), the one along which the
part's profiles sweep the surface nearest to the part (the mean distance from the part's
faces to the sweep plus that from the sweep to the mesh) with the part's share of the
budget: the axes are first compared with every dense profile, which shares the budget out
among the parts (below), then again with the profiles and control points the part's
share chooses along each, and the budget is shared out anew along the winners. The
decomposition's axis is the one its measure was computed on, and for a blob-like part (a
body, a vase's belly) it may run at a slant or across the part, whose planes cut it
lengthwise; and a part given few profiles is described best along an axis whose end
profiles say the most of it (a bent, flat trunk is swept closest through its lengthwise
sections, but its two end ones are slivers). Of the sections
along an axis, those that lie on the part's own faces for half their length are kept, cut
down to their stretches on them (near a junction a plane also cuts the neighbour, which
its own sweep describes), and of them the longest run in which each lies wholly ahead of
the previous one's plane and that one wholly behind its own, so that no sweep folds over
itself.

A part swept with one profile sweeps the one at the middle of its axis unchanged along it;
with more, its two end profiles and those between them. How badly a part is described is
the sum, over its dense profiles, of the mean distance from each to the curve the sweep
puts in its plane (linearly interpolated between the chosen profiles), not the Hausdorff
distance: the errors are mean distances between the surfaces, and a section that grazes a
neighbour at one point is better described than one wrong all round. For each number of
profiles, where they lie along a part is chosen to make that sum least (dynamic
programming over the sections), rather than one at a time, the farthest from the
interpolation of its neighbours first, as the measure's recursive insertion does. The
profile curves are shared out over the whole shape: each part begins with one, and then,
while the budget allows, the next go to the part where they lower the sum most per
profile, up to three at a time (a second profile may gain nothing alone: it trades the
middle profile for the two ends). A part that does not vary along its axis keeps its one
profile, and the profiles go to the parts that do. The control points are chosen by the
recursive insertion over all the chosen curves (three to
begin with on a closed curve, the ends on an open one), the farthest sample from the
polygon through them first. Each curve is then drawn from its control points as is
nearest (in mean distance) to its profile: the polygon or the centripetal Catmull-Rom
spline through the samples chosen, or the polygon or the closed cubic B-spline on as many
control points placed where their curve is nearest to the profile's samples, by least
squares (with three rounds of moving each sample's parameter to its nearest point on the
curve). The paper interpolates control points to higher order; a spline bulges past a
rectangle's corners, where the polygon keeps them; and six control points placed by least
squares describe a 2 by 1 ellipse with less than half the mean distance of those at its
samples. The surface of a part is swept: at each dense plane, the
interpolation of its neighbouring profile curves (matched with the best cyclic offset),
placed about the axis: linear between the two around it, as the measure assumes, or along
the Catmull-Rom spline through the four around it at their places along the axis (the
paper's higher-order interpolation), whichever is nearer (in mean distance) to the part's
dense profiles.

A part keeps its length. At an end on the surface (a capped or rounded end), a closed
part's end ring is carried on to where the part's faces end along the axis, narrowed in
four steps as the part narrows there, and closed by a fan, so that a flat end is closed
flat and a rounded one rounded. At an end inside the shape, where it meets another part,
it is carried on as far and left open, either narrowed in the same way (a limb narrowing
into a joint) or as its end ring repeated: a fan there would lie across the other part.
Each end takes the closure that fits best there: the distance, by area, from the part's
faces past the end to it, plus that from it to the mesh; where they all score the same, it
is capped when the axis, carried on past it, leaves the shape through one of the part's
own faces. A part cut open by the mesh's border is an open strip. Each wall of a hollow
part (see `Generalized_cylinder::inner_walls`) is swept as a part of its own, along its
own axis, through its own faces, and counts in `#G`. Parts without an axis (joints, or
parts the measure could not describe) are left out and counted.

The approximation is the surface of the union of the parts' solids (each closed part with
its open ends closed), with the walls of cavities: where parts overlap, the triangles of a
part that lie inside another part's solid, and farther from the mesh than a quarter of the
planes' spacing, are left out (an end reaching into the neighbouring part, a profile
closed across the joint where a neighbour leaves it). Within that distance of the mesh
they are kept: where two parts overlap on the surface, each keeps what describes it there.
The parts are not stitched: the output is a triangle soup of the parts' pieces, made a
polygon mesh by CGAL's orientation of polygon soups.

\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
        `CGAL::Parallel_if_available_tag` (the default): the parts' axes are compared on
        TBB's threads with a parallel tag and TBB linked. The result does not depend on it.
\tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`, triangulated
\tparam CylinderRange a range of `Generalized_cylinder_decomposition::Generalized_cylinder<TriangleMesh, GeomTraits>`
\tparam OutputMesh a model of `MutableFaceGraph`
\tparam NamedParameters a sequence of named parameters

\param tm the decomposed mesh
\param cylinders the parts, as the `generalized_cylinders` output of
       `CGAL::generalized_cylinder_decomposition()` wrote them
\param output receives the approximation (what it held is kept, the parts are added)
\param np an optional sequence of named parameters among the ones listed below; begin
       the chain with a package parameter to chain CGAL's

\cgalNamedParamsBegin
  \cgalParamNBegin{number_of_profiles}
    \cgalParamDescription{`#P`, the most profile curves over the whole shape; at least one per part is
                          used, and fewer than asked when no further profile would lower the error
                          (`Approximation_counts::profiles` says how many)}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{10 per part with an axis}
  \cgalParamNEnd
  \cgalParamNBegin{number_of_control_points}
    \cgalParamDescription{`#C`, the control points of the profile curves over the whole shape;
                          at least three per closed curve and two per open one are used}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{10 per profile curve}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{the points of the vertices of `tm`}
    \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
  \cgalParamNEnd
  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{an instance of the geometric traits}
    \cgalParamType{a model of `GeneralizedCylinderDecompositionTraits`}
    \cgalParamDefault{the kernel of the point type, from `CGAL::Kernel_traits`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns `#G`, `#P` and `#C` as built, the budget asked for and the parts left out
\throws Generalized_cylinder_decomposition::Invalid_input when `tm` has no face, no extent, or a face that is not a triangle
*/
template <class ConcurrencyTag = Parallel_if_available_tag, class TriangleMesh, class CylinderRange,
          class OutputMesh, class NamedParameters = parameters::Default_named_parameters>
Generalized_cylinder_decomposition::Approximation_counts
approximate_shape(const TriangleMesh& tm, const CylinderRange& cylinders, OutputMesh& output,
                  const NamedParameters& np = parameters::default_values())
{
  namespace GCD = Generalized_cylinder_decomposition;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using Geom_traits = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using Vertex_point_map = typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type;
  using Slicer = GCD::Profile_slicer<TriangleMesh, Geom_traits, Vertex_point_map>;

  const Vertex_point_map vpm =
      choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, tm));
  if (faces(tm).empty()) throw GCD::Invalid_input("approximate_shape: the mesh has no face");
  const Slicer slicer(tm, vpm, choose_parameter<Geom_traits>(get_parameter(np, internal_np::geom_traits)));
  const double diagonal = GCD::internal::bounding_box_diagonal(tm, vpm);
  if (!(diagonal > 0.)) throw GCD::Invalid_input("approximate_shape: the mesh has no extent");

  const std::optional<std::size_t> profiles =
      choose_parameter(get_parameter(np, internal_np::gcd_number_of_profiles), std::optional<std::size_t>());
  const std::optional<std::size_t> control_points =
      choose_parameter(get_parameter(np, internal_np::gcd_number_of_control_points), std::optional<std::size_t>());
  GCD::Approximation_counts counts;
  std::vector<GCD::internal::Sliced_part> parts;
  std::vector<GCD::internal::Controlled_curve> curves;
  std::vector<const typename CylinderRange::value_type*> part_cylinders;
  const auto walls = GCD::internal::wall_cylinders(cylinders);
  const double spacing = 0.01 * diagonal;
  GCD::internal::budgeted_parts<ConcurrencyTag>(slicer, tm, vpm, walls, spacing, profiles, control_points, counts,
                                                parts, curves, part_cylinders);
  counts.cylinders = parts.size();
  counts.parts_left_out = walls.size() - parts.size();
  // on the mesh at the sections' resolution: within a quarter of their spacing
  const double on_mesh_distance = 0.25 * spacing;
  const auto on_mesh = [&](const typename Geom_traits::Point_3& point) {
    return CGAL::to_double(slicer.aabb_tree().squared_distance(point)) <= on_mesh_distance * on_mesh_distance;
  };
  GCD::internal::write_soup(GCD::internal::union_surface<Geom_traits>(
                                GCD::internal::swept_parts(slicer, tm, vpm, parts, curves, part_cylinders), on_mesh),
                            output);
  return counts;
}

}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_APPROXIMATE_SHAPE_H
