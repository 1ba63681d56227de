#include "Decomposition_options.h"

#include <CLI/CLI.hpp>

#include <sstream>

namespace gcd_tool {

namespace {

// a number above 0 (or at least 0), with a message that says so
CLI::Validator number_above(double low, bool or_equal)
{
  std::ostringstream bound;
  bound << low;
  const std::string name = std::string(or_equal ? "at least " : "above ") + bound.str();
  return CLI::Validator(
      [low, or_equal, name](std::string& text) {
        double value = 0.;
        if (!CLI::detail::lexical_cast(text, value) || !(or_equal ? value >= low : value > low))
          return "must be a number " + name + ", not " + text;
        return std::string();
      },
      "NUMBER " + name);
}

}  // namespace

void add_decomposition_options(CLI::App& command, Decomposition_options& options)
{
  const CLI::Validator positive = number_above(0., false);
  const CLI::Validator non_negative = number_above(0., true);
  command.add_option("--samples", options.samples, "|Omega|, the surface samples the local cylinders start from")
      ->capture_default_str()
      ->check(number_above(1., true));
  command.add_option("--seed", options.seed, "the seed of the samples")->capture_default_str();
  command.add_option("--tau", options.cylindricity_threshold, "local cylinders at or above this cylindricity are dropped")
      ->capture_default_str()
      ->check(positive);
  command.add_option("-C,--description-length", options.description_length,
                     "C, the cost of an axis with its two end points")
      ->capture_default_str()
      ->check(non_negative);
  command.add_option("--alpha", options.profile_weight, "alpha, the weight of the profile variation")
      ->capture_default_str()
      ->check(non_negative);
  command.add_option("--epsilon", options.tolerance,
                     "epsilon, the distance (share of the diagonal) under which no control point is inserted; "
                     "the sections are cut four epsilon apart")
      ->capture_default_str()
      ->check(positive);
  command.add_flag("--overlapping", options.overlapping_cover,
                   "the overlapping cover (paper section 5.1), solved greedily");
  command.add_flag("!--no-boundary-refinement", options.boundary_refinement,
                   "keep the parts' boundaries as the cover and the cuts at steps and waists leave them (the "
                   "paper's behaviour, with --no-step-splitting and --no-waist-splitting)");
  command.add_flag("!--no-joint-pricing", options.joint_pricing, "candidates take the joints they border for free");
  command.add_flag("!--no-joint-measurement", options.joint_measurement,
                   "a chain through a joint is measured on its pieces' sections alone, none cut across the joint");
  command.add_flag("!--no-joint-parts", options.joint_parts,
                   "no joint is a part of its own: every joint goes to a neighbouring part");
  command.add_flag("!--no-inner-and-outer-walls", options.inner_and_outer_walls,
                   "every cylinder follows the innermost wall around its axis, and a hollow part's outer wall "
                   "has none of its own");
  command.add_flag("!--no-step-splitting", options.step_splitting,
                   "no part is cut where its profile steps (the paper's behaviour)");
  command.add_flag("!--no-waist-splitting", options.waist_splitting,
                   "no part is cut at its waists, where it narrows and widens again (the paper's behaviour)");
  command.add_option("--threads", options.threads, "threads of the parallel stages (0: all the machine has)")
      ->capture_default_str();
}

void add_mesh_argument(CLI::App& command, const std::string& name, std::string& path)
{
  // not CLI::ExistingFile: a missing file is bad input (exit code 1), not bad usage
  command.add_option(name, path, "a mesh or polygon soup: .off, .obj, .ply, .stl or .ts")->required();
}

std::vector<std::string> as_arguments(const Decomposition_options& options)
{
  const auto text = [](double value) {
    std::ostringstream out;
    out.precision(17);
    out << value;
    return out.str();
  };
  std::vector<std::string> arguments = {"--samples", std::to_string(options.samples),
                                        "--seed", std::to_string(options.seed),
                                        "--tau", text(options.cylindricity_threshold),
                                        "-C", text(options.description_length),
                                        "--alpha", text(options.profile_weight),
                                        "--epsilon", text(options.tolerance),
                                        "--threads", std::to_string(options.threads)};
  if (options.overlapping_cover) arguments.push_back("--overlapping");
  if (!options.boundary_refinement) arguments.push_back("--no-boundary-refinement");
  if (!options.joint_pricing) arguments.push_back("--no-joint-pricing");
  if (!options.joint_measurement) arguments.push_back("--no-joint-measurement");
  if (!options.joint_parts) arguments.push_back("--no-joint-parts");
  if (!options.inner_and_outer_walls) arguments.push_back("--no-inner-and-outer-walls");
  if (!options.step_splitting) arguments.push_back("--no-step-splitting");
  if (!options.waist_splitting) arguments.push_back("--no-waist-splitting");
  return arguments;
}

}  // namespace gcd_tool
