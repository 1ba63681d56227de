// gcd view PREFIX [-o FOLDER]: the viewer page for PREFIX.glb and PREFIX.json, written
// beside them. The page opens from the disk (file://) with no server: the model is in a
// classic script of the folder, since a browser fetches no file from a file:// page.

#include "Atomic_file.h"
#include "Commands.h"
#include "Exit_codes.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace gcd_tool {

namespace {

namespace fs = std::filesystem;

struct View_arguments
{
  std::string prefix;
  std::string folder;
};

std::string read_file(const fs::path& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Tool_error(exit_bad_input, "cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Padded with zero bytes to whole groups of three, since the iterators read whole groups;
// the characters that stand for the padding become '='.
std::string base64(std::string bytes)
{
  using namespace boost::archive::iterators;
  using Encoder = base64_from_binary<transform_width<std::string::const_iterator, 6, 8>>;
  const std::size_t padding = (3 - bytes.size() % 3) % 3;
  bytes.append(padding, '\0');
  std::string text(Encoder(bytes.cbegin()), Encoder(bytes.cend()));
  text.replace(text.size() - padding, padding, padding, '=');
  return text;
}

// the built viewer: $GCD_VIEWER_DIR, then the installed share/gcd/viewer beside the
// program, then the source tree's tools/viewer/dist
fs::path viewer_folder()
{
  std::vector<fs::path> candidates;
  if (const char* folder = std::getenv("GCD_VIEWER_DIR")) candidates.emplace_back(folder);
  std::error_code error;
  const fs::path program = fs::read_symlink("/proc/self/exe", error);
  if (!error) candidates.push_back(program.parent_path().parent_path() / "share" / "gcd" / "viewer");
  candidates.emplace_back(GCD_SOURCE_VIEWER_DIR);
  for (const fs::path& folder : candidates)
    if (fs::exists(folder / "index.html") && fs::exists(folder / "viewer.js")) return folder;
  throw Tool_error(exit_internal_error,
                   "the viewer is not built: run scripts/install_viewer.sh (it installs three.js with npm and "
                   "bundles tools/viewer)");
}

void run(const View_arguments& arguments, const Common_options& common)
{
  const std::string glb = read_file(arguments.prefix + ".glb");
  const nlohmann::json decomposition = nlohmann::json::parse(read_file(arguments.prefix + ".json"), nullptr, false);
  if (decomposition.is_discarded()) throw Tool_error(exit_bad_input, arguments.prefix + ".json is not JSON");
  const fs::path folder = arguments.folder.empty() ? fs::path(arguments.prefix + "_viewer") : fs::path(arguments.folder);
  make_folders(folder.string());
  const fs::path viewer = viewer_folder();
  write_file_atomically((folder / "index.html").string(), read_file(viewer / "index.html"));
  write_file_atomically((folder / "viewer.js").string(), read_file(viewer / "viewer.js"));
  const nlohmann::json model = {{"name", fs::path(arguments.prefix).filename().string()},
                                {"glb", base64(glb)},
                                {"decomposition", decomposition}};
  write_file_atomically((folder / "model.js").string(), "window.GCD_MODEL = " + model.dump() + ";\n");
  const std::string page = fs::absolute(folder / "index.html").string();
  if (common.json)
    std::cout << nlohmann::json{{"page", page}}.dump() << "\n";
  else if (!common.quiet)
    std::printf("wrote %s: open file://%s in a browser\n", folder.string().c_str(), page.c_str());
}

}  // namespace

void add_view_command(CLI::App& app, Common_options& common)
{
  auto arguments = std::make_shared<View_arguments>();
  CLI::App* command = app.add_subcommand(
      "view", "write a viewer page for PREFIX.glb and PREFIX.json (from gcd decompose): parts, axes and profiles "
              "toggled, a part's cylindricity under the pointer; it opens from the disk");
  command->add_option("PREFIX", arguments->prefix, "the prefix gcd decompose wrote")->required();
  command->add_option("-o,--output", arguments->folder, "the page's folder (default: PREFIX_viewer)");
  command->callback([arguments, &common] { run(*arguments, common); });
}

}  // namespace gcd_tool
