// libFuzzer harness: bytes through the reader, the repairs and a small decomposition.
//
// The first byte chooses the format (its value modulo 4: OFF, PLY, OBJ, STL), the others
// are the file. A file that reads and repairs into a mesh of at most a few thousand faces
// is decomposed with few samples, sequentially; the decomposition may refuse it with
// Invalid_input, and nothing else may go wrong: a crash, a sanitizer report, an uncaught
// exception, a timeout or an allocation beyond the limits of scripts/fuzz.sh is a finding.

#include <CGAL/generalized_cylinder_decomposition.h>
#include <CGAL/Generalized_cylinder_decomposition/IO/read_and_repair_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

namespace GCD = CGAL::Generalized_cylinder_decomposition;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size == 0) return 0;
  static const char* const formats[] = {"off", "ply", "obj", "stl"};
  const std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  std::istringstream in(bytes, std::ios::in | std::ios::binary);
  Mesh mesh;
  GCD::Mesh_repair_report report;
  if (!GCD::read_and_repair_mesh(in, bytes.size(), formats[data[0] % 4], mesh, report)) return 0;
  if (num_faces(mesh) > 1000) return 0;  // keeps each input short; size is not what is fuzzed
  auto part = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:part", 0).first;
  try {
    CGAL::generalized_cylinder_decomposition<CGAL::Sequential_tag>(mesh, part,
                                                                   CGAL::parameters::number_of_samples(10));
  } catch (const GCD::Invalid_input&) {
  }
  return 0;
}
