// Unusual and bad input, one test per row of the manual's table (doc/unusual_input.md):
// what read_and_repair_mesh() makes of each file, what the decomposition makes of the
// result (or of the mesh given directly), and the exit code of the decompose_mesh example.

#include "Default_decomposition.h"
#include "Default_mesh_reading.h"
#include "Synthetic_shapes.h"

#include <CGAL/generalized_cylinder_decomposition.h>
#include <CGAL/Generalized_cylinder_decomposition/IO/read_and_repair_mesh.h>

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/polygon_mesh_to_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/IO/GOCAD.h>
#include <CGAL/IO/STL.h>
#include <CGAL/boost/graph/generators.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace GCD = CGAL::Generalized_cylinder_decomposition;
namespace PMP = CGAL::Polygon_mesh_processing;
using Synthetic_shapes::Kernel;
using Synthetic_shapes::Mesh;
using Synthetic_shapes::Point_3;
using face_descriptor = Mesh::Face_index;
using Polygons = std::vector<std::vector<std::size_t>>;

namespace {

std::string file_path(const std::string& name) { return testing::TempDir() + "gcd_unusual_" + name; }

std::string write_file(const std::string& name, const std::string& contents)
{
  const std::string path = file_path(name);
  std::ofstream(path, std::ios::binary) << contents;
  return path;
}

std::string off_text(const std::vector<Point_3>& points, const Polygons& polygons)
{
  std::ostringstream out;
  out.precision(17);
  out << "OFF\n" << points.size() << " " << polygons.size() << " 0\n";
  for (const Point_3& p : points) out << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (const auto& polygon : polygons) {
    out << polygon.size();
    for (std::size_t v : polygon) out << " " << v;
    out << "\n";
  }
  return out.str();
}

// a binary little-endian PLY of double coordinates
std::string binary_ply(const std::vector<Point_3>& points, const Polygons& polygons)
{
  std::ostringstream out;
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << points.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << polygons.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  const auto put = [&](const auto value) { out.write(reinterpret_cast<const char*>(&value), sizeof(value)); };
  for (const Point_3& p : points) {
    put(p.x());
    put(p.y());
    put(p.z());
  }
  for (const auto& polygon : polygons) {
    put(static_cast<std::uint8_t>(polygon.size()));
    for (std::size_t v : polygon) put(static_cast<std::int32_t>(v));
  }
  return out.str();
}

std::string off_text(const Mesh& mesh)
{
  std::ostringstream out;
  out.precision(17);
  CGAL::IO::write_OFF(out, mesh);
  return out.str();
}

struct Read
{
  bool ok = false;
  Mesh mesh;
  GCD::Mesh_repair_report report;
};

Read read(const std::string& path)
{
  Read r;
  r.ok = GCD::read_and_repair_mesh(path, r.mesh, r.report);
  return r;
}

struct Decomposed
{
  std::size_t parts = 0;
  std::vector<std::size_t> labels;  // in face order
};

// The default number of samples, and a smaller one under the sanitizers (ten times
// slower), which check the same code whatever the count: these tests ask for a valid
// partition, not for given parts.
#ifdef GCD_REDUCED_SUITE
constexpr std::size_t default_samples = 200;
#else
constexpr std::size_t default_samples = 500;
#endif

Decomposed decompose(const Mesh& mesh, std::size_t samples = default_samples)
{
  std::map<face_descriptor, std::size_t> part;
  Decomposed d;
  d.parts = CGAL::generalized_cylinder_decomposition(mesh, boost::make_assoc_property_map(part),
                                                      CGAL::parameters::number_of_samples(samples));
  for (face_descriptor f : faces(mesh)) d.labels.push_back(part.count(f) ? part[f] : std::size_t(-1));
  return d;
}

// every face has a part in 0 .. parts - 1, and every part a face
void expect_a_partition(const Decomposed& d)
{
  ASSERT_GE(d.parts, 1u);
  std::set<std::size_t> used;
  for (std::size_t label : d.labels) {
    ASSERT_LT(label, d.parts);
    used.insert(label);
  }
  EXPECT_EQ(used.size(), d.parts);
}

// the exit code of the decompose_mesh example on `path`; -1 when it is not built
int tool_exit_code(const std::string& path)
{
#ifdef GCD_DECOMPOSE_MESH
  const std::string command = std::string("\"") + GCD_DECOMPOSE_MESH + "\" \"" + path + "\" \"" + path +
                              ".parts\" > \"" + path + ".log\" 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
#else
  (void)path;
  return -1;
#endif
}

void expect_tool_exit_code(const std::string& path, int expected)
{
  const int code = tool_exit_code(path);
  if (code != -1) {
    EXPECT_EQ(code, expected) << "decompose_mesh " << path;
  }
}

// the repaired mesh of `path` decomposed by the library, and the file by decompose_mesh
void expect_decomposed(const Mesh& mesh, const std::string& path)
{
  expect_a_partition(decompose(mesh));
  expect_tool_exit_code(path, 0);
}

Mesh tube(const Point_3& a, const Point_3& b, double radius, bool capped = true, std::size_t around = 32)
{
  Synthetic_shapes::Sweep_options options;
  options.vertices_around = around;
  options.capped = capped;
  return Synthetic_shapes::sweep(Synthetic_shapes::circle(radius), Synthetic_shapes::straight_axis(a, b), options);
}

// the points and triangles of a closed tetrahedron, outward
std::vector<Point_3> tetrahedron_points(double dx = 0.)
{
  return {Point_3(dx, 0, 0), Point_3(dx + 1, 0, 0), Point_3(dx, 1, 0), Point_3(dx, 0, 1)};
}
Polygons tetrahedron_triangles(std::size_t first = 0)
{
  const std::size_t a = first, b = first + 1, c = first + 2, d = first + 3;
  return {{a, c, b}, {a, b, d}, {a, d, c}, {b, c, d}};
}

Mesh scaled(const Mesh& mesh, double factor)
{
  Mesh copy = mesh;
  for (auto v : vertices(copy)) {
    const Point_3& p = copy.point(v);
    copy.point(v) = Point_3(p.x() * factor, p.y() * factor, p.z() * factor);
  }
  return copy;
}

// the connected component of every face, in face order
std::vector<std::size_t> components_of(const Mesh& mesh)
{
  std::map<face_descriptor, std::size_t> component;
  PMP::connected_components(mesh, boost::make_assoc_property_map(component));
  std::vector<std::size_t> result;
  for (face_descriptor f : faces(mesh)) result.push_back(component[f]);
  return result;
}

}  // namespace

