// gcd decompose INPUT [-o PREFIX] [options]

#include "Commands.h"
#include "Decomposition_files.h"
#include "Decomposition_run.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

namespace gcd_tool {

namespace {

struct Decompose_arguments
{
  std::string input;
  std::string prefix;
  Decomposition_options options;
  bool no_ply = false;
  bool no_glb = false;
};

// the input's file name without its folder and extension
std::string default_prefix(const std::string& input)
{
  const std::size_t slash = input.find_last_of('/');
  std::string name = slash == std::string::npos ? input : input.substr(slash + 1);
  const std::size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

void print_text_summary(const Decomposed_mesh& result, const nlohmann::json& outputs)
{
  for (const std::string& change : result.repairs.changes()) std::printf("repaired: %s\n", change.c_str());
  const auto& s = result.statistics;
  std::printf("%s: %zu faces, %zu parts\n", result.input.c_str(), std::size_t(num_faces(result.mesh)),
              result.parts.size());
  std::printf("samples %zu, local GCs %zu, non-local GCs %zu, blocks %zu, joints %zu, candidates %zu\n", s.samples,
              s.local_cylinders, s.non_local_cylinders, s.building_blocks, s.joints, s.candidate_cylinders);
  std::printf("objective %.4f (%s), %.2f s\n", s.objective, s.proven_optimal ? "proven optimal" : "best found",
              s.total_seconds);
  for (const auto& part : result.parts)
    std::printf("part %zu: %zu faces, cylindricity %.4f (Es %.4f, Ev %.4f), joints %.4f\n", part.part,
                part.faces.size(), part.cylindricity, part.straightness, part.profile_variation, part.joint_cost);
  for (const auto& output : outputs) std::printf("wrote %s\n", output.get<std::string>().c_str());
}

void run(const Decompose_arguments& arguments, const Common_options& common)
{
  const std::string prefix = arguments.prefix.empty() ? default_prefix(arguments.input) : arguments.prefix;
  Progress_bar progress(common.quiet);
  const Decomposed_mesh result = decompose_file(arguments.input, arguments.options, progress);
  write_segmentation(result, prefix + ".seg");
  if (!arguments.no_ply) write_colored_ply(result, prefix + ".ply");
  if (!arguments.no_glb) write_gltf_binary(result, prefix + ".glb");
  nlohmann::json document = decomposition_json(result, arguments.options);
  document["outputs"] = {{"segmentation", prefix + ".seg"}};
  if (!arguments.no_ply) document["outputs"]["ply"] = prefix + ".ply";
  if (!arguments.no_glb) document["outputs"]["glb"] = prefix + ".glb";
  document["outputs"]["json"] = prefix + ".json";
  // the JSON file last: `gcd batch` takes its presence for a finished mesh
  write_file_atomically(prefix + ".json", document.dump(1) + "\n");
  if (common.json) {
    nlohmann::json summary = summary_json(result);
    summary["outputs"] = document["outputs"];
    std::cout << summary.dump() << "\n";
  } else if (!common.quiet) {
    print_text_summary(result, document["outputs"]);
  }
}

}  // namespace

void add_decompose_command(CLI::App& app, Common_options& common)
{
  auto arguments = std::make_shared<Decompose_arguments>();
  CLI::App* command = app.add_subcommand(
      "decompose", "decompose a mesh into generalized cylinders: PREFIX.seg (the part of each face), PREFIX.ply "
                   "(coloured by part), PREFIX.json (the parts, their axes and profiles), PREFIX.glb (glTF)");
  add_mesh_argument(*command, "INPUT", arguments->input);
  command->add_option("-o,--output", arguments->prefix, "the prefix of the outputs (default: INPUT's name)");
  command->add_flag("--no-ply", arguments->no_ply, "do not write PREFIX.ply");
  command->add_flag("--no-glb", arguments->no_glb, "do not write PREFIX.glb");
  add_decomposition_options(*command, arguments->options);
  command->callback([arguments, &common] { run(*arguments, common); });
}

}  // namespace gcd_tool
