// Copyright (c) 2026 The Generalized_cylinder_decomposition authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Generalized_cylinder_decomposition authors

#ifndef CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_IO_READ_AND_REPAIR_MESH_H
#define CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_IO_READ_AND_REPAIR_MESH_H

#include <CGAL/Generalized_cylinder_decomposition/IO/Mesh_repair_report.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/0_common/file_prechecks.h>

#include <CGAL/IO/GOCAD.h>
#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <istream>
#include <new>
#include <string>
#include <vector>

namespace CGAL {
namespace Generalized_cylinder_decomposition {
namespace internal {

using Polygon_soup_polygons = std::vector<std::vector<std::size_t>>;

template <class Point>
bool read_polygon_soup_from(std::istream& in, const std::string& format, std::vector<Point>& points,
                            Polygon_soup_polygons& polygons)
{
  if (format == "off") return CGAL::IO::read_OFF(in, points, polygons);
  if (format == "obj") return CGAL::IO::read_OBJ(in, points, polygons);
  if (format == "ply") return CGAL::IO::read_PLY(in, points, polygons);
  if (format == "stl") return CGAL::IO::read_STL(in, points, polygons);
  if (format == "ts") return CGAL::IO::read_GOCAD(in, points, polygons);
  return false;
}

// the polygons that name a vertex the file does not have or a point with a coordinate that
// is not finite, removed: CGAL's readers keep both, and the repairs index the points
template <class Point>
std::size_t remove_invalid_polygons(const std::vector<Point>& points, Polygon_soup_polygons& polygons)
{
  const auto finite = [](const Point& p) {
    return std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y())) &&
           std::isfinite(CGAL::to_double(p.z()));
  };
  const auto invalid = [&](const std::vector<std::size_t>& polygon) {
    return std::any_of(polygon.begin(), polygon.end(),
                       [&](std::size_t v) { return v >= points.size() || !finite(points[v]); });
  };
  const std::size_t before = polygons.size();
  polygons.erase(std::remove_if(polygons.begin(), polygons.end(), invalid), polygons.end());
  return before - polygons.size();
}

template <class Point>
void repair_soup(std::vector<Point>& points, Polygon_soup_polygons& polygons, Mesh_repair_report& report)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  report.invalid_polygons_removed = remove_invalid_polygons(points, polygons);
  const std::size_t points_before = points.size(), polygons_before = polygons.size();
  PMP::repair_polygon_soup(points, polygons);
  report.soup_points_removed = points_before - points.size();
  report.soup_polygons_removed = polygons_before - polygons.size();
  const Polygon_soup_polygons unoriented = polygons;
  const std::size_t points_unoriented = points.size();
  PMP::orient_polygon_soup(points, polygons);
  report.points_duplicated = points.size() - points_unoriented;
  report.orientation_changed = polygons != unoriented;
}

template <class PolygonMesh>
void collect_garbage_of(PolygonMesh&)
{
}

template <class Point>
void collect_garbage_of(CGAL::Surface_mesh<Point>& mesh)
{
  mesh.collect_garbage();
}

// triangulates the faces of more than three vertices; those it cannot are removed
template <class PolygonMesh>
void triangulate(PolygonMesh& mesh, Mesh_repair_report& report)
{
  using face_descriptor = typename boost::graph_traits<PolygonMesh>::face_descriptor;
  const auto not_triangles = [&] {
    std::vector<face_descriptor> found;
    for (face_descriptor f : faces(mesh))
      if (CGAL::halfedges_around_face(halfedge(f, mesh), mesh).size() != 3) found.push_back(f);
    return found;
  };
  report.faces_triangulated = not_triangles().size();
  if (report.faces_triangulated == 0) return;
  CGAL::Polygon_mesh_processing::triangulate_faces(mesh);
  const std::vector<face_descriptor> left = not_triangles();
  report.faces_not_triangulated = left.size();
  report.faces_triangulated -= left.size();
  for (face_descriptor f : left) CGAL::Euler::remove_face(halfedge(f, mesh), mesh);
}

template <class TriangleMesh>
std::size_t count_degenerate_faces(const TriangleMesh& mesh)
{
  std::size_t count = 0;
  for (auto f : faces(mesh)) count += CGAL::Polygon_mesh_processing::is_degenerate_triangle_face(f, mesh);
  return count;
}

