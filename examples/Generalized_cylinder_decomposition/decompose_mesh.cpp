// Decomposes a mesh into generalized cylinders and writes the parts.
//
//   decompose_mesh [INPUT] [OUTPUT_PREFIX]
//
// INPUT is an OFF, OBJ, PLY, STL or GOCAD (.ts) polygon mesh or polygon soup (default: the bundled
// data/t_junction.off), brought to a triangle mesh by CGAL's repairs (see
// read_and_repair_mesh(); each repair done is printed). Writes OUTPUT_PREFIX.ply (default
// prefix: "decomposition"), the mesh with each face coloured by its part, and
// OUTPUT_PREFIX.seg, the part of each face on its own line (the Princeton Segmentation
// Benchmark's format) in the written mesh's face order, which is the input's when no
// repair changed the faces; prints the statistics of the run and each part's cylindricity.
//
// Exit code: 0 when the mesh is decomposed; 1 when the file cannot be read or nothing is
// left after repair; 2 when the decomposition refuses the mesh; 3 when the output cannot
// be written.

#include <CGAL/generalized_cylinder_decomposition.h>
#include <CGAL/Generalized_cylinder_decomposition/IO/read_and_repair_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/Color.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace GCD = CGAL::Generalized_cylinder_decomposition;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using face_descriptor = Mesh::Face_index;

namespace {

CGAL::IO::Color part_color(std::size_t part)
{
  // golden-ratio hues: neighbouring ids get distant colours
  const double h = std::fmod(0.1 + 0.618033988749895 * double(part), 1.) * 6.;
  const double x = 1. - std::abs(std::fmod(h, 2.) - 1.);
  double r = 0, g = 0, b = 0;
  if (h < 1) { r = 1; g = x; } else if (h < 2) { r = x; g = 1; } else if (h < 3) { g = 1; b = x; }
  else if (h < 4) { g = x; b = 1; } else if (h < 5) { r = x; b = 1; } else { r = 1; b = x; }
  const auto channel = [](double c) { return static_cast<unsigned char>(40 + 215 * c); };
  return CGAL::IO::Color(channel(r), channel(g), channel(b));
}

}  // namespace

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : std::string(GCD_DATA_DIR) + "/t_junction.off";
  const std::string prefix = argc > 2 ? argv[2] : "decomposition";
  Mesh mesh;
  GCD::Mesh_repair_report repairs;
  if (!GCD::read_and_repair_mesh(input, mesh, repairs)) {
    std::cerr << input << ": " << repairs.error << "\n";
    return 1;
  }
  for (const std::string& change : repairs.changes()) std::printf("repaired: %s\n", change.c_str());
  auto part = mesh.add_property_map<face_descriptor, std::size_t>("f:part", 0).first;
  std::vector<GCD::Generalized_cylinder<Mesh, Kernel>> cylinders;
  GCD::Decomposition_statistics statistics;
  std::size_t parts = 0;
  try {
    parts = CGAL::generalized_cylinder_decomposition(
        mesh, part,
        CGAL::parameters::generalized_cylinders(std::back_inserter(cylinders)).statistics(&statistics));
  } catch (const GCD::Invalid_input& error) {
    std::cerr << input << ": " << error.what() << "\n";
    return 2;
  }

  auto color = mesh.add_property_map<face_descriptor, CGAL::IO::Color>("f:color").first;
  for (face_descriptor f : faces(mesh)) color[f] = part_color(part[f]);
  if (!CGAL::IO::write_polygon_mesh(prefix + ".ply", mesh, CGAL::parameters::stream_precision(17))) {
    std::cerr << "cannot write " << prefix << ".ply\n";
    return 3;
  }
  std::ofstream seg(prefix + ".seg");
  for (face_descriptor f : faces(mesh)) seg << part[f] << "\n";
  if (!seg) {
    std::cerr << "cannot write " << prefix << ".seg\n";
    return 3;
  }

  std::printf("%s: %zu faces, %zu parts\n", input.c_str(), std::size_t(num_faces(mesh)), parts);
  std::printf("samples %zu, local GCs %zu, non-local GCs %zu, blocks %zu, joints %zu, candidates %zu\n",
              statistics.samples, statistics.local_cylinders, statistics.non_local_cylinders,
              statistics.building_blocks, statistics.joints, statistics.candidate_cylinders);
  std::printf("objective %.4f (%s), seconds: sampling %.2f, local %.2f, merging %.2f, blocks %.2f, "
              "candidates %.2f, cover %.2f, total %.2f\n",
              statistics.objective, statistics.proven_optimal ? "proven optimal" : "best found",
              statistics.sampling_seconds, statistics.local_cylinder_seconds, statistics.merging_seconds,
              statistics.building_block_seconds, statistics.candidate_seconds, statistics.cover_seconds,
              statistics.total_seconds);
  for (const auto& gc : cylinders)
    std::printf("part %zu: %zu faces, cylindricity %.4f (Es %.4f, Ev %.4f), joints %.4f, %zu control profiles\n",
                gc.part, gc.faces.size(), gc.cylindricity, gc.straightness, gc.profile_variation, gc.joint_cost,
                gc.control_sections.size());
  std::printf("wrote %s.ply and %s.seg\n", prefix.c_str(), prefix.c_str());
  return 0;
}