// -- Files that are not meshes -----------------------------------------------------------

TEST(UnusualInput, EmptyFile)
{
  const std::string path = write_file("empty.off", "");
  EXPECT_FALSE(read(path).ok);
  expect_tool_exit_code(path, 1);
  EXPECT_THROW(decompose(Mesh()), GCD::Invalid_input);
}

TEST(UnusualInput, FileThatIsNotAMesh)
{
  for (const char* name : {"text.off", "text.ply", "text.obj", "text.stl"}) {
    const std::string path = write_file(name, "this is not a mesh\n\x01\x02\x03 1 2 3\n");
    const Read r = read(path);
    EXPECT_FALSE(r.ok) << name;
    EXPECT_FALSE(r.report.error.empty());
    expect_tool_exit_code(path, 1);
  }
  const std::string unknown = write_file("mesh.xyz", off_text(tetrahedron_points(), tetrahedron_triangles()));
  EXPECT_FALSE(read(unknown).ok);
  expect_tool_exit_code(unknown, 1);
}

TEST(UnusualInput, HeaderClaimsFarMoreElementsThanTheFileHolds)
{
  const std::string off = write_file("claims.off", "OFF\n1000000000 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const std::string ply = write_file("claims.ply",
                                     "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\n"
                                     "property float x\nproperty float y\nproperty float z\n"
                                     "element face 2000000000\nproperty list uchar int vertex_indices\n"
                                     "end_header\n0000000000000");
  std::string stl(80, ' ');
  stl += std::string("\xff\xff\xff\x7f", 4) + std::string(50, '\0');
  const std::string binary_stl = write_file("claims.stl", stl);
  for (const std::string& path : {off, ply, binary_stl}) {
    const Read r = read(path);
    EXPECT_FALSE(r.ok) << path;
    EXPECT_NE(r.report.error.find("more than the file"), std::string::npos) << r.report.error;
    expect_tool_exit_code(path, 1);
  }
}

