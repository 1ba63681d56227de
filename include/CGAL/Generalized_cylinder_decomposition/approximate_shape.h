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
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/vector_math.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/11_approximation/candidate_axes.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/11_approximation/control_points.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/11_approximation/non_crossing_sections.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/11_approximation/profile_selection.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/11_approximation/swept_surface.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/1_slicing/AABB_tree_types.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/1_slicing/part_sections.h>

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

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

// The part's sections along its axis: those that cross the part's own faces (their
// normals at least 60 degrees from the axis) for at least 0.8 of their length, which
// leaves out planes that cut a neighbouring part or run along a cap; when that leaves less
// than half of the sections that lie mostly (half their length) on the part's faces, the
// latter, for a part whose axis the measure drew at a slant to its faces.
template <class Slicer, class TriangleMesh, class VertexPointMap, class FaceRange, class PointRange>
std::vector<Section_points> cross_sections_of_part(const Slicer& slicer, const TriangleMesh& tm,
                                                   const VertexPointMap& vpm, const FaceRange& part_faces,
                                                   const PointRange& axis, double spacing)
{
  const std::vector<Part_section> sections = part_sections(slicer, tm, vpm, part_faces, axis, spacing);
  std::vector<Section_points> crossing = sections_with(sections, &Part_section::wall_length, 0.8);
  std::vector<Section_points> mostly_own = sections_with(sections, &Part_section::own_length, 0.5);
  return 2 * crossing.size() >= mostly_own.size() ? crossing : mostly_own;
}

// The swept surface of a part, added to `soup`: its rings and, at each end, up to where
// the part's own faces end along the axis, either a cap (an end on the surface: the end
// ring carried on and narrowed as the part narrows there, then closed by a fan, so that a
// flat end is closed flat and a rounded one rounded) or the end ring repeated there and
// left open (an end inside the shape, where the part meets another).
// `squared_distance_to_surface(p)` is that of point p to the mesh.
template <class TriangleMesh, class VertexPointMap, class FaceRange, class SquaredDistance>
void add_part_surface(Triangle_soup& soup, const TriangleMesh& tm, const VertexPointMap& vpm,
                      const FaceRange& part_faces, const Sliced_part& part,
                      const std::vector<Rectified_curve>& simplified,
                      const SquaredDistance& squared_distance_to_surface)
{
  constexpr std::size_t cap_steps = 4;
  std::vector<std::vector<Vec3>> rings = interpolated_rings(part, simplified);
  const std::array<Vec3, 2> outwards{scale(part.frames.front().n, -1.), part.frames.back().n};
  const std::array<Vec3, 2> ends{part.axis_points.front(), part.axis_points.back()};
  const std::array<double, 2> end_radius{curve_radius(part.curves.front()), curve_radius(part.curves.back())};
  std::array<std::vector<std::vector<Vec3>>, 2> past_ends;
  std::array<bool, 2> capped{false, false};
  for (int end = 0; end < 2; ++end) {
    const double reach = reach_past_end(tm, vpm, part_faces, ends[end], outwards[end], 1.5 * end_radius[end]);
    const std::vector<Vec3>& ring = end == 0 ? rings.front() : rings.back();
    // whether an end is on the surface is decided on the part's own end profile, whatever
    // the budget made of it, so that every budget sweeps a part to the same ends
    const std::size_t own = end == 0 ? 0 : part.curves.size() - 1;
    capped[end] = part.closed && ring_ends_on_surface(moved_ring(placed_ring(part, part.curves[own], own, 0),
                                                                 outwards[end], reach),
                                                      squared_distance_to_surface);
    if (!(reach > 0.)) continue;
    if (!capped[end]) {
      past_ends[end].push_back(moved_ring(ring, outwards[end], reach));
      continue;
    }
    const std::vector<double> widths = widths_past_end(tm, vpm, part_faces, ends[end], outwards[end],
                                                       1.5 * end_radius[end], reach, end_radius[end], cap_steps);
    for (std::size_t k = 0; k < cap_steps; ++k)
      past_ends[end].push_back(
          narrowed_ring(ring, ends[end], outwards[end], reach * double(k + 1) / double(cap_steps), widths[k]));
  }
  rings.insert(rings.begin(), past_ends[0].rbegin(), past_ends[0].rend());
  rings.insert(rings.end(), past_ends[1].begin(), past_ends[1].end());
  if (rings.size() < 2 && !capped[0] && !capped[1]) return;
  add_swept_surface(soup, rings, part.closed,
                    {capped[0] ? std::optional<Vec3>(ring_centre(rings.front())) : std::nullopt,
                     capped[1] ? std::optional<Vec3>(ring_centre(rings.back())) : std::nullopt});
}