template <class PolygonMesh>
void repair_mesh(PolygonMesh& mesh, Mesh_repair_report& report)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  triangulate(mesh, report);
  const std::size_t degenerate = count_degenerate_faces(mesh);
  if (degenerate > 0) {
    // it removes the degenerate faces or flips them away, and may leave some
    PMP::remove_degenerate_faces(mesh);
    report.degenerate_faces_repaired = degenerate - std::min(degenerate, count_degenerate_faces(mesh));
  }
  report.borders_stitched = PMP::stitch_borders(mesh);
  report.isolated_vertices_removed = PMP::remove_isolated_vertices(mesh);
  collect_garbage_of(mesh);
}

}  // namespace internal

/*!
\ingroup PkgGeneralizedCylinderDecompositionRef

reads a polygon mesh or polygon soup in the format `format` (`"off"`, `"obj"`, `"ply"`,
`"stl"` or `"ts"`, GOCAD's; every format CGAL 5.5 reads without a library of its own:
VTK's and 3MF's need VTK and lib3mf) from `in`, and brings it to a triangle mesh that
`CGAL::generalized_cylinder_decomposition()` takes, with CGAL's own repairs, in this
order: the polygons naming a missing vertex or a non-finite point removed,
`Polygon_mesh_processing::repair_polygon_soup()` (duplicate points merged, degenerate and
duplicate polygons and isolated points removed), `orient_polygon_soup()` (a consistent
orientation, points duplicated where the surface is not manifold),
`polygon_soup_to_polygon_mesh()`, `triangulate_faces()`, `remove_degenerate_faces()`,
`stitch_borders()` and `remove_isolated_vertices()`. `report` says what each one changed.

Before reading, the counts that an OFF, PLY or binary STL header declares are checked
against the bytes that follow (`size`, the stream's length in bytes), so that a header
claiming more elements than the file holds is refused instead of exhausting memory; the
PLY headers that CGAL 5.5's reader does not survive (a property before any element, a
vertex coordinate that is not a float or a double) are refused too, and so is an ASCII
OFF file with a face whose vertex count or index is not an integer in range, which the
reader would cast to an unsigned integer unchecked.

The library's functions never repair their input: this is for programs that read files.

\tparam PolygonMesh a model of `MutableFaceGraph` whose points come from a CGAL kernel,
        such as `Surface_mesh`
\returns `true` if `mesh` is a triangle mesh with at least one face; otherwise `false`,
         with the reason in `report.error`, and `mesh` is unspecified
*/
template <class PolygonMesh>
bool read_and_repair_mesh(std::istream& in, std::size_t size, const std::string& format, PolygonMesh& mesh,
                          Mesh_repair_report& report)
{
  using Point = typename boost::property_traits<
      typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type;
  report = Mesh_repair_report();
  if (!internal::file_is_readable(in, size, format, report.error)) return false;
  std::vector<Point> points;
  internal::Polygon_soup_polygons polygons;
  try {
    if (!internal::read_polygon_soup_from(in, format, points, polygons)) {
      report.error = "not a polygon mesh in the " + format + " format that CGAL reads";
      return false;
    }
    report.points_read = points.size();
    report.polygons_read = polygons.size();
    internal::repair_soup(points, polygons, report);
    if (polygons.empty()) {
      report.error = report.polygons_read == 0 ? "the file has no polygon" : "no valid polygon is left after repair";
      return false;
    }
    clear(mesh);
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
    internal::repair_mesh(mesh, report);
  } catch (const std::bad_alloc&) {
    report.error = "the file claims more than memory can hold";
    return false;
  }
  if (faces(mesh).empty()) {
    report.error = "no face is left after repair";
    return false;
  }
  return true;
}

/*!
\ingroup PkgGeneralizedCylinderDecompositionRef

reads the file `filename`, whose format its extension gives (`.off`, `.obj`, `.ply`,
`.stl` or `.ts`, in any case), and repairs it as the stream version of `read_and_repair_mesh()`
does.
*/
template <class PolygonMesh>
bool read_and_repair_mesh(const std::string& filename, PolygonMesh& mesh, Mesh_repair_report& report)
{
  report = Mesh_repair_report();
  std::string format = filename.substr(std::min(filename.size(), filename.find_last_of('.') + 1));
  std::transform(format.begin(), format.end(), format.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (format != "off" && format != "obj" && format != "ply" && format != "stl" && format != "ts") {
    report.error = "the file name does not end with .off, .obj, .ply, .stl or .ts";
    return false;
  }
  std::ifstream in(filename, std::ios::binary);
  if (!in) {
    report.error = "cannot open the file";
    return false;
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  return read_and_repair_mesh(in, std::size_t(std::max<std::streamoff>(size, 0)), format, mesh, report);
}

}  // namespace Generalized_cylinder_decomposition
}  // namespace CGAL

#endif  // CGAL_GENERALIZED_CYLINDER_DECOMPOSITION_IO_READ_AND_REPAIR_MESH_H