// Found by the fuzzer (twice): a PLY header whose first element keyword is misspelt, or
// whose end_header runs into the next word, so that a property comes before any element;
// CGAL 5.5's reader then reads past an empty vector.
TEST(UnusualInput, FuzzerFoundPlyPropertyBeforeAnyElement)
{
  const std::string path = write_file("property_first.ply",
                                      "ply\nformat ascii 1.0\nelement\x9e vertex 4\nproperty float x\n"
                                      "property float y\nproperty float z\nelement face 4\n"
                                      "property list uchar int vertex_indices\nend_header\n"
                                      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  // and one whose end_header runs into the next word, so that the header goes on
  const std::string run_on = write_file("run_on.ply", "ply\nformat ascii 1.0\nend_headerproperty\n"
                                                      "property float x\nend_header\n0\n");
  for (const std::string& file : {path, run_on}) {
    const Read r = read(file);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.report.error.find("property before any element"), std::string::npos) << r.report.error;
    expect_tool_exit_code(file, 1);
  }
}

// Found by the fuzzer: a binary PLY whose z coordinate is a uchar; CGAL 5.5's reader takes
// every coordinate for a float or a double and calls through a null pointer.
TEST(UnusualInput, FuzzerFoundPlyCoordinateOfAnotherType)
{
  std::string bytes = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                      "property float y\nproperty uchar z\nelement face 1\n"
                      "property list uchar int vertex_indices\nend_header\n";
  bytes += std::string(3 * 9, '\0') + std::string("\x03", 1) + std::string(4, '\0') + std::string("\x01\0\0\0", 4) +
           std::string("\x02\0\0\0", 4);
  const std::string path = write_file("uchar_z.ply", bytes);
  const Read r = read(path);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.report.error.find("coordinate z is of type uchar"), std::string::npos) << r.report.error;
  expect_tool_exit_code(path, 1);
}

// Found by the fuzzer: OFF faces whose vertex count or index is negative, fractional or
// out of range; CGAL 5.5's scanner casts them to unsigned integers unchecked.
TEST(UnusualInput, FuzzerFoundOffFaceIndexThatIsNotAnInteger)
{
  const std::string points = "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  for (const char* faces : {"3 0 2 1\n-70.1321 0 1 3\n", "3 0 2 1\n3 0 1.5 3\n", "3 0 2 1\n3 0 1 4\n",
                            "3 0 2 1\n1e30 0 1 3\n"}) {
    const std::string path = write_file("bad_face.off", points + faces);
    const Read r = read(path);
    EXPECT_FALSE(r.ok) << faces;
    EXPECT_NE(r.report.error.find("not an integer in range"), std::string::npos) << r.report.error;
    expect_tool_exit_code(path, 1);
  }
  // comments, colours after the indices and blank lines are still read
  const std::string fine = write_file("commented.off", "OFF\n# a comment\n4 4 0\n0 0 0\n1 0 0 # x\n\n0 1 0\n0 0 1\n"
                                                      "3 0 2 1 255 0 0\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  const Read r = read(fine);
  ASSERT_TRUE(r.ok) << r.report.error;
  EXPECT_EQ(num_faces(r.mesh), 4u);
}

