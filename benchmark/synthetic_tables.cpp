// The synthetic tables of benchmark/README.md: every shape of the catalogue and of the
// catalogue of proportions decomposed at the package's defaults, beside its ground truth
// (not a Google Benchmark). The catalogue's part counts are asserted by
// test_decomposition; the proportions' are not (several are wrong today, and this table
// is how that is measured), which is why they are here rather than in the tests.
//
//   synthetic_tables [--write DIRECTORY] [catalogue|proportions]...   (both when none is named)
//
// Prints a Markdown table per catalogue, then its exact part counts and mean 1 - Rand
// index; exits with 1 on an unknown name. With --write, each shape's mesh, ground truth
// and parts go to DIRECTORY/<name>.off, <name>.truth.seg and <name>.seg (line i: the part
// of face i), so that the parts can be looked at, face for face as the table scored them.

#include "Default_decomposition.h"
#include "Synthetic_shapes.h"
#include "metrics/Segmentation_metrics.h"

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/generalized_cylinder_decomposition.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

using Synthetic_shapes::Labeled_shape;
using Synthetic_shapes::Mesh;

// The shape, its ground truth and its parts under `directory`; false when a file cannot be written.
bool write_shape(const std::filesystem::path& directory, const Labeled_shape& shape,
                 const std::vector<std::size_t>& labels, const std::vector<std::size_t>& truth)
{
  std::filesystem::create_directories(directory);
  const auto write_labels = [](const std::filesystem::path& path, const std::vector<std::size_t>& values) {
    std::ofstream out(path);
    for (std::size_t value : values) out << value << "\n";
    return bool(out);
  };
  return CGAL::IO::write_polygon_mesh((directory / (shape.name + ".off")).string(), shape.mesh,
                                      CGAL::parameters::stream_precision(17)) &&
         write_labels(directory / (shape.name + ".truth.seg"), truth) &&
         write_labels(directory / (shape.name + ".seg"), labels);
}

// One row of the table; returns the shape's 1 - Rand index. Writes the shape under
// `directory` when it is not empty.
double print_row(const Labeled_shape& shape, std::size_t& exact, const std::filesystem::path& directory)
{
  Mesh mesh = shape.mesh;  // a copy, with the same face indices, to hold the part map
  auto part = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:part", 0).first;
  CGAL::Generalized_cylinder_decomposition::Decomposition_statistics s;
  const std::size_t parts = CGAL::generalized_cylinder_decomposition(mesh, part, CGAL::parameters::statistics(&s));
  std::vector<std::size_t> labels, truth;
  for (Mesh::Face_index f : faces(mesh)) {
    labels.push_back(part[f]);
    truth.push_back(shape.part_of(f));
  }
  const double error = Segmentation_metrics::rand_index_error(labels, truth);
  if (!directory.empty() && !write_shape(directory, shape, labels, truth))
    std::fprintf(stderr, "cannot write %s under %s\n", shape.name.c_str(), directory.string().c_str());
  exact += parts == shape.expected_parts ? 1 : 0;
  std::printf("| %s | %zu | %zu | %zu | %.4f | %zu | %zu | %zu | %zu | %zu | %.2f |\n", shape.name.c_str(),
              std::size_t(num_faces(shape.mesh)), shape.expected_parts, parts, error, s.local_cylinders,
              s.non_local_cylinders, s.building_blocks, s.joints, s.candidate_cylinders, s.total_seconds);
  return error;
}

void print_table(const std::string& name, const std::vector<Labeled_shape>& shapes,
                 const std::filesystem::path& directory)
{
  std::printf("%s\n\n", name.c_str());
  std::printf("| shape | faces | expected parts | found | 1 - Rand index | #lc | #nc | blocks | joints | #cc | seconds |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  std::size_t exact = 0;
  double error_sum = 0.;
  for (const Labeled_shape& shape : shapes) error_sum += print_row(shape, exact, directory);
  std::printf("\nexact part count: %zu of %zu, mean 1 - Rand index %.4f\n\n", exact, shapes.size(),
              error_sum / double(shapes.size()));
}

}  // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> names(argv + 1, argv + argc);
  std::filesystem::path directory;
  if (names.size() >= 2 && names.front() == "--write") {
    directory = names[1];
    names.erase(names.begin(), names.begin() + 2);
  }
  if (names.empty()) names = {"catalogue", "proportions"};
  for (const std::string& name : names) {
    if (name == "catalogue")
      print_table(name, Synthetic_shapes::catalogue(), directory);
    else if (name == "proportions")
      print_table(name, Synthetic_shapes::proportions_catalogue(), directory);
    else {
      std::fprintf(stderr, "unknown catalogue %s (catalogue or proportions)\n", name.c_str());
      return 1;
    }
  }
  return 0;
}
