// Decomposes meshes on a given number of threads and writes their labels, for
// scripts/check_determinism.sh to compare across thread counts and processes (not a
// Google Benchmark).
//
//   determinism_check THREADS OUT_DIR MESH...
//
// Writes OUT_DIR/NAME.seg for each MESH (NAME: the file name without its extension), the
// part of each face on its own line, as decompose_mesh does with the package's defaults.

#include "Default_decomposition.h"
#include <CGAL/generalized_cylinder_decomposition.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#endif

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

namespace {

bool decompose_to(const std::string& input, const std::filesystem::path& output)
{
  Mesh mesh;
  if (!CGAL::IO::read_polygon_mesh(input, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::fprintf(stderr, "cannot read a triangle mesh from %s\n", input.c_str());
    return false;
  }
  auto part = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:part", 0).first;
  CGAL::generalized_cylinder_decomposition(mesh, part);
  std::ofstream seg(output);
  for (auto f : faces(mesh)) seg << part[f] << "\n";
  return bool(seg);
}

}  // namespace

int main(int argc, char** argv)
{
  if (argc < 4) {
    std::fprintf(stderr, "usage: determinism_check THREADS OUT_DIR MESH...\n");
    return 2;
  }
  const int threads = std::atoi(argv[1]);
  const std::filesystem::path out = argv[2];
  std::filesystem::create_directories(out);
  bool ok = true;
  const auto run_all = [&] {
    for (int i = 3; i < argc; ++i)
      ok = decompose_to(argv[i], out / (std::filesystem::path(argv[i]).stem().string() + ".seg")) && ok;
  };
#ifdef CGAL_LINKED_WITH_TBB
  // the arena has `threads` slots, and the global limit lets TBB start that many threads
  // even on a machine with fewer cores
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
  tbb::task_arena arena(threads);
  arena.execute(run_all);
#else
  if (threads != 1) std::fprintf(stderr, "determinism_check: built without TBB, every run is sequential\n");
  run_all();
#endif
  return ok ? 0 : 1;
}
