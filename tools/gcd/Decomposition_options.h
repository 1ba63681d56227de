// The named parameters of the free function as command-line options, shared by the
// subcommands that decompose and by `gcd batch`, which hands them to its children.

#ifndef GCD_TOOL_DECOMPOSITION_OPTIONS_H
#define GCD_TOOL_DECOMPOSITION_OPTIONS_H

#include <cstddef>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace gcd_tool {

// The named parameters of CGAL::generalized_cylinder_decomposition(), with its defaults.
struct Decomposition_options
{
  std::size_t samples = 500;
  unsigned int seed = 1;
  double cylindricity_threshold = 0.15;
  double description_length = 0.1;
  double profile_weight = 1.;
  double tolerance = 0.005;
  bool overlapping_cover = false;
  bool boundary_refinement = true;
  bool joint_pricing = true;
  bool joint_measurement = true;
  bool joint_parts = true;
  bool inner_and_outer_walls = true;
  bool step_splitting = true;
  bool waist_splitting = true;
  unsigned int threads = 0;  // 0: as many as TBB takes
};

// adds --samples, --seed, --tau, -C, --alpha, --epsilon, --overlapping,
// --no-boundary-refinement, --no-joint-pricing, --no-joint-measurement, --no-joint-parts,
// --no-step-splitting, --no-waist-splitting and --threads to `command`
void add_decomposition_options(CLI::App& command, Decomposition_options& options);

// adds the positional argument NAME, a mesh file, to `command`
void add_mesh_argument(CLI::App& command, const std::string& name, std::string& path);

// the same options as command-line arguments, for `gcd batch`'s children
std::vector<std::string> as_arguments(const Decomposition_options& options);

}  // namespace gcd_tool

#endif  // GCD_TOOL_DECOMPOSITION_OPTIONS_H
