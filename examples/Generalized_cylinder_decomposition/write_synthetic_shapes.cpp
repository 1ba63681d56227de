// Writes every synthetic shape of the test catalogues (the catalogue and the catalogue of
// proportions) to OUTPUT_DIR/<name>.off, with its ground truth in OUTPUT_DIR/<name>.seg
// (line i: the part of face i, the Princeton Segmentation Benchmark's format).
//
//   write_synthetic_shapes [OUTPUT_DIR]

#include "Synthetic_shapes.h"

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

int main(int argc, char** argv)
{
  const std::filesystem::path directory = argc > 1 ? argv[1] : "synthetic_shapes";
  std::filesystem::create_directories(directory);
  std::vector<Synthetic_shapes::Labeled_shape> shapes = Synthetic_shapes::catalogue();
  for (Synthetic_shapes::Labeled_shape& shape : Synthetic_shapes::proportions_catalogue()) shapes.push_back(std::move(shape));
  for (const Synthetic_shapes::Labeled_shape& shape : shapes) {
    const std::filesystem::path mesh_path = directory / (shape.name + ".off");
    if (!CGAL::IO::write_polygon_mesh(mesh_path.string(), shape.mesh, CGAL::parameters::stream_precision(17))) {
      std::cerr << "error: cannot write " << mesh_path << "\n";
      return 1;
    }
    std::ofstream labels(directory / (shape.name + ".seg"));
    for (auto f : shape.mesh.faces()) labels << shape.part_of(f) << "\n";
    std::cout << mesh_path.string() << ": " << shape.mesh.number_of_faces() << " faces, " << shape.part_names.size()
              << (shape.part_names.size() == 1 ? " part\n" : " parts\n");
  }
  return 0;
}
