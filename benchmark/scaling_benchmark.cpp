// Cost against size: Princeton Segmentation Benchmark models refined by CGAL's Loop
// subdivision (each level multiplies the faces by 4), segmented by the decomposition and
// by CGAL's SDF segmentation, each (model, level, method) in a fresh process.
//
//   scaling_benchmark --data ROOT [--ids 141,348] [--levels 0,1,2,3] [--methods gcd,sdf]
//
// (`scaling_benchmark --run METHOD OFF LEVEL RESULT` is what each child runs.) Prints a
// CSV line per run on stdout: the model, the level, its faces, the method, whether it
// finished (in 1800 s), its seconds (the segmentation alone, not reading nor subdividing),
// microseconds per face and the child's peak memory (the subdivided mesh included).
// Both methods run at their defaults; the decomposition on every core, as SDF does.

#include "Child_process.h"
#include "Default_decomposition.h"

#include <CGAL/generalized_cylinder_decomposition.h>

#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/mesh_segmentation.h>
#include <CGAL/subdivision_method_3.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using Mesh = Default_decomposition::Mesh;

namespace {

struct Options
{
  fs::path data;
  std::vector<std::string> ids{"141", "348"};
  std::vector<std::string> levels{"0", "1", "2", "3"};
  std::vector<std::string> methods{"gcd", "sdf"};
};

std::vector<std::string> split(const std::string& text)
{
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');)
    if (!part.empty()) parts.push_back(part);
  return parts;
}

Options parse(int argc, char** argv)
{
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--data") o.data = value;
    else if (key == "--ids") o.ids = split(value);
    else if (key == "--levels") o.levels = split(value);
    else if (key == "--methods") o.methods = split(value);
    else throw std::invalid_argument("unknown option " + key);
  }
  if (o.data.empty())
    throw std::invalid_argument("usage: scaling_benchmark --data ROOT [--ids 141,348] [--levels 0,1,2,3] "
                                "[--methods gcd,sdf]");
  for (const auto& m : o.methods)
    if (m != "gcd" && m != "sdf") throw std::invalid_argument("unknown method " + m);
  return o;
}

// The child: reads, subdivides, segments; writes the faces and the seconds to `result`.
int run_in_this_process(const std::string& method, const char* off, int level, const char* result)
{
  Mesh mesh;
  std::ifstream in(off);
  if (!CGAL::IO::read_OFF(in, mesh)) return 1;
  if (level > 0) CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(level));
  auto segment = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:segment", 0).first;
  const auto start = std::chrono::steady_clock::now();
  if (method == "gcd") CGAL::generalized_cylinder_decomposition(mesh, segment);
  else CGAL::segmentation_via_sdf_values(mesh, segment);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ofstream out(result);
  out << num_faces(mesh) << " " << seconds << "\n";
  return out ? 0 : 1;
}

void run_in_child(const Options& options, const std::string& id, const std::string& level, const std::string& method)
{
  const fs::path off = options.data / "off" / (id + ".off");
  const fs::path result = fs::temp_directory_path() / ("scaling_benchmark_" + std::to_string(getpid()) + ".txt");
  const Child_process::Result child =
      Child_process::run_this_program("scaling_benchmark", {"--run", method, off.string(), level, result.string()}, 1800);
  std::size_t faces = 0;
  double seconds = 0.;
  std::ifstream in(result);
  in >> faces >> seconds;
  in.close();
  fs::remove(result);
  std::printf("%s,%s,%zu,%s,%s,%.3f,%.3f,%.1f\n", id.c_str(), level.c_str(), faces, method.c_str(),
              child.ok ? "ok" : "failed", seconds, faces > 0 ? 1e6 * seconds / double(faces) : 0., child.peak_mib);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv)
{
  try {
    if (argc == 6 && std::string(argv[1]) == "--run")
      return run_in_this_process(argv[2], argv[3], std::stoi(argv[4]), argv[5]);
    const Options options = parse(argc, argv);
    std::printf("model,level,faces,method,status,seconds,microseconds_per_face,peak_mib\n");
    for (const auto& id : options.ids)
      for (const auto& level : options.levels)
        for (const auto& method : options.methods) run_in_child(options, id, level, method);
  } catch (const std::exception& e) {
    std::cerr << "scaling_benchmark: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
