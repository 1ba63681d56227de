// gcd: the generalized cylinder decomposition from the command line.
//
//   gcd decompose INPUT [-o PREFIX] [options]    the parts: PREFIX.seg, .ply, .json, .glb
//   gcd skeleton INPUT [-o OUTPUT]               the curve skeleton, CGAL's polylines format
//   gcd approximate INPUT [-o OUTPUT]            the skeleton+profile approximation and its errors
//   gcd measure MESH AXIS [-o OUTPUT]            the cylindricity of a mesh about an axis
//   gcd batch DIR -o OUT [--jobs N]              every mesh of a folder, resumable, with a manifest
//   gcd view PREFIX                              a viewer page for PREFIX.glb and PREFIX.json
//
// `gcd SUBCOMMAND --help` lists the options. Exit codes: see --help.

#include "Commands.h"
#include "Exit_codes.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <iostream>

int main(int argc, char** argv)
{
  using namespace gcd_tool;
  CLI::App app("gcd: generalized cylinder decomposition of triangle meshes (Zhou et al., SIGGRAPH Asia 2015)", "gcd");
  app.footer(
      "Exit codes: 0 done; 1 bad input (a file cannot be read, or the library refuses the mesh or a\n"
      "parameter); 2 usage; 3 an output cannot be written; 4 internal error; 5 interrupted\n"
      "(SIGINT or SIGTERM); 6 gcd batch: some meshes failed (the manifest says why).");
  app.require_subcommand(1);
  app.fallthrough();  // --quiet and --json may come after the subcommand too
  Common_options common;
  app.add_flag("-q,--quiet", common.quiet, "no progress bar and no text summary")->configurable(false);
  app.add_flag("--json", common.json, "a machine-readable summary on stdout")->configurable(false);
  add_decompose_command(app, common);
  add_skeleton_command(app, common);
  add_approximate_command(app, common);
  add_measure_command(app, common);
  add_batch_command(app, common);
  add_view_command(app, common);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::ParseError& error) {
    app.exit(error);
    return exit_usage;
  } catch (const Tool_error& error) {
    std::cerr << "gcd: " << error.what() << "\n";
    return error.code();
  } catch (const std::exception& error) {
    std::cerr << "gcd: internal error: " << error.what() << "\n";
    return exit_internal_error;
  }
  return exit_ok;
}