// Every input the fuzzer found a problem with (test/fuzz/regressions, the format in the
// first byte as the harness takes it) goes through the reader and, if it reads, a small
// decomposition: under the sanitizers, with no report. One of them made a profile of a
// single point, which the measure's resampling read past.
TEST(UnusualInput, FuzzerRegressionsRunClean)
{
  static const char* const formats[] = {"off", "ply", "obj", "stl"};
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(GCD_FUZZ_REGRESSIONS)) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_FALSE(bytes.empty());
    const std::string path = write_file(entry.path().filename().string() + "." + formats[bytes[0] % 4],
                                        bytes.substr(1));
    const Read r = read(path);
    if (r.ok) {
      std::map<face_descriptor, std::size_t> part;
      EXPECT_NO_THROW(CGAL::generalized_cylinder_decomposition<CGAL::Sequential_tag>(
          r.mesh, boost::make_assoc_property_map(part), CGAL::parameters::number_of_samples(10)))
          << entry.path();
    }
    ++files;
  }
  EXPECT_GE(files, 4u);
}

// -- Coordinates ---------------------------------------------------------------------------

TEST(UnusualInput, NanAndInfiniteCoordinates)
{
  std::vector<Point_3> points = tetrahedron_points();
  Polygons polygons = tetrahedron_triangles();
  points.push_back(Point_3(std::nan(""), 0, 0));
  points.push_back(Point_3(0, std::numeric_limits<double>::infinity(), 0));
  polygons.push_back({0, 1, 4});
  polygons.push_back({1, 2, 5});
  // in text, "nan" and "inf" are not numbers to CGAL's OFF reader: the file is refused
  const std::string text = write_file("nan.off", off_text(points, polygons));
  const Read refused = read(text);
  EXPECT_FALSE(refused.ok);
  expect_tool_exit_code(text, 1);
  // in binary, they are read, and the polygons that use them are removed
  const std::string binary = write_file("nan.ply", binary_ply(points, polygons));
  const Read r = read(binary);
  ASSERT_TRUE(r.ok) << r.report.error;
  EXPECT_EQ(r.report.invalid_polygons_removed, 2u);
  EXPECT_EQ(num_faces(r.mesh), 4u);
  expect_a_partition(decompose(r.mesh));
  expect_tool_exit_code(binary, 0);

  Mesh direct;  // given to the library as it is, the mesh is refused
  CGAL::make_tetrahedron(Point_3(std::nan(""), 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(0, 0, 1), direct);
  EXPECT_THROW(decompose(direct), GCD::Invalid_input);
}

TEST(UnusualInput, CoordinatesAroundTenToThePlusAndMinusThirty)
{
  // scaled by powers of two, exactly: the same parts, face for face
  const Mesh mesh = Synthetic_shapes::t_junction().mesh;
  const Decomposed unit = decompose(mesh);
  for (double factor : {std::ldexp(1., 100), std::ldexp(1., -100)})
    EXPECT_EQ(decompose(scaled(mesh, factor)).labels, unit.labels) << "scaled by " << factor;
  // scaled by 1e30 and 1e-30, with rounding: the same number of parts
  for (double factor : {1e30, 1e-30}) {
    const Decomposed d = decompose(scaled(mesh, factor));
    expect_a_partition(d);
    EXPECT_EQ(d.parts, unit.parts) << "scaled by " << factor;
  }
  expect_tool_exit_code(write_file("huge.off", off_text(scaled(mesh, 1e30))), 0);
  expect_tool_exit_code(write_file("tiny.off", off_text(scaled(mesh, 1e-30))), 0);
}

// -- Tiny and degenerate shapes ---------------------------------------------------------

TEST(UnusualInput, OneTriangle)
{
  const std::string path = write_file("triangle.off", off_text(tetrahedron_points(), {{0, 1, 2}}));
  const Read r = read(path);
  ASSERT_TRUE(r.ok) << r.report.error;
  EXPECT_EQ(r.report.isolated_vertices_removed + r.report.soup_points_removed, 1u);
  const Decomposed d = decompose(r.mesh);
  expect_a_partition(d);
  EXPECT_EQ(d.parts, 1u);
  expect_tool_exit_code(path, 0);
}

TEST(UnusualInput, Tetrahedron)
{
  const std::string path = write_file("tetrahedron.off", off_text(tetrahedron_points(), tetrahedron_triangles()));
  const Read r = read(path);
  ASSERT_TRUE(r.ok) << r.report.error;
  EXPECT_TRUE(r.report.nothing_changed());
  const Decomposed d = decompose(r.mesh);
  expect_a_partition(d);
  EXPECT_LE(d.parts, 4u);
  expect_tool_exit_code(path, 0);
}

TEST(UnusualInput, SphereHasNoCylinder)
{
  Mesh sphere;
  CGAL::make_icosahedron(sphere, Point_3(0, 0, 0), 1.);
  // a finer sphere: the profile of a circle of radius sqrt(1 - z^2), swept along z
  const Mesh round = Synthetic_shapes::sweep(
      Synthetic_shapes::circle_with_radius([](double t) { return std::sqrt(std::max(0., 1. - (2 * t - 1) * (2 * t - 1))) + 1e-3; }),
      Synthetic_shapes::straight_axis(Point_3(0, 0, -1), Point_3(0, 0, 1)));
  for (const Mesh* mesh : {static_cast<const Mesh*>(&sphere), &round}) {
    const Decomposed d = decompose(*mesh);
    expect_a_partition(d);
    EXPECT_LE(d.parts, 4u) << "a sphere falls into few parts";
  }
  expect_tool_exit_code(write_file("sphere.off", off_text(round)), 0);
}

TEST(UnusualInput, FlatGridWithNoExtentAlongOneAxis)
{
  Mesh grid;
  CGAL::make_grid(30, 30, grid, [](std::size_t i, std::size_t j) { return Point_3(double(i) / 30, double(j) / 30, 0); },
                  true);
  const Decomposed d = decompose(grid);
  expect_a_partition(d);
  expect_tool_exit_code(write_file("grid.off", off_text(grid)), 0);
}

TEST(UnusualInput, ZeroAreaFaces)
{
  // a tetrahedron whose face (a, b, d) is split at the midpoint m of ab, and the sliver
  // (a, b, m) that closes it: exactly collinear, zero area
  std::vector<Point_3> points = tetrahedron_points();
  points.push_back(Point_3(0.5, 0, 0));
  const Polygons polygons = {{0, 2, 1}, {0, 4, 3}, {4, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 1, 4}};
  const std::string path = write_file("zero_area.off", off_text(points, polygons));
  const Read r = read(path);
  ASSERT_TRUE(r.ok) << r.report.error;
  EXPECT_EQ(r.report.degenerate_faces_repaired, 1u);
  for (face_descriptor f : faces(r.mesh)) EXPECT_FALSE(PMP::is_degenerate_triangle_face(f, r.mesh));
  EXPECT_TRUE(CGAL::is_closed(r.mesh));
  expect_decomposed(r.mesh, path);

  Mesh direct;  // given to the library as it is, the sliver is decomposed with the rest
  PMP::polygon_soup_to_polygon_mesh(points, polygons, direct);
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(direct));
  expect_a_partition(decompose(direct));
}

