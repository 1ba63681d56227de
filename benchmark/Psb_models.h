// The Princeton Segmentation Benchmark meshes the micro-benchmarks run on: the data root
// is $GCD_PSB_ROOT, by default ../shared/data/psb beside the repository (GCD_DEFAULT_PSB_ROOT);
// the models are $GCD_PSB_IDS (comma-separated), by default 1,101,181,285.

#ifndef GCD_BENCHMARK_PSB_MODELS_H
#define GCD_BENCHMARK_PSB_MODELS_H

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace Psb_models {

inline std::vector<int> model_ids()
{
  const char* ids = std::getenv("GCD_PSB_IDS");
  std::stringstream in(ids ? ids : "1,101,181,285");
  std::vector<int> result;
  for (std::string id; std::getline(in, id, ',');) result.push_back(std::stoi(id));
  return result;
}

// The mesh of model `id`, read once; exits with a message when it cannot be read.
template <class Mesh>
const Mesh& model(int id)
{
  static std::map<int, Mesh> meshes;
  auto it = meshes.find(id);
  if (it == meshes.end()) {
    const char* root = std::getenv("GCD_PSB_ROOT");
    const std::string path = std::string(root ? root : GCD_DEFAULT_PSB_ROOT) + "/off/" + std::to_string(id) + ".off";
    Mesh mesh;
    if (!CGAL::IO::read_polygon_mesh(path, mesh)) {
      std::cerr << "error: cannot read " << path << " (set GCD_PSB_ROOT)\n";
      std::exit(1);
    }
    it = meshes.emplace(id, std::move(mesh)).first;
  }
  return it->second;
}

// Names a benchmark run after its model (`id`.off) and counts the model's faces.
template <class BenchmarkState, class Mesh>
void label_with_model(BenchmarkState& state, int id, const Mesh& mesh)
{
  state.counters["faces"] = double(mesh.number_of_faces());
  state.SetLabel(std::to_string(id) + ".off");
}

}  // namespace Psb_models

#endif  // GCD_BENCHMARK_PSB_MODELS_H
