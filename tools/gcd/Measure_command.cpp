// gcd measure MESH AXIS [-o OUTPUT]: the cylindricity of a mesh about a given axis.

#include "Commands.h"
#include "Decomposition_files.h"
#include "Decomposition_run.h"
#include "Exit_codes.h"

#include <CGAL/Generalized_cylinder_decomposition/Cylindricity_measure.h>
#include <CGAL/Generalized_cylinder_decomposition/Invalid_input.h>
#include <CGAL/Generalized_cylinder_decomposition/Profile_slicer.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace gcd_tool {

namespace {

namespace GCD = CGAL::Generalized_cylinder_decomposition;

struct Measure_arguments
{
  std::string mesh;
  std::string axis;
  std::string output;
  Decomposition_options options;  // only C, alpha and epsilon are used
};

// the first polyline of a file in CGAL's polylines format, "n x1 y1 z1 ... xn yn zn"
std::vector<Kernel::Point_3> read_polyline(const std::string& path)
{
  std::ifstream in(path);
  std::size_t n = 0;
  std::vector<Kernel::Point_3> points;
  if (in >> n) {
    for (std::size_t i = 0; i < n; ++i) {
      double x, y, z;
      if (!(in >> x >> y >> z) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return {};
      points.emplace_back(x, y, z);
    }
  }
  if (points.size() < 2)
    throw Tool_error(exit_bad_input, path + ": cannot read a polyline of two points or more (CGAL's polylines format)");
  return points;
}

double bounding_box_diagonal(const Mesh& mesh)
{
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  return std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                   CGAL::square(box.zmax() - box.zmin()));
}

void run(const Measure_arguments& arguments, const Common_options& common)
{
  GCD::Mesh_repair_report repairs;
  const Mesh mesh = read_mesh(arguments.mesh, repairs);
  const std::vector<Kernel::Point_3> axis = read_polyline(arguments.axis);
  const GCD::Profile_slicer<Mesh> slicer(mesh);
  GCD::Cylindricity_measure<Kernel>::Evaluation evaluation;
  try {
    const GCD::Cylindricity_measure<Kernel> measure(arguments.options.description_length,
                                                    arguments.options.profile_weight, arguments.options.tolerance);
    evaluation = measure(slicer, axis, bounding_box_diagonal(mesh));
  } catch (const GCD::Invalid_input& error) {
    throw Tool_error(exit_bad_input, error.what());
  }
  if (!evaluation.is_valid)
    throw Tool_error(exit_bad_input, "fewer than two profiles around the axis: is it inside the shape?");
  std::ostringstream profiles;
  profiles.precision(17);
  for (std::size_t i : evaluation.control_profile_indices) {
    const auto& section = evaluation.sections[i];
    const std::size_t n = section.points.size() + (section.closed ? 1 : 0);
    profiles << n;
    for (std::size_t k = 0; k < n; ++k) profiles << " " << section.points[k % section.points.size()];
    profiles << "\n";
  }
  if (!arguments.output.empty()) write_file_atomically(arguments.output, profiles.str());
  if (common.json) {
    nlohmann::json summary = {{"mesh", arguments.mesh},
                              {"axis_points", axis.size()},
                              {"cylindricity", evaluation.cylindricity},
                              {"straightness", evaluation.straightness},
                              {"profile_variation", evaluation.profile_variation},
                              {"axis_control_points", evaluation.axis_control_points.size()},
                              {"control_profiles", evaluation.control_profile_indices.size()},
                              {"sections", evaluation.sections.size()}};
    if (!arguments.output.empty()) summary["output"] = arguments.output;
    std::cout << summary.dump() << "\n";
  } else if (!common.quiet) {
    std::printf("%s: cylindricity %.6f (Es %.6f, Ev %.6f), %zu axis control points, %zu control profiles of %zu\n",
                arguments.mesh.c_str(), evaluation.cylindricity, evaluation.straightness, evaluation.profile_variation,
                evaluation.axis_control_points.size(), evaluation.control_profile_indices.size(),
                evaluation.sections.size());
    if (!arguments.output.empty()) std::printf("wrote %s\n", arguments.output.c_str());
  }
}

}  // namespace

void add_measure_command(CLI::App& app, Common_options& common)
{
  auto arguments = std::make_shared<Measure_arguments>();
  CLI::App* command = app.add_subcommand(
      "measure", "the cylindricity Es + alpha Ev of a mesh about an axis polyline (paper section 3), in units of "
                 "the bounding-box diagonal");
  add_mesh_argument(*command, "MESH", arguments->mesh);
  command->add_option("AXIS", arguments->axis, "the axis: a polyline in CGAL's polylines format")
      ->required();
  command->add_option("-o,--output", arguments->output, "where the control profiles are written, as polylines");
  command->add_option("-C,--description-length", arguments->options.description_length, "C")->capture_default_str();
  command->add_option("--alpha", arguments->options.profile_weight, "alpha")->capture_default_str();
  command->add_option("--epsilon", arguments->options.tolerance, "epsilon")->capture_default_str();
  command->callback([arguments, &common] { run(*arguments, common); });
}

}  // namespace gcd_tool
