// Measures the cylindricity of a mesh around an axis polyline, and writes the control
// profiles that the measure chose.
//
//   measure_cylindricity [MESH] [AXIS] [OUTPUT]
//
// MESH is an OFF, OBJ or PLY triangle mesh (default: the bundled data/elbow.off); AXIS
// a polyline in CGAL's polylines format, "n x1 y1 z1 ... xn yn zn" on one line (default:
// data/elbow_axis.polylines.txt); OUTPUT, where the control profiles are written as
// polylines (default: control_profiles.polylines.txt). Lengths are normalized by the
// bounding-box diagonal of the mesh, as the decomposition does.

#include <CGAL/Generalized_cylinder_decomposition/IO/read_and_repair_mesh.h>
#include <CGAL/Generalized_cylinder_decomposition/Cylindricity_measure.h>
#include <CGAL/Generalized_cylinder_decomposition/Profile_slicer.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace GCD = CGAL::Generalized_cylinder_decomposition;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_3 = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point_3>;

namespace {

std::vector<Point_3> read_polyline(const std::string& path)
{
  std::ifstream in(path);
  std::size_t n = 0;
  std::vector<Point_3> points;
  if (!(in >> n)) return points;
  for (std::size_t i = 0; i < n; ++i) {
    double x, y, z;
    if (!(in >> x >> y >> z)) return {};
    points.emplace_back(x, y, z);
  }
  return points;
}

}  // namespace

int main(int argc, char** argv)
{
  const std::string data = GCD_DATA_DIR;
  const std::string mesh_path = argc > 1 ? argv[1] : data + "/elbow.off";
  const std::string axis_path = argc > 2 ? argv[2] : data + "/elbow_axis.polylines.txt";
  const std::string output_path = argc > 3 ? argv[3] : "control_profiles.polylines.txt";

  Mesh mesh;
  CGAL::Generalized_cylinder_decomposition::Mesh_repair_report repairs;
  if (!CGAL::Generalized_cylinder_decomposition::read_and_repair_mesh(mesh_path, mesh, repairs)) {
    std::cerr << mesh_path << ": " << repairs.error << "\n";
    return 1;
  }
  for (const std::string& change : repairs.changes()) std::cout << "repaired: " << change << "\n";
  const std::vector<Point_3> axis = read_polyline(axis_path);
  if (axis.size() < 2) {
    std::cerr << "error: cannot read an axis polyline of two points or more from " << axis_path << "\n";
    return 1;
  }

  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));

  const GCD::Profile_slicer<Mesh> slicer(mesh);
  const GCD::Cylindricity_measure<Kernel> measure;  // C = 0.1, alpha = 1, epsilon = 0.005
  const auto evaluation = measure(slicer, axis, diagonal);
  if (!evaluation.is_valid) {
    std::cerr << "error: fewer than two profiles around the axis: is it inside the shape?\n";
    return 1;
  }

  std::cout << mesh_path << ": " << mesh.number_of_faces() << " faces, axis of " << axis.size() << " points\n"
            << "  straightness Es = " << evaluation.straightness << " (" << evaluation.axis_control_points.size() - 2
            << " inserted control points)\n"
            << "  profile variation Ev = " << evaluation.profile_variation << " ("
            << evaluation.control_profile_indices.size() - 2 << " inserted control profiles of " << evaluation.sections.size()
            << ")\n"
            << "  cylindricity = " << evaluation.cylindricity << "\n";

  std::ofstream out(output_path);
  for (std::size_t i : evaluation.control_profile_indices) {
    const auto& section = evaluation.sections[i];
    const std::size_t n = section.points.size() + (section.closed ? 1 : 0);
    out << n;
    for (std::size_t k = 0; k < n; ++k) out << " " << section.points[k % section.points.size()];
    out << "\n";
  }
  std::cout << "  control profiles written to " << output_path << "\n";
  return 0;
}
