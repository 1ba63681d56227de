// The overlapping cover of the paper's section 5.1 beside the exact cover: parts may
// cross each other, so a cross of two tubes is two parts instead of three.
//
//   overlapping_cover [INPUT]
//
// INPUT is an OFF, OBJ or PLY triangle mesh (default: the bundled data/t_junction.off).

#include <CGAL/generalized_cylinder_decomposition.h>
#include <CGAL/Generalized_cylinder_decomposition/IO/read_and_repair_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdio>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace GCD = CGAL::Generalized_cylinder_decomposition;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : std::string(GCD_DATA_DIR) + "/t_junction.off";
  Mesh mesh;
  CGAL::Generalized_cylinder_decomposition::Mesh_repair_report repairs;
  if (!CGAL::Generalized_cylinder_decomposition::read_and_repair_mesh(input, mesh, repairs)) {
    std::cerr << input << ": " << repairs.error << "\n";
    return 1;
  }
  for (const std::string& change : repairs.changes()) std::cout << "repaired: " << change << "\n";
  auto part = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:part", 0).first;
  for (const bool overlapping : {false, true}) {
    std::vector<GCD::Generalized_cylinder<Mesh, Kernel>> cylinders;
    GCD::Decomposition_statistics statistics;
    const std::size_t parts = CGAL::generalized_cylinder_decomposition(
        mesh, part,
        CGAL::parameters::overlapping_cover(overlapping)
            .generalized_cylinders(std::back_inserter(cylinders))
            .statistics(&statistics));
    std::size_t covered = 0;
    for (const auto& gc : cylinders) covered += gc.faces.size();
    std::printf("%s cover: %zu parts, objective %.4f, %zu faces covered %.2f times on average\n",
                overlapping ? "overlapping" : "exact", parts, statistics.objective, std::size_t(num_faces(mesh)),
                double(covered) / double(num_faces(mesh)));
  }
  return 0;
}
