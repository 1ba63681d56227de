// gcd skeleton and gcd approximate: the paper's applications (section 6) of a decomposition.

#include "Commands.h"
#include "Decomposition_files.h"
#include "Decomposition_run.h"
#include "Exit_codes.h"

#include <CGAL/Generalized_cylinder_decomposition/Approximation_counts.h>
#include <CGAL/Generalized_cylinder_decomposition/Curve_skeleton.h>
#include <CGAL/Generalized_cylinder_decomposition/Invalid_input.h>
#include <CGAL/Generalized_cylinder_decomposition/approximate_shape.h>
#include <CGAL/Generalized_cylinder_decomposition/extract_curve_skeleton.h>
#include <CGAL/Generalized_cylinder_decomposition/measure_approximation_errors.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

namespace gcd_tool {

namespace {

namespace GCD = CGAL::Generalized_cylinder_decomposition;

struct Application_arguments
{
  std::string input;
  std::string output;
  Decomposition_options options;
  std::size_t profiles = 0;        // approximate: 0 for 10 per described part
  std::size_t control_points = 0;  // approximate: 0 for 10 per profile
};

// the decomposition with the face-part map the applications read
struct Decomposed_with_map
{
  Decomposed_mesh decomposed;
  Mesh::Property_map<Mesh::Face_index, std::size_t> part;
};

Decomposed_with_map decompose_for_application(const Application_arguments& arguments, const Common_options& common)
{
  Progress_bar progress(common.quiet);
  Decomposed_with_map result{decompose_file(arguments.input, arguments.options, progress), {}};
  result.part = result.decomposed.mesh.add_property_map<Mesh::Face_index, std::size_t>("f:part", 0).first;
  for (auto f : faces(result.decomposed.mesh)) result.part[f] = result.decomposed.face_part[f.idx()];
  return result;
}

void run_skeleton(const Application_arguments& arguments, const Common_options& common)
{
  using Skeleton = GCD::Curve_skeleton<Mesh, Kernel::Point_3>;
  Decomposed_with_map result = decompose_for_application(arguments, common);
  Skeleton skeleton;
  try {
    CGAL::extract_curve_skeleton(result.decomposed.mesh, result.part, result.decomposed.parts, skeleton);
  } catch (const GCD::Invalid_input& error) {
    throw Tool_error(exit_bad_input, arguments.input + ": " + error.what());
  }
  std::ostringstream out;
  out.precision(17);
  const auto branches = GCD::skeleton_branches(skeleton);
  for (const auto& branch : branches) {
    out << branch.size();
    for (auto v : branch) out << " " << skeleton[v].point;
    out << "\n";
  }
  const std::string output = arguments.output.empty() ? "skeleton.polylines.txt" : arguments.output;
  write_file_atomically(output, out.str());
  std::size_t junctions = 0;
  for (auto v : CGAL::make_range(vertices(skeleton))) junctions += degree(v, skeleton) >= 3 ? 1 : 0;
  if (common.json) {
    std::cout << nlohmann::json{{"input", arguments.input},
                                {"parts", result.decomposed.parts.size()},
                                {"skeleton_vertices", num_vertices(skeleton)},
                                {"branches", branches.size()},
                                {"junctions", junctions},
                                {"output", output}}
                     .dump()
              << "\n";
  } else if (!common.quiet) {
    std::printf("%s: %zu parts; skeleton: %zu vertices, branches: %zu, junctions: %zu\nwrote %s\n",
                arguments.input.c_str(), result.decomposed.parts.size(), std::size_t(num_vertices(skeleton)),
                branches.size(), junctions, output.c_str());
  }
}

void run_approximation(const Application_arguments& arguments, const Common_options& common)
{
  Decomposed_with_map result = decompose_for_application(arguments, common);
  std::size_t described = 0;
  for (const auto& part : result.decomposed.parts) described += part.is_measured ? 1 : 0;
  const std::size_t profiles = arguments.profiles > 0 ? arguments.profiles : 10 * described;
  const std::size_t control_points = arguments.control_points > 0 ? arguments.control_points : 10 * profiles;
  Mesh approximation;
  GCD::Approximation_counts counts;
  try {
    counts = CGAL::approximate_shape(
        result.decomposed.mesh, result.decomposed.parts, approximation,
        CGAL::parameters::number_of_profiles(profiles).number_of_control_points(control_points));
  } catch (const GCD::Invalid_input& error) {
    throw Tool_error(exit_bad_input, arguments.input + ": " + error.what());
  }
  const std::string output = arguments.output.empty() ? "approximation.off" : arguments.output;
  if (!CGAL::IO::write_polygon_mesh(output, approximation, CGAL::parameters::stream_precision(17)))
    throw Tool_error(exit_cannot_write, "cannot write " + output);
  GCD::Approximation_errors errors;
  const bool measured = num_faces(approximation) > 0;
  if (measured) errors = CGAL::measure_approximation_errors(result.decomposed.mesh, approximation);
  const auto error_json = [&](double value) { return measured ? nlohmann::json(value) : nlohmann::json(nullptr); };
  if (common.json) {
    std::cout << nlohmann::json{{"input", arguments.input},
                                {"cylinders", counts.cylinders},
                                {"profiles", counts.profiles},
                                {"control_points", counts.control_points},
                                {"parts_left_out", counts.parts_left_out},
                                {"hausdorff_percent", error_json(errors.hausdorff)},
                                {"M12_percent", error_json(errors.mean_original_to_approximation)},
                                {"M21_percent", error_json(errors.mean_approximation_to_original)},
                                {"output", output}}
                     .dump()
              << "\n";
  } else if (!common.quiet) {
    std::printf("%s: #G %zu, #P %zu, #C %zu (asked %zu and %zu), %zu parts left out\n", arguments.input.c_str(),
                counts.cylinders, counts.profiles, counts.control_points, counts.requested_profiles,
                counts.requested_control_points, counts.parts_left_out);
    if (measured)
      std::printf("H %.3f%%, M12 %.3f%%, M21 %.3f%% of the diagonal\n", errors.hausdorff,
                  errors.mean_original_to_approximation, errors.mean_approximation_to_original);
    std::printf("wrote %s\n", output.c_str());
  }
}

CLI::App* add_application(CLI::App& app, const std::string& name, const std::string& description,
                          const std::shared_ptr<Application_arguments>& arguments, const std::string& output_help)
{
  CLI::App* command = app.add_subcommand(name, description);
  add_mesh_argument(*command, "INPUT", arguments->input);
  command->add_option("-o,--output", arguments->output, output_help);
  add_decomposition_options(*command, arguments->options);
  return command;
}

}  // namespace

void add_skeleton_command(CLI::App& app, Common_options& common)
{
  auto arguments = std::make_shared<Application_arguments>();
  CLI::App* command = add_application(
      app, "skeleton", "the curve skeleton of the decomposition (paper section 6): the parts' axes, joined, smoothed",
      arguments, "CGAL's polylines format, a branch per line (default: skeleton.polylines.txt)");
  command->callback([arguments, &common] { run_skeleton(*arguments, common); });
}

void add_approximate_command(CLI::App& app, Common_options& common)
{
  auto arguments = std::make_shared<Application_arguments>();
  CLI::App* command = add_application(
      app, "approximate",
      "the skeleton+profile approximation of the decomposition under a budget, and its errors H, M12, M21 "
      "(paper section 6, Table 2)",
      arguments, "the approximation, a closed surface per part, in any format CGAL writes (default: "
                 "approximation.off)");
  command->add_option("--profiles", arguments->profiles, "#P, the profile curves of the whole shape (default: 10 per part)");
  command->add_option("--control-points", arguments->control_points,
                      "#C, their control points (default: 10 per profile)");
  command->callback([arguments, &common] { run_approximation(*arguments, common); });
}

}  // namespace gcd_tool