TEST(UnusualInput, IsolatedVertices)
{
  std::vector<Point_3> points = tetrahedron_points();
  points.push_back(Point_3(0.3, 0.3, 0.3));
  points.push_back(Point_3(5, 5, 5));
  const std::string path = write_file("isolated.off", off_text(points, tetrahedron_triangles()));
  const Read r = read(path);
  ASSERT_TRUE(r.ok) << r.report.error;
  EXPECT_EQ(r.report.soup_points_removed, 2u);
  EXPECT_EQ(num_vertices(r.mesh), 4u);
  expect_tool_exit_code(path, 0);

  Mesh direct = Synthetic_shapes::t_junction().mesh;  // the library ignores them
  const Decomposed without = decompose(direct);
  direct.add_vertex(Point_3(0, 0, 0.01));
  EXPECT_EQ(decompose(direct).labels, without.labels);
}

// -- Polygons and soups ------------------------------------------------------------------

TEST(UnusualInput, QuadsAndLargerPolygons)
{
  // a hexagonal prism: six quads and two hexagons
  std::vector<Point_3> points;
  for (int level = 0; level < 2; ++level)
    for (int k = 0; k < 6; ++k)
      points.push_back(Point_3(std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 2. * level));
  Polygons polygons = {{5, 4, 3, 2, 1, 0}, {6, 7, 8, 9, 10, 11}};
  for (std::size_t k = 0; k < 6; ++k) polygons.push_back({k, (k + 1) % 6, 6 + (k + 1) % 6, 6 + k});
  const std::string path = write_file("prism.off", off_text(points, polygons));
  const Read r = read(path);
  ASSERT_TRUE(r.ok) << r.report.error;
  EXPECT_EQ(r.report.faces_triangulated, 8u);
  EXPECT_TRUE(CGAL::is_triangle_mesh(r.mesh));
  EXPECT_TRUE(CGAL::is_closed(r.mesh));
  expect_decomposed(r.mesh, path);

  Mesh direct;  // given to the library as it is, a quad mesh is refused
  CGAL::make_hexahedron(Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(1, 1, 0), Point_3(0, 1, 0), Point_3(0, 1, 1),
                        Point_3(0, 0, 1), Point_3(1, 0, 1), Point_3(1, 1, 1), direct);
  EXPECT_THROW(decompose(direct), GCD::Invalid_input);
}

