// Decomposes a mesh into generalized cylinders and writes the curve skeleton of the
// decomposition (paper section 6): the parts' axes joined where the parts meet, smoothed.
//
//   extract_skeleton [INPUT] [OUTPUT.polylines.txt]
//
// INPUT is any mesh read_and_repair_mesh() reads (default: the bundled
// data/t_junction.off). The output is CGAL's polylines format, one branch per line
// ("n x1 y1 z1 ... xn yn zn"), default "skeleton.polylines.txt". Prints the number of
// parts, skeleton vertices, branches and junctions.
//
// Exit code: 0 done; 1 the file cannot be read; 2 the library refuses the mesh; 3 the
// output cannot be written.

#include <CGAL/Generalized_cylinder_decomposition/IO/read_and_repair_mesh.h>
#include <CGAL/Generalized_cylinder_decomposition/extract_curve_skeleton.h>
#include <CGAL/generalized_cylinder_decomposition.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace GCD = CGAL::Generalized_cylinder_decomposition;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Skeleton = GCD::Curve_skeleton<Mesh, Kernel::Point_3>;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : std::string(GCD_DATA_DIR) + "/t_junction.off";
  const std::string output = argc > 2 ? argv[2] : "skeleton.polylines.txt";
  Mesh mesh;
  GCD::Mesh_repair_report repairs;
  if (!GCD::read_and_repair_mesh(input, mesh, repairs)) {
    std::cerr << input << ": " << repairs.error << "\n";
    return 1;
  }
  for (const std::string& change : repairs.changes()) std::printf("repaired: %s\n", change.c_str());

  auto part = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:part", 0).first;
  std::vector<GCD::Generalized_cylinder<Mesh, Kernel>> cylinders;
  Skeleton skeleton;
  try {
    CGAL::generalized_cylinder_decomposition(
        mesh, part, CGAL::parameters::generalized_cylinders(std::back_inserter(cylinders)));
    CGAL::extract_curve_skeleton(mesh, part, cylinders, skeleton);
  } catch (const GCD::Invalid_input& error) {
    std::cerr << input << ": " << error.what() << "\n";
    return 2;
  }

  std::ofstream out(output);
  out.precision(17);
  const auto branches = GCD::skeleton_branches(skeleton);
  for (const auto& branch : branches) {
    out << branch.size();
    for (auto v : branch) out << " " << skeleton[v].point;
    out << "\n";
  }
  if (!out) {
    std::cerr << "cannot write " << output << "\n";
    return 3;
  }
  std::size_t junctions = 0;
  for (auto v : CGAL::make_range(vertices(skeleton))) junctions += degree(v, skeleton) >= 3 ? 1 : 0;
  std::printf("%s: %zu parts; skeleton: %zu vertices, branches: %zu, junctions: %zu\n", input.c_str(),
              cylinders.size(), std::size_t(num_vertices(skeleton)), branches.size(), junctions);
  std::printf("wrote %s\n", output.c_str());
  return 0;
}