// How far the surface swept through every one of `sections` is from the part: the mean
// distance from the part's faces (their centroids) to it, plus the mean distance, by area,
// from its triangles (their centroids) to the mesh; infinite when nothing can be swept.
template <class Slicer, class TriangleMesh, class VertexPointMap, class FaceRange>
double sweep_misfit(const Slicer& slicer, const TriangleMesh& tm, const VertexPointMap& vpm,
                    const FaceRange& part_faces, const std::vector<Section_points>& sections)
{
  using Geom_traits = typename Slicer::Geom_traits;
  using Point_3 = typename Geom_traits::Point_3;
  using Tree_types = Triangle_tree_types<Geom_traits>;
  constexpr std::size_t samples_per_profile = 64, distances = 2000;
  if (sections.empty()) return std::numeric_limits<double>::infinity();
  Sliced_part part = rectified_about_axis(sections, samples_per_profile);
  for (std::size_t i = 0; i < part.curves.size(); ++i) part.chosen.push_back(i);
  const auto point = [](const Vec3& q) { return Point_3(q[0], q[1], q[2]); };
  Triangle_soup soup;
  add_part_surface(soup, tm, vpm, part_faces, part, part.curves,
                   [&](const Vec3& q) { return CGAL::to_double(slicer.aabb_tree().squared_distance(point(q))); });
  if (soup.triangles.empty()) return std::numeric_limits<double>::infinity();
  typename Tree_types::Triangles triangles;
  for (const auto& t : soup.triangles)
    triangles.emplace_back(point(soup.points[t[0]]), point(soup.points[t[1]]), point(soup.points[t[2]]));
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

  const std::size_t triangle_stride = std::max<std::size_t>(1, triangles.size() / distances);
  double sweep_to_mesh = 0., sweep_area = 0.;
  for (std::size_t i = 0; i < triangles.size(); i += triangle_stride) {
    const double area = std::sqrt(CGAL::to_double(triangles[i].squared_area()));
    const Point_3 centroid = CGAL::centroid(triangles[i][0], triangles[i][1], triangles[i][2]);
    sweep_to_mesh += area * std::sqrt(CGAL::to_double(slicer.aabb_tree().squared_distance(centroid)));
    sweep_area += area;
  }
  return part_to_sweep + (sweep_area > 0. ? sweep_to_mesh / sweep_area : 0.);
}

// The sections the part `gc` is swept through: those, free of folds, along the axis that
// describes the part best (`sweep_misfit`; ties to the first) of the decomposition's axis,
// the part's three principal axes, and the axes through the centroids of each one's
// sections, twice over.
template <class Slicer, class TriangleMesh, class VertexPointMap, class Cylinder>
std::vector<Section_points> sweepable_sections(const Slicer& slicer, const TriangleMesh& tm,
                                               const VertexPointMap& vpm, const Cylinder& gc, double spacing)
{
  constexpr int centring_rounds = 2;
  std::vector<std::vector<Vec3>> axes(1);
  for (const auto& p : gc.axis) axes.front().push_back(to_array(p));
  for (auto& axis : principal_axes(tm, vpm, gc.faces)) axes.push_back(std::move(axis));
  std::vector<Section_points> best;
  double best_misfit = std::numeric_limits<double>::infinity();
  for (std::vector<Vec3>& axis : axes)
    for (int round = 0; round <= centring_rounds && axis.size() >= 2; ++round) {
      std::vector<Section_points> sections =
          non_crossing_sections(cross_sections_of_part(slicer, tm, vpm, gc.faces, axis, spacing));
      const double misfit = sweep_misfit(slicer, tm, vpm, gc.faces, sections);
      axis = axis_through_centroids(sections);
      if (misfit < best_misfit) {
        best_misfit = misfit;
        best = std::move(sections);
      }
    }
  return best;
}

// The parts with an axis and a section along it, cut and rectified; `described[k]` is
// the cylinder of part k.
template <class Slicer, class TriangleMesh, class VertexPointMap, class CylinderRange>
std::vector<Sliced_part> sliced_parts(const Slicer& slicer, const TriangleMesh& tm, const VertexPointMap& vpm,
                                      const CylinderRange& cylinders, double spacing,
                                      std::vector<const typename CylinderRange::value_type*>& described)
{
  constexpr std::size_t samples_per_profile = 64;
  std::vector<Sliced_part> parts;
  for (const auto& gc : cylinders) {
    if (!gc.is_measured || gc.axis.size() < 2) continue;
    const std::vector<Section_points> sections = sweepable_sections(slicer, tm, vpm, gc, spacing);
    if (sections.empty()) continue;
    parts.push_back(rectified_about_axis(sections, samples_per_profile));
    described.push_back(&gc);
  }
  return parts;
}