TEST(UnusualInput, SoupWithNonManifoldEdges)
{
  // three tetrahedra around one common edge (0, 1)
  std::vector<Point_3> points = {Point_3(0, 0, 0), Point_3(0, 0, 1)};
  Polygons polygons;
  for (int k = 0; k < 3; ++k) {
    points.push_back(Point_3(std::cos(2 * k * M_PI / 3), std::sin(2 * k * M_PI / 3), 0.5));
    polygons.push_back({0, 1, points.size() - 1});
  }
  const std::string path = write_file("non_manifold_edge.off", off_text(points, polygons));
  const Read r = read(path);
  ASSERT_TRUE(r.ok) << r.report.error;
  EXPECT_GE(r.report.points_duplicated, 2u);
  EXPECT_EQ(num_faces(r.mesh), 3u);
  expect_decomposed(r.mesh, path);
}

TEST(UnusualInput, NonManifoldVertex)
{
  // two tetrahedra that share one vertex
  std::vector<Point_3> points = tetrahedron_points();
  Polygons polygons = tetrahedron_triangles();
  for (const Point_3& p : {Point_3(-1, 0, 0), Point_3(0, -1, 0), Point_3(0, 0, -1)}) points.push_back(p);
  for (const auto& t : Polygons{{0, 4, 5}, {0, 5, 6}, {0, 6, 4}, {4, 6, 5}}) polygons.push_back(t);
  const std::string path = write_file("non_manifold_vertex.off", off_text(points, polygons));
  const Read r = read(path);
  ASSERT_TRUE(r.ok) << r.report.error;
  EXPECT_EQ(r.report.points_duplicated, 1u);
  EXPECT_EQ(num_faces(r.mesh), 8u);
  expect_decomposed(r.mesh, path);
}

TEST(UnusualInput, InconsistentOrientation)
{
  Polygons polygons = tetrahedron_triangles();
  std::swap(polygons[2][0], polygons[2][1]);
  const std::string path = write_file("inconsistent.off", off_text(tetrahedron_points(), polygons));
  const Read r = read(path);
  ASSERT_TRUE(r.ok) << r.report.error;
  EXPECT_TRUE(r.report.orientation_changed);
  EXPECT_TRUE(CGAL::is_closed(r.mesh));
  expect_decomposed(r.mesh, path);
}

TEST(UnusualInput, DuplicatedFaces)
{
  Polygons polygons = tetrahedron_triangles();
  polygons.push_back(polygons[1]);
  polygons.push_back({polygons[2][2], polygons[2][1], polygons[2][0]});
  const std::string path = write_file("duplicated.off", off_text(tetrahedron_points(), polygons));
  const Read r = read(path);
  ASSERT_TRUE(r.ok) << r.report.error;
  EXPECT_EQ(r.report.soup_polygons_removed, 2u);
  EXPECT_EQ(num_faces(r.mesh), 4u);
  expect_decomposed(r.mesh, path);
}

