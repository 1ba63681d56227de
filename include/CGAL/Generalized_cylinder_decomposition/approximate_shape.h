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
#include <CGAL/Generalized_cylinder_decomposition/internal/11_approximation/control_points.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/11_approximation/profile_selection.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/11_approximation/swept_surface.h>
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

// The rings of a part with the end rings repeated where its faces end.
template <class TriangleMesh, class VertexPointMap, class FaceRange>
std::vector<std::vector<Vec3>> rings_to_part_ends(const TriangleMesh& tm, const VertexPointMap& vpm,
                                                  const FaceRange& part_faces, const Sliced_part& part,
                                                  const std::vector<Rectified_curve>& simplified)
{
  std::vector<std::vector<Vec3>> rings = interpolated_rings(part, simplified);
  const Vec3 backwards = scale(part.frames.front().n, -1.), forwards = part.frames.back().n;
  const double start = reach_past_end(tm, vpm, part_faces, part.axis_points.front(), backwards,
                                      1.5 * curve_radius(part.curves.front()));
  const double finish = reach_past_end(tm, vpm, part_faces, part.axis_points.back(), forwards,
                                       1.5 * curve_radius(part.curves.back()));
  if (start > 0.) rings.insert(rings.begin(), moved_ring(rings.front(), backwards, start));
  if (finish > 0.) rings.push_back(moved_ring(rings.back(), forwards, finish));
  return rings;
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
    const std::vector<Section_points> sections = cross_sections_of_part(slicer, tm, vpm, gc.faces, gc.axis, spacing);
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
    const auto rings = rings_to_part_ends(tm, vpm, described[p]->faces, parts[p], simplified);
    if (rings.size() < 2) continue;
    add_swept_surface(soup, rings, parts[p].closed,
                      {ring_ends_on_surface(rings.front(), squared_distance_to_surface),
                       ring_ends_on_surface(rings.back(), squared_distance_to_surface)});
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

Each part with an axis is cut by planes orthogonal to its axis, every 0.01 of the
bounding-box diagonal, and the profiles rectified in a frame carried along the axis. The
profile curves are chosen over the whole shape by the measure's recursive insertion: each
part begins with its two end profiles, then the profile farthest from the linear
interpolation of the chosen ones around it, in any part, is added, while the budget
allows. The control points are chosen in the same way over all the chosen curves (three to
begin with on a closed curve, the ends on an open one), each curve being the polygon
through its control points. The surface of a part is swept: at each dense plane, the
linear interpolation of its two neighbouring profile curves (matched with the best cyclic
offset), placed about the axis; its end rings are repeated where the part's faces end
along the axis and, for a closed part, closed by a fan.

Parts are separate surfaces, not stitched where they meet. A closed part is closed by a
fan at each end that lies on the surface (a capped or rounded end) and left open at an
end inside the shape, where it meets another part: a fan there would lie across the other
part. A part cut open by the mesh's border is an open strip. Parts without an axis
(joints, or parts the measure could not describe) are left out and counted.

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
