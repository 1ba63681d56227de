// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_EXTRACT_CURVE_SKELETON_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_EXTRACT_CURVE_SKELETON_H

#include <CGAL/Generalized_cylinder_decomposition/Curve_skeleton.h>
#include <CGAL/Generalized_cylinder_decomposition/Invalid_input.h>
#include <CGAL/Generalized_cylinder_decomposition/Named_parameters.h>
#include <CGAL/Generalized_cylinder_decomposition/Profile_slicer.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/1_slicing/part_sections.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/bounding_box_diagonal.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/mesh_faces.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/10_skeleton/axis_graph.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/10_skeleton/part_boundaries.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/9_labels/inner_walls.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/graph/graph_traits.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

// The part's axis moved to the middle of the part: each measured axis point is replaced by
// the centroid of the part's cross-section there, by the plane across the axis, when that
// section lies on the part's own faces and crosses them (their normals at least 60 degrees
// from the axis: a plane through a cap is not a cross-section), its centroid is near the
// axis point and further along the axis than the previous one. Axis points sample the
// local cylinders' ROSA lines and can drift off the middle, by up to a radius near an end.
template <class Slicer, class TriangleMesh, class VertexPointMap, class Cylinder>
std::vector<Vec3> centred_axis(const Slicer& slicer, const TriangleMesh& tm, const VertexPointMap& vpm,
                               const Cylinder& gc, double spacing)
{
  std::vector<Vec3> axis;
  for (const Section_points& s :
       sections_with(part_sections(slicer, tm, vpm, gc.faces, gc.axis, spacing, part_wall(gc)),
                     &Part_section::wall_length, 0.95)) {
    const Vec3 centroid = polyline_centroid(s.points, s.closed);
    double radius = 0.;
    for (const Vec3& p : s.points) radius += norm(sub(p, centroid));
    radius /= double(s.points.size());
    if (norm(sub(centroid, s.axis_point)) > 0.5 * radius) continue;
    if (!axis.empty() && !(dot(sub(centroid, axis.back()), s.axis_direction) > 0.)) continue;
    axis.push_back(centroid);
  }
  if (axis.size() < 2) {
    axis.clear();
    for (const auto& p : gc.axis) axis.push_back(to_array(p));
  }
  return axis;
}

// The skeleton vertex of its part nearest to each mesh vertex; a vertex belongs to the part
// of its incident face of smallest index.
template <class TriangleMesh, class VertexPointMap, class FaceIndexMap, class PartOf>
std::vector<std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>>
mesh_vertices_of_skeleton_vertices(const TriangleMesh& tm, const VertexPointMap& vpm, const FaceIndexMap& face_index,
                                   const PartOf& part_of, const Axis_graph& graph, std::size_t part_count)
{
  using Graph_traits = boost::graph_traits<TriangleMesh>;
  std::vector<std::vector<std::size_t>> vertices_of_part(part_count);
  for (std::size_t s = 0; s < graph.points.size(); ++s) vertices_of_part[graph.part_of_vertex[s]].push_back(s);
  std::vector<std::vector<typename Graph_traits::vertex_descriptor>> result(graph.points.size());
  for (auto v : vertices(tm)) {
    auto first_face = Graph_traits::null_face();
    for (auto h : halfedges_around_target(halfedge(v, tm), tm)) {
      const auto f = face(h, tm);
      if (f != Graph_traits::null_face() &&
          (first_face == Graph_traits::null_face() || get(face_index, f) < get(face_index, first_face)))
        first_face = f;
    }
    if (first_face == Graph_traits::null_face()) continue;
    const Vec3 p = to_array(get(vpm, v));
    std::size_t nearest = std::numeric_limits<std::size_t>::max();
    double nearest_distance = std::numeric_limits<double>::infinity();
    for (std::size_t s : vertices_of_part[part_of(first_face)]) {
      const Vec3 d = sub(graph.points[s], p);
      if (dot(d, d) < nearest_distance) {
        nearest_distance = dot(d, d);
        nearest = s;
      }
    }
    if (nearest != std::numeric_limits<std::size_t>::max()) result[nearest].push_back(v);
  }
  return result;
}

