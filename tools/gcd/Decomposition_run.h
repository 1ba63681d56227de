// What every subcommand that decomposes a mesh shares: the mesh read and repaired, and
// the run, stage by stage, with its progress. Light on purpose: the pipeline's headers are
// in Decomposition_run.cpp alone (each file that took them in compiled for 50 s).

#ifndef GCD_TOOL_DECOMPOSITION_RUN_H
#define GCD_TOOL_DECOMPOSITION_RUN_H

#include "Decomposition_options.h"
#include "Progress_bar.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Generalized_cylinder_decomposition/Decomposition_statistics.h>
#include <CGAL/Generalized_cylinder_decomposition/Generalized_cylinder.h>
#include <CGAL/Generalized_cylinder_decomposition/IO/Mesh_repair_report.h>
#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <string>
#include <vector>

namespace gcd_tool {

// the types of the pipeline compiled once in gcd_default_decomposition
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Cylinder = CGAL::Generalized_cylinder_decomposition::Generalized_cylinder<Mesh, Kernel>;

// the mesh of a file, read and repaired; throws Tool_error(exit_bad_input)
Mesh read_mesh(const std::string& path, CGAL::Generalized_cylinder_decomposition::Mesh_repair_report& repairs);

struct Decomposed_mesh
{
  std::string input;
  Mesh mesh;
  CGAL::Generalized_cylinder_decomposition::Mesh_repair_report repairs;
  std::vector<std::size_t> face_part;  // by face index (Surface_mesh's, which is the order of faces(mesh))
  std::vector<Cylinder> parts;
  CGAL::Generalized_cylinder_decomposition::Decomposition_statistics statistics;
};

// reads `input` and decomposes it as CGAL::generalized_cylinder_decomposition() does;
// throws Tool_error: exit_bad_input for a mesh the library refuses, exit_interrupted
// when the progress bar saw an interrupt
Decomposed_mesh decompose_file(const std::string& input, const Decomposition_options& options,
                               Progress_bar& progress);

}  // namespace gcd_tool

#endif  // GCD_TOOL_DECOMPOSITION_RUN_H
