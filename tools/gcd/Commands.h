// The subcommands of `gcd`, each adding itself to the application; each runs from its
// callback and throws Tool_error for what the user can act on.

#ifndef GCD_TOOL_COMMANDS_H
#define GCD_TOOL_COMMANDS_H

namespace CLI {
class App;
}

namespace gcd_tool {

// flags every subcommand has
struct Common_options
{
  bool quiet = false;  // no progress bar and no text summary
  bool json = false;   // a machine-readable summary on stdout instead of the text one
};

void add_decompose_command(CLI::App& app, Common_options& common);
void add_skeleton_command(CLI::App& app, Common_options& common);
void add_approximate_command(CLI::App& app, Common_options& common);
void add_measure_command(CLI::App& app, Common_options& common);
void add_batch_command(CLI::App& app, Common_options& common);
void add_view_command(CLI::App& app, Common_options& common);

}  // namespace gcd_tool

#endif  // GCD_TOOL_COMMANDS_H