// The swept surfaces of the parts; `curves` are the chosen profile curves of all parts, in
// part order, with their control points.
template <class Slicer, class TriangleMesh, class VertexPointMap, class Cylinder>
Triangle_soup swept_parts(const Slicer& slicer, const TriangleMesh& tm, const VertexPointMap& vpm,
                          const std::vector<Sliced_part>& parts, const std::vector<Controlled_curve>& curves,
                          const std::vector<const Cylinder*>& described)
{
  using Point_3 = typename Slicer::Point_3;
  const auto squared_distance_to_surface = [&](const Vec3& q) {
    return CGAL::to_double(slicer.aabb_tree().squared_distance(Point_3(q[0], q[1], q[2])));
  };
  Triangle_soup soup;
  std::size_t next_curve = 0;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    std::vector<Rectified_curve> simplified;
    for (std::size_t k = 0; k < parts[p].chosen.size(); ++k)
      simplified.push_back(curve_through_controls(curves[next_curve++]));
    add_part_surface(soup, tm, vpm, described[p]->faces, parts[p], simplified, squared_distance_to_surface);
  }
  return soup;
}

// Adds the soup to `output`, through CGAL's orientation of polygon soups when it is not
// already a polygon mesh.
template <class OutputMesh>
void write_soup(const Triangle_soup& soup, OutputMesh& output)
{
  using Output_point =
      typename boost::property_traits<typename boost::property_map<OutputMesh, CGAL::vertex_point_t>::type>::value_type;
  std::vector<Output_point> points;
  for (const auto& q : soup.points) points.emplace_back(q[0], q[1], q[2]);
  std::vector<std::vector<std::size_t>> polygons;
  for (const auto& t : soup.triangles) polygons.push_back({t[0], t[1], t[2]});
  if (!Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
    Polygon_mesh_processing::orient_polygon_soup(points, polygons);
  Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, output);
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
part's dense sections sweep the surface nearest to the part (the mean distance from the
part's faces to the sweep plus that from the sweep to the mesh): the decomposition's axis
is the one its measure was computed on, and for a blob-like part (a body, a vase's belly)
it may run at a slant or across the part, whose planes cut it lengthwise. Of the sections
along an axis, those that lie on the part's own faces are kept, and of them the longest
run in which each lies wholly ahead of the previous one's plane and that one wholly
behind its own, so that no sweep folds over itself.

The profile curves are chosen over the whole shape by the measure's recursive insertion:
each part begins with its two end profiles, then the profile farthest from the linear
interpolation of the chosen ones around it, in any part, is added, while the budget
allows. The control points are chosen in the same way over all the chosen curves (three to
begin with on a closed curve, the ends on an open one), each curve being the polygon
through its control points. The surface of a part is swept: at each dense plane, the
linear interpolation of its two neighbouring profile curves (matched with the best cyclic
offset), placed about the axis.

Parts are separate surfaces, not stitched where they meet. A part keeps its length: at an
end on the surface (a capped or rounded end), a closed part's end ring is carried on to
where the part's faces end along the axis, narrowed in four steps as the part narrows
there, and closed by a fan, so that a flat end is closed flat and a rounded one rounded;
at an end inside the shape, where it meets another part, its end ring is repeated there and left open: a fan
there would lie across the other part. A part cut open by the mesh's border is an open
strip. Parts without an axis (joints, or parts the measure could not describe) are left
out and counted.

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
    \cgalParamDescription{`#P`, the profile curves over the whole shape; at least two per part are used}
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
template <class TriangleMesh, class CylinderRange, class OutputMesh,
          class NamedParameters = parameters::Default_named_parameters>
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

  GCD::Approximation_counts counts;
  std::vector<const typename CylinderRange::value_type*> part_cylinders;
  std::vector<GCD::internal::Sliced_part> parts =
      GCD::internal::sliced_parts(slicer, tm, vpm, cylinders, 0.01 * diagonal, part_cylinders);
  counts.cylinders = parts.size();
  counts.parts_left_out = std::size_t(std::distance(cylinders.begin(), cylinders.end())) - parts.size();
  counts.requested_profiles = choose_parameter(get_parameter(np, internal_np::gcd_number_of_profiles), 10 * parts.size());
  counts.profiles = GCD::internal::choose_profiles(parts, counts.requested_profiles);
  counts.requested_control_points =
      choose_parameter(get_parameter(np, internal_np::gcd_number_of_control_points), 10 * counts.profiles);

  std::vector<GCD::internal::Controlled_curve> curves;
  for (const auto& part : parts)
    for (std::size_t i : part.chosen) curves.push_back({&part.curves[i], {}});
  counts.control_points = GCD::internal::choose_control_points(curves, counts.requested_control_points);
  GCD::internal::write_soup(GCD::internal::swept_parts(slicer, tm, vpm, parts, curves, part_cylinders), output);
  return counts;
}

}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_APPROXIMATE_SHAPE_H