// The axis of every part (centred, see `centred_axis`) and the area centroid of its
// faces; a part without an axis keeps an empty one.
template <class Slicer, class TriangleMesh, class VertexPointMap, class PartOf, class CylinderRange>
std::vector<Part_axis> part_axes(const Slicer& slicer, const TriangleMesh& tm, const VertexPointMap& vpm,
                                 const PartOf& part_of, std::size_t part_count, const CylinderRange& cylinders,
                                 double spacing)
{
  std::vector<Part_axis> parts(part_count);
  std::vector<double> area(part_count, 0.);
  for (auto f : faces(tm)) {
    const auto p = face_points(f, tm, vpm);
    const double a = triangle_area(p);
    Part_axis& part = parts[part_of(f)];
    part.has_faces = true;
    part.centroid = add(part.centroid, scale(add(add(p[0], p[1]), p[2]), a / 3.));
    area[part_of(f)] += a;
  }
  for (std::size_t p = 0; p < part_count; ++p)
    if (area[p] > 0.) parts[p].centroid = scale(parts[p].centroid, 1. / area[p]);
  for (const auto& gc : cylinders)
    if (gc.part < part_count && gc.is_measured && gc.axis.size() >= 2)
      parts[gc.part].axis = centred_axis(slicer, tm, vpm, gc, spacing);
  return parts;
}

// Copies the graph into `skeleton`, cleared first.
template <class SkeletonGraph, class MeshVertices>
void write_skeleton(const Axis_graph& graph, const MeshVertices& mesh_vertices, SkeletonGraph& skeleton)
{
  using Skeleton_vertex = typename boost::graph_traits<SkeletonGraph>::vertex_descriptor;
  using Point = decltype(skeleton[Skeleton_vertex()].point);
  skeleton.clear();
  for (std::size_t s = 0; s < graph.points.size(); ++s) {
    const Skeleton_vertex v = add_vertex(skeleton);
    skeleton[v].point = Point(graph.points[s][0], graph.points[s][1], graph.points[s][2]);
    skeleton[v].vertices.assign(mesh_vertices[s].begin(), mesh_vertices[s].end());
  }
  for (std::size_t s = 0; s < graph.points.size(); ++s)
    for (std::size_t t : graph.neighbours[s])
      if (s < t) add_edge(Skeleton_vertex(s), Skeleton_vertex(t), skeleton);
}

}  // namespace internal
}  // namespace Generalized_cylinder_decomposition

/*!
\ingroup PkgGeneralizedCylinderDecompositionRef

extracts the curve skeleton of a decomposition, as the paper's section 6 does: the axes
of the parts, each joined to the axes of the parts it touches, then smoothed.

Where two parts touch, each is anchored at the point of its axis nearest to the centroid
of the curve along which they touch, and the two anchors are joined: an axis that ends
there is joined to the nearest point of the other axis, and two axes that cross are
joined where they cross. Parts that touch in several places (a handle on a cup) are
joined once per place. A part without an axis (a joint, or a part the measure could not
describe) becomes one vertex, at the centroid of the curves around it, where the axes
around it meet. Joins are made shortest first; a join is left out when the skeleton
already links its two ends by a path at most twice as long, so that three parts meeting
at one place give one junction, not a triangle. Finally the vertices with two neighbours
are smoothed, ends and junctions kept in place.

The skeleton has one connected component per connected component of the mesh (faces
linked by edges); open meshes are accepted. Each mesh vertex is listed by the skeleton
vertex of its part nearest to it (a vertex on a boundary goes to the part of its incident
face of smallest index).

\tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
\tparam FacePartMap a model of `ReadablePropertyMap` with
        `boost::graph_traits<TriangleMesh>::%face_descriptor` as key and `std::size_t` as value
\tparam CylinderRange a range of `Generalized_cylinder_decomposition::Generalized_cylinder<TriangleMesh, GeomTraits>`
\tparam SkeletonGraph `Generalized_cylinder_decomposition::Curve_skeleton<TriangleMesh, Point_3>`, or
        CGAL's `Mean_curvature_flow_skeletonization<TriangleMesh>::Skeleton`: a
        `boost::adjacency_list` with `boost::vecS` vertices whose bundle has `point` and `vertices`
\tparam NamedParameters a sequence of named parameters

\param tm the decomposed mesh
\param face_part_map the part of every face, as `CGAL::generalized_cylinder_decomposition()` wrote it
\param cylinders the parts, as its `generalized_cylinders` output wrote them
\param skeleton receives the skeleton; what it held is cleared
\param np an optional sequence of named parameters among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{number_of_iterations}
    \cgalParamDescription{the rounds of Laplacian smoothing of the joined axes}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{3}
  \cgalParamNEnd
  \cgalParamNBegin{tolerance}
    \cgalParamDescription{the distance, in units of the bounding-box diagonal, under which two
                          anchors or an anchor and an axis point are one vertex}
    \cgalParamType{`double`}
    \cgalParamDefault{0.005}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{the points of the vertices of `tm`}
    \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
  \cgalParamNEnd
  \cgalParamNBegin{face_index_map}
    \cgalParamDescription{an index of the faces, which orders them}
    \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%face_descriptor` as key}
    \cgalParamDefault{an automatically indexed internal map}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_index_map}
    \cgalParamDescription{an index of the vertices}
    \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key}
    \cgalParamDefault{an automatically indexed internal map}
  \cgalParamNEnd
\cgalNamedParamsEnd

\throws Generalized_cylinder_decomposition::Invalid_input when `tm` has no face or no extent
*/
template <class TriangleMesh, class FacePartMap, class CylinderRange, class SkeletonGraph,
          class NamedParameters = parameters::Default_named_parameters>