TEST(UnusualInput, ObjStlAndGocadFiles)
{
  const Mesh mesh = Synthetic_shapes::t_junction().mesh;
  std::vector<Point_3> points;
  Polygons polygons;
  PMP::polygon_mesh_to_polygon_soup(mesh, points, polygons);
  std::ostringstream obj;
  obj.precision(17);
  for (const Point_3& p : points) obj << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (const auto& t : polygons) obj << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  const std::string obj_path = write_file("t_junction.obj", obj.str());
  std::ostringstream stl;
  stl.precision(17);
  CGAL::IO::write_STL(stl, points, polygons, CGAL::parameters::use_binary_mode(false));
  const std::string stl_path = write_file("t_junction.stl", stl.str());
  std::ostringstream gocad;
  CGAL::IO::write_GOCAD(gocad, points, polygons, CGAL::parameters::stream_precision(17));
  const std::string gocad_path = write_file("t_junction.ts", gocad.str());
  const Decomposed original = decompose(mesh);
  for (const std::string& path : {obj_path, stl_path, gocad_path}) {
    const Read r = read(path);
    ASSERT_TRUE(r.ok) << path << ": " << r.report.error;
    EXPECT_EQ(num_faces(r.mesh), num_faces(mesh));
    EXPECT_EQ(decompose(r.mesh).parts, original.parts) << path;
    expect_tool_exit_code(path, 0);
  }
}

// -- Topology ----------------------------------------------------------------------------

TEST(UnusualInput, SelfIntersections)
{
  // two tubes that pass through each other, not joined
  Mesh crossing = tube(Point_3(-0.6, 0, 0), Point_3(0.6, 0, 0), 0.1);
  CGAL::copy_face_graph(tube(Point_3(0, -0.6, 0.02), Point_3(0, 0.6, 0.02), 0.08), crossing);
  const Decomposed d = decompose(crossing);
  expect_a_partition(d);
  EXPECT_GE(d.parts, 2u);
  expect_tool_exit_code(write_file("crossing.off", off_text(crossing)), 0);
}

TEST(UnusualInput, SeveralComponentsEachDecomposed)
{
  Mesh three = tube(Point_3(0, 0, 0), Point_3(1, 0, 0), 0.1);
  CGAL::copy_face_graph(tube(Point_3(0, 1, 0), Point_3(0, 1, 0.8), 0.12), three);
  CGAL::copy_face_graph(Synthetic_shapes::t_junction().mesh, three);
  const Decomposed d = decompose(three);
  expect_a_partition(d);
  const std::vector<std::size_t> component = components_of(three);
  std::map<std::size_t, std::set<std::size_t>> components_of_part, parts_of_component;
  for (std::size_t i = 0; i < d.labels.size(); ++i) {
    components_of_part[d.labels[i]].insert(component[i]);
    parts_of_component[component[i]].insert(d.labels[i]);
  }
  for (const auto& [part, components] : components_of_part) EXPECT_EQ(components.size(), 1u) << "part " << part;
  ASSERT_EQ(parts_of_component.size(), 3u);
  EXPECT_EQ(parts_of_component[component.front()].size(), 1u) << "the first tube is one part";
  expect_tool_exit_code(write_file("three.off", off_text(three)), 0);
}

