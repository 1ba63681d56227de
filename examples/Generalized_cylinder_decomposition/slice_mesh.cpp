// Prints every profile of a mesh cut by a plane.
//
//   slice_mesh MESH px py pz nx ny nz
//
// The plane goes through (px, py, pz) with normal (nx, ny, nz).

#include <CGAL/Generalized_cylinder_decomposition/IO/read_and_repair_mesh.h>
#include <CGAL/Generalized_cylinder_decomposition/Profile_slicer.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace GCD = CGAL::Generalized_cylinder_decomposition;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv)
{
  if (argc != 8) {
    std::cerr << "usage: slice_mesh MESH px py pz nx ny nz\n";
    return 2;
  }
  Mesh mesh;
  CGAL::Generalized_cylinder_decomposition::Mesh_repair_report repairs;
  if (!CGAL::Generalized_cylinder_decomposition::read_and_repair_mesh(argv[1], mesh, repairs)) {
    std::cerr << argv[1] << ": " << repairs.error << "\n";
    return 1;
  }
  for (const std::string& change : repairs.changes()) std::cout << "repaired: " << change << "\n";
  double v[6];
  for (int i = 0; i < 6; ++i) v[i] = std::atof(argv[i + 2]);
  const Kernel::Plane_3 plane(Kernel::Point_3(v[0], v[1], v[2]), Kernel::Vector_3(v[3], v[4], v[5]));

  const GCD::Profile_slicer<Mesh> slicer(mesh);
  std::vector<GCD::Profile_slicer<Mesh>::Profile> profiles;
  slicer.all_profiles(plane, std::back_inserter(profiles));
  std::cout << profiles.size() << (profiles.size() == 1 ? " profile\n" : " profiles\n");
  for (const auto& profile : profiles)
    std::cout << "  " << (profile.closed ? "closed" : "open") << ", " << profile.points.size() << " points, length "
              << profile.length() << "\n";
  return 0;
}