void extract_curve_skeleton(const TriangleMesh& tm, FacePartMap face_part_map, const CylinderRange& cylinders,
                            SkeletonGraph& skeleton, const NamedParameters& np = parameters::default_values())
{
  namespace GCD = Generalized_cylinder_decomposition;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using Graph_traits = boost::graph_traits<TriangleMesh>;
  using Geom_traits = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using Vertex_point_map = typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type;

  const Vertex_point_map vpm =
      choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, tm));
  const auto face_index = get_initialized_face_index_map(tm, np);
  const auto vertex_index = get_initialized_vertex_index_map(tm, np);
  const std::size_t iterations = choose_parameter(get_parameter(np, internal_np::number_of_iterations), std::size_t(3));
  const double tolerance = choose_parameter(get_parameter(np, internal_np::gcd_tolerance), 0.005);
  if (faces(tm).empty()) throw GCD::Invalid_input("extract_curve_skeleton: the mesh has no face");

  const double diagonal = GCD::internal::bounding_box_diagonal(tm, vpm);
  if (!(diagonal > 0.) || !std::isfinite(diagonal))
    throw GCD::Invalid_input("extract_curve_skeleton: the mesh has no extent, or a coordinate that is not finite");

  const auto part_of = [&](typename Graph_traits::face_descriptor f) { return std::size_t(get(face_part_map, f)); };
  std::size_t part_count = 0;
  for (auto f : faces(tm)) part_count = std::max(part_count, part_of(f) + 1);

  const GCD::Profile_slicer<TriangleMesh, Geom_traits, Vertex_point_map> slicer(
      tm, vpm, choose_parameter<Geom_traits>(get_parameter(np, internal_np::geom_traits)));
  const std::vector<GCD::internal::Part_axis> parts =
      GCD::internal::part_axes(slicer, tm, vpm, part_of, part_count, cylinders, 0.01 * diagonal);
  const auto boundaries = GCD::internal::part_boundaries(
      tm, vpm, part_of, [&](typename Graph_traits::vertex_descriptor v) { return std::size_t(get(vertex_index, v)); });
  GCD::internal::Axis_graph graph = GCD::internal::joined_axes(parts, boundaries, tolerance * diagonal);
  GCD::internal::smooth(graph, iterations);
  auto mesh_vertices =
      GCD::internal::mesh_vertices_of_skeleton_vertices(tm, vpm, face_index, part_of, graph, part_count);

  GCD::internal::write_skeleton(graph, mesh_vertices, skeleton);
}

}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_EXTRACT_CURVE_SKELETON_H