TEST(UnusualInput, OpenSurfaces)
{
  // a disk, an open tube, and a Moebius strip (a soup: it has no consistent orientation)
  Mesh disk;
  CGAL::make_grid(24, 4, disk, [](std::size_t i, std::size_t j) {
    const double angle = 2 * M_PI * double(i % 24) / 24, r = 0.25 + 0.25 * double(j);
    return Point_3(r * std::cos(angle), r * std::sin(angle), 0.);
  }, true);
  PMP::stitch_borders(disk);
  const Mesh open_tube = tube(Point_3(0, 0, 0), Point_3(0, 0, 1), 0.1, false);
  std::vector<Point_3> points;
  Polygons polygons;
  const std::size_t steps = 60;
  for (std::size_t i = 0; i < steps; ++i)
    for (int side : {-1, 1}) {
      const double u = 2 * M_PI * double(i) / steps, w = 0.2 * side;
      points.push_back(Point_3((1 + w * std::cos(u / 2)) * std::cos(u), (1 + w * std::cos(u / 2)) * std::sin(u),
                               w * std::sin(u / 2)));
    }
  for (std::size_t i = 0; i < steps; ++i) {
    const std::size_t a = 2 * i, b = 2 * i + 1;
    const std::size_t c = i + 1 < steps ? 2 * i + 2 : 1, d = i + 1 < steps ? 2 * i + 3 : 0;  // the half twist
    polygons.push_back({a, c, b});
    polygons.push_back({b, c, d});
  }
  const std::string moebius = write_file("moebius.off", off_text(points, polygons));
  const Read r = read(moebius);
  ASSERT_TRUE(r.ok) << r.report.error;
  EXPECT_GE(r.report.points_duplicated, 1u) << "a Moebius strip is cut to be oriented";
  for (const Mesh* mesh : {static_cast<const Mesh*>(&disk), &r.mesh}) expect_a_partition(decompose(*mesh));
  // 100 samples: with the default 500, the merging of an open tube's local cylinders takes
  // 22 s here and minutes on a shorter tube (the manual's table; the slow tail is its own
  // issue), so neither the tool nor the default runs on it
  const Decomposed tube_parts = decompose(open_tube, 100);
  expect_a_partition(tube_parts);
  EXPECT_EQ(tube_parts.parts, 1u);
  expect_tool_exit_code(moebius, 0);
}

// -- Size ----------------------------------------------------------------------------------

// The sizes of the two tests below are what the optimized build checks; under the
// sanitizers, whose checks do not depend on the size, they are a tenth of it (the two took
// 290 s of the sanitizers' 782 s at full size).
#ifdef GCD_REDUCED_SUITE
constexpr std::size_t size_divisor = 10;
#else
constexpr std::size_t size_divisor = 1;
#endif

TEST(UnusualInput, AMillionFaces)
{
  Synthetic_shapes::Sweep_options options;
  options.vertices_around = 500;
  options.rings_along = 1000 / size_divisor + 1;
  const Mesh big = Synthetic_shapes::sweep(Synthetic_shapes::circle(0.1),
                                           Synthetic_shapes::straight_axis(Point_3(0, 0, 0), Point_3(0, 0, 1)), options);
  ASSERT_GE(num_faces(big), 1000000u / size_divisor);
  // 100 samples, not 500: the size of the mesh is what is tested, and the default takes
  // 100 s and 5.4 GB here (see the manual's table)
  const Decomposed d = decompose(big, 100);
  expect_a_partition(d);
  EXPECT_EQ(d.parts, 1u);
}

TEST(UnusualInput, AHundredThousandTinyComponents)
{
  std::vector<Point_3> points;
  Polygons polygons;
  for (std::size_t k = 0; k < 100000 / size_divisor; ++k) {
    const double x = double(k % 100), y = double((k / 100) % 100), z = double(k / 10000);
    for (const Point_3& p : tetrahedron_points()) points.push_back(Point_3(p.x() * 0.01 + x, p.y() * 0.01 + y, p.z() * 0.01 + z));
    for (const auto& t : tetrahedron_triangles(4 * k)) polygons.push_back(t);
  }
  Mesh many;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, many);
  const Decomposed d = decompose(many);
  expect_a_partition(d);
  const std::vector<std::size_t> component = components_of(many);
  std::map<std::size_t, std::set<std::size_t>> components_of_part;
  for (std::size_t i = 0; i < d.labels.size(); ++i) components_of_part[d.labels[i]].insert(component[i]);
  for (const auto& [part, components] : components_of_part) EXPECT_EQ(components.size(), 1u) << "part " << part;
}
