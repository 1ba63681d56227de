#include "Mesh_arrays.h"

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <cmath>
#include <string>

namespace gcd_python {

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;

void check_rows_of_three(const py::array& array, const char* name, const char* kinds)
{
  if (array.ndim() != 2 || array.shape(1) != 3)
    throw py::value_error(std::string(name) + " must be an (n, 3) array");
  if (std::string(kinds).find(array.dtype().kind()) == std::string::npos)
    throw py::value_error(std::string(name) + " must hold " +
                          (std::string(kinds) == "iu" ? "integers" : "real numbers") + ", not dtype " +
                          std::string(py::str(array.dtype())));
}

std::vector<Kernel::Point_3> points_of(const py::array& vertices)
{
  check_rows_of_three(vertices, "vertices", "fiu");
  const auto values = Vertex_array::ensure(vertices);
  const auto rows = values.unchecked<2>();
  std::vector<Kernel::Point_3> points;
  points.reserve(std::size_t(rows.shape(0)));
  for (py::ssize_t i = 0; i < rows.shape(0); ++i) {
    if (!std::isfinite(rows(i, 0)) || !std::isfinite(rows(i, 1)) || !std::isfinite(rows(i, 2)))
      throw py::value_error("vertices[" + std::to_string(i) + "] has a coordinate that is not finite");
    points.emplace_back(rows(i, 0), rows(i, 1), rows(i, 2));
  }
  return points;
}

std::vector<std::array<std::size_t, 3>> triangles_of(const py::array& faces, std::size_t vertex_count)
{
  check_rows_of_three(faces, "faces", "iu");
  const auto values = Face_array::ensure(faces);
  const auto rows = values.unchecked<2>();
  std::vector<std::array<std::size_t, 3>> triangles;
  triangles.reserve(std::size_t(rows.shape(0)));
  for (py::ssize_t j = 0; j < rows.shape(0); ++j) {
    std::array<std::size_t, 3> triangle{};
    for (int c = 0; c < 3; ++c) {
      if (rows(j, c) < 0 || std::size_t(rows(j, c)) >= vertex_count)
        throw py::value_error("faces[" + std::to_string(j) + "] names vertex " + std::to_string(rows(j, c)) +
                              ", not one of the " + std::to_string(vertex_count) + " vertices");
      triangle[c] = std::size_t(rows(j, c));
    }
    if (triangle[0] == triangle[1] || triangle[1] == triangle[2] || triangle[2] == triangle[0])
      throw py::value_error("faces[" + std::to_string(j) + "] names a vertex twice");
    triangles.push_back(triangle);
  }
  if (triangles.empty()) throw py::value_error("faces is empty: the mesh has no triangle");
  return triangles;
}

}  // namespace

Mesh mesh_from_arrays(const py::array& vertices, const py::array& faces)
{
  const std::vector<Kernel::Point_3> points = points_of(vertices);
  const std::vector<std::array<std::size_t, 3>> triangles = triangles_of(faces, points.size());
  if (!PMP::is_polygon_soup_a_polygon_mesh(triangles))
    throw py::value_error(
        "the faces do not make a consistently oriented manifold surface (an edge in more than two faces, "
        "or two faces that run along an edge the same way): cgal_gcd.read_mesh() repairs such files");
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, triangles, mesh);
  return mesh;
}

std::pair<py::array, py::array> arrays_from_mesh(const Mesh& mesh)
{
  std::vector<Index> triangles;
  triangles.reserve(3 * num_faces(mesh));
  for (auto f : faces(mesh))
    for (auto v : vertices_around_face(halfedge(f, mesh), mesh)) triangles.push_back(Index(v.idx()));
  const auto rows = py::ssize_t(num_faces(mesh));
  return {point_array(mesh.points()), owning_array(std::move(triangles), {rows, 3})};
}

}  // namespace gcd_python
