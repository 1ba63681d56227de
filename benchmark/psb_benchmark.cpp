// The data-set runner of the Princeton Segmentation Benchmark.
//
//   psb_benchmark --data ROOT --out DIR [--ids 1,2,...] [--methods gcd,sdf,mcf]
//                 [--samples N] [--boundary-refinement on|off] [--joint-pricing on|off]
//                 [--joint-measurement on|off] [--joint-parts on|off] [--step-splitting on|off]
//                 [--waist-splitting on|off] [--inner-and-outer-walls on|off]
//
// (`psb_benchmark --segment METHOD OFF SEG SAMPLES REFINEMENT PRICING MEASUREMENT PARTS
// STEPS WAISTS WALLS` is what each child process runs.) `--samples`, `--boundary-refinement`,
// `--joint-pricing`, `--joint-measurement`, `--joint-parts`, `--step-splitting`,
// `--waist-splitting` and `--inner-and-outer-walls` set the decomposition's named
// parameters `number_of_samples`, `boundary_refinement`, `joint_pricing`,
// `joint_measurement`, `joint_parts`, `step_splitting`, `waist_splitting` and
// `inner_and_outer_walls` (for trade-offs and ablations); by default, the package's
// defaults.
// ROOT is laid out as ../shared/data/psb: off/<id>.off and seg/<id>/<id>_<k>.seg. Each
// model is segmented by each method in a fresh process (so that its peak memory is its
// own, its result does not depend on what ran before it, and a crash or hang of one
// model does not stop the run; 900 s each at most):
// - gcd: CGAL::generalized_cylinder_decomposition() at the package's defaults;
// - sdf: CGAL's segmentation_via_sdf_values (shape diameter function), its defaults;
// - mcf: a skeleton-driven segmentation: a segment per branch and per junction of CGAL's
//   mean curvature flow skeleton (see skeleton_branch_segmentation). On the 38 models of
//   the first two ids of each category, it scored 1 - Rand index 0.287 where valuing each
//   face by its distance to the skeleton and clustering that with
//   segmentation_from_sdf_values, as CGAL's skeleton example does, scored 0.540.
// Writes DIR/<method>/<id>.seg (line i: the segment of face i), DIR/per_model.csv with
// the benchmark's metrics against each model's human segmentations (their mean), time
// and peak memory, DIR/per_category.csv and DIR/overall.csv (means).

#include "Child_process.h"
#include "Default_decomposition.h"
#include "metrics/Indexed_mesh_of.h"
#include "metrics/Segmentation_metrics.h"

#include <CGAL/generalized_cylinder_decomposition.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/mesh_segmentation.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
namespace SM = Segmentation_metrics;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using face_descriptor = Mesh::Face_index;

namespace {

// The decomposition's named parameters a run may set; 0 samples is the package's default.
struct Gcd_settings
{
  std::size_t samples = 0;
  bool boundary_refinement = true;
  bool joint_pricing = true;
  bool joint_measurement = true;
  bool joint_parts = true;
  bool step_splitting = true;
  bool waist_splitting = true;
  bool inner_and_outer_walls = true;
};

bool on_or_off(const std::string& value)
{
  if (value != "on" && value != "off") throw std::invalid_argument("expected on or off, not " + value);
  return value == "on";
}

struct Options
{
  fs::path data, out;
  std::vector<std::size_t> ids;
  std::vector<std::string> methods{"gcd", "sdf", "mcf"};
  Gcd_settings gcd;
};

std::vector<std::string> split(const std::string& text)
{
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');)
    if (!part.empty()) parts.push_back(part);
  return parts;
}

Options parse(int argc, char** argv)
{
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--data") o.data = value;
    else if (key == "--out") o.out = value;
    else if (key == "--ids") for (const auto& id : split(value)) o.ids.push_back(std::stoul(id));
    else if (key == "--methods") o.methods = split(value);
    else if (key == "--samples") o.gcd.samples = std::stoul(value);
    else if (key == "--boundary-refinement") o.gcd.boundary_refinement = on_or_off(value);
    else if (key == "--joint-pricing") o.gcd.joint_pricing = on_or_off(value);
    else if (key == "--joint-measurement") o.gcd.joint_measurement = on_or_off(value);
    else if (key == "--joint-parts") o.gcd.joint_parts = on_or_off(value);
    else if (key == "--step-splitting") o.gcd.step_splitting = on_or_off(value);
    else if (key == "--waist-splitting") o.gcd.waist_splitting = on_or_off(value);
    else if (key == "--inner-and-outer-walls") o.gcd.inner_and_outer_walls = on_or_off(value);
    else throw std::invalid_argument("unknown option " + key);
  }
  if (o.data.empty() || o.out.empty())
    throw std::invalid_argument("usage: psb_benchmark --data ROOT --out DIR [--ids 1,2,...] [--methods gcd,sdf,mcf] "
                                "[--samples N] [--boundary-refinement on|off] [--joint-pricing on|off] "
                                "[--joint-measurement on|off] [--joint-parts on|off] [--step-splitting on|off] "
                                "[--waist-splitting on|off] [--inner-and-outer-walls on|off]");
  for (const auto& m : o.methods)
    if (m != "gcd" && m != "sdf" && m != "mcf") throw std::invalid_argument("unknown method " + m);
  if (o.ids.empty())
    for (const auto& entry : fs::directory_iterator(o.data / "off"))
      if (entry.path().extension() == ".off") o.ids.push_back(std::stoul(entry.path().stem().string()));
  std::sort(o.ids.begin(), o.ids.end());
  return o;
}

// The benchmark's categories: twenty consecutive ids each.
std::string category(std::size_t id)
{
  static const char* names[] = {"Human", "Cup",     "Glasses", "Airplane", "Ant",       "Chair", "Octopus",
                                "Table", "Teddy",   "Hand",    "Plier",    "Fish",      "Bird",  "Spring",
                                "Armadillo", "Bust", "Mech",   "Bearing",  "Vase",      "Fourleg"};
  const std::size_t k = (id - 1) / 20;
  return k < 20 ? names[k] : "Other";
}

SM::Labels read_labels(const fs::path& path)
{
  SM::Labels labels;
  std::ifstream in(path);
  for (std::size_t l; in >> l;) labels.push_back(l);
  return labels;
}

// A segment per branch of the mean curvature flow skeleton: the skeleton's vertices of
// degree three or more are its junctions, each connected set of junctions is one segment
// and each connected set of the other vertices (a branch) is another; a mesh vertex takes
// the segment of the skeleton vertex it contracted to, and a face the segment most of its
// vertices have (the first vertex's on a three-way tie).
template <class SegmentMap>
void skeleton_branch_segmentation(const Mesh& mesh, SegmentMap map)
{
  using Skeletonization = CGAL::Mean_curvature_flow_skeletonization<Mesh>;
  using Skeleton = Skeletonization::Skeleton;
  Skeleton skeleton;
  CGAL::extract_mean_curvature_flow_skeleton(mesh, skeleton);
  const std::size_t n = num_vertices(skeleton);
  const auto is_junction = [&](std::size_t v) { return out_degree(v, skeleton) >= 3; };
  std::vector<std::size_t> segment(n, std::size_t(-1));
  std::size_t segments = 0;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (segment[seed] != std::size_t(-1)) continue;
    std::vector<std::size_t> stack{seed};
    segment[seed] = segments;
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      for (auto e : boost::make_iterator_range(out_edges(v, skeleton))) {
        const std::size_t w = target(e, skeleton);
        if (segment[w] == std::size_t(-1) && is_junction(w) == is_junction(seed)) {
          segment[w] = segments;
          stack.push_back(w);
        }
      }
    }
    ++segments;
  }
  std::vector<std::size_t> vertex_segment(num_vertices(mesh), 0);
  for (std::size_t v = 0; v < n; ++v)
    for (auto mv : skeleton[v].vertices) vertex_segment[std::size_t(mv)] = segment[v];
  for (face_descriptor f : faces(mesh)) {
    std::vector<std::size_t> s;
    for (auto v : vertices_around_face(halfedge(f, mesh), mesh)) s.push_back(vertex_segment[std::size_t(v)]);
    map[f] = (s.size() == 3 && s[1] == s[2]) ? s[1] : s[0];
  }
}

// The seconds of the decomposition's stages, in the order of Decomposition_statistics;
// zero for the peers.
using Stage_seconds = std::array<double, 7>;

std::vector<std::size_t> segment(const std::string& method, const Gcd_settings& gcd, Mesh& mesh,
                                 Stage_seconds& stages)
{
  auto map = mesh.add_property_map<face_descriptor, std::size_t>("f:segment", 0).first;
  if (method == "gcd") {
    CGAL::Generalized_cylinder_decomposition::Decomposition_statistics statistics;
    const auto np = CGAL::parameters::statistics(&statistics)
                        .boundary_refinement(gcd.boundary_refinement)
                        .joint_pricing(gcd.joint_pricing)
                        .joint_measurement(gcd.joint_measurement)
                        .joint_parts(gcd.joint_parts)
                        .step_splitting(gcd.step_splitting)
                        .waist_splitting(gcd.waist_splitting)
                        .inner_and_outer_walls(gcd.inner_and_outer_walls);
    if (gcd.samples == 0) CGAL::generalized_cylinder_decomposition(mesh, map, np);
    else CGAL::generalized_cylinder_decomposition(mesh, map, np.number_of_samples(gcd.samples));
    stages = {statistics.sampling_seconds,       statistics.local_cylinder_seconds, statistics.merging_seconds,
              statistics.building_block_seconds, statistics.candidate_seconds,      statistics.cover_seconds,
              statistics.boundary_seconds};
  } else if (method == "sdf") {
    CGAL::segmentation_via_sdf_values(mesh, map);
  } else {
    skeleton_branch_segmentation(mesh, map);
  }
  std::vector<std::size_t> labels;
  for (face_descriptor f : faces(mesh)) labels.push_back(map[f]);
  return labels;
}

struct Run
{
  bool ok = false;
  double seconds = 0.;
  double peak_mib = 0.;
  Stage_seconds stages{};
};

// What a child process runs (`psb_benchmark --segment METHOD OFF SEG`): reads the mesh,
// segments it, writes the labels to SEG and its seconds (then those of its stages) to
// SEG + ".time". Nothing the heap holds before the segmentation depends on the paths
// (they stay in argv, and the OFF reader is given a stream): CGAL's mean curvature flow
// skeleton gives other skeletons of a model when only the allocations before it differ
// (model 1's labels changed with the length of the output folder's name).
int segment_in_this_process(const char* method, const char* off, const char* seg, const Gcd_settings& gcd)
{
  Mesh mesh;
  std::ifstream in(off);
  if (!CGAL::IO::read_OFF(in, mesh)) return 1;
  in.close();
  const auto start = std::chrono::steady_clock::now();
  Stage_seconds stages{};
  const std::vector<std::size_t> labels = segment(method, gcd, mesh, stages);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ofstream out(seg);
  for (std::size_t l : labels) out << l << "\n";
  out.close();
  std::ofstream time(std::string(seg) + ".time");
  time << seconds << "\n";
  for (double stage : stages) time << stage << "\n";
  time.close();
  return out && time ? 0 : 1;
}

// Segments in a fresh process (this program again, in its `--segment` mode), so that no
// method inherits the runner's heap (in a forked child, the MCF peer's labels of a model
// changed with the models read and scored before it). The parent takes the child's peak
// resident memory from wait4.
Run run_in_child(const std::string& method, const Gcd_settings& gcd, const fs::path& off, const fs::path& seg)
{
  const std::string samples = std::to_string(gcd.samples), refinement = gcd.boundary_refinement ? "on" : "off",
                    pricing = gcd.joint_pricing ? "on" : "off", measurement = gcd.joint_measurement ? "on" : "off",
                    parts = gcd.joint_parts ? "on" : "off", steps = gcd.step_splitting ? "on" : "off",
                    waists = gcd.waist_splitting ? "on" : "off", walls = gcd.inner_and_outer_walls ? "on" : "off";
  const Child_process::Result child = Child_process::run_this_program(
      "psb_benchmark",
      {"--segment", method, off.string(), seg.string(), samples, refinement, pricing, measurement, parts, steps,
       waists, walls},
      900);
  Run run;
  run.ok = child.ok;
  run.peak_mib = child.peak_mib;
  std::ifstream time(seg.string() + ".time");
  time >> run.seconds;
  for (double& stage : run.stages) time >> stage;
  time.close();
  fs::remove(seg.string() + ".time");
  return run;
}

using Scores = SM::Scores;

// One line of per_model.csv: a model segmented by a method, and its scores.
struct Model_result
{
  std::string method;
  std::size_t id = 0;
  std::size_t faces = 0, parts = 0;
  bool scored = false;
  Run run;
  double human_parts = 0.;
  Scores scores;
};

// The columns of per_model.csv, each with how its value is written: the header and the
// lines are made from this one table.
struct Column
{
  const char* name;
  std::function<std::string(const Model_result&)> value;
};

template <class... Values>
std::string formatted(const char* format, Values... values)
{
  char text[128];
  std::snprintf(text, sizeof text, format, values...);
  return text;
}

const std::vector<Column>& per_model_columns()
{
  using R = const Model_result&;
  static const std::vector<Column> columns = {
      {"method", [](R r) { return r.method; }},
      {"id", [](R r) { return std::to_string(r.id); }},
      {"category", [](R r) { return category(r.id); }},
      {"faces", [](R r) { return std::to_string(r.faces); }},
      {"parts", [](R r) { return std::to_string(r.parts); }},
      {"status", [](R r) { return std::string(r.scored ? "ok" : "failed"); }},
      {"seconds", [](R r) { return formatted("%.3f", r.run.seconds); }},
      {"peak_mib", [](R r) { return formatted("%.1f", r.run.peak_mib); }},
      {"humans", [](R r) { return std::to_string(r.scores.humans); }},
      {"human_parts", [](R r) { return formatted("%.2f", r.human_parts); }},
      {"rand_index_error", [](R r) { return formatted("%.5f", r.scores.rand_index_error); }},
      {"hamming", [](R r) { return formatted("%.5f", r.scores.hamming); }},
      {"missing_rate", [](R r) { return formatted("%.5f", r.scores.missing); }},
      {"false_alarm_rate", [](R r) { return formatted("%.5f", r.scores.false_alarm); }},
      {"gce", [](R r) { return formatted("%.5f", r.scores.gce); }},
      {"lce", [](R r) { return formatted("%.5f", r.scores.lce); }},
      {"cut_discrepancy", [](R r) { return formatted("%.5f", r.scores.cut); }},
      {"sampling_seconds", [](R r) { return formatted("%.3f", r.run.stages[0]); }},
      {"local_cylinder_seconds", [](R r) { return formatted("%.3f", r.run.stages[1]); }},
      {"merging_seconds", [](R r) { return formatted("%.3f", r.run.stages[2]); }},
      {"building_block_seconds", [](R r) { return formatted("%.3f", r.run.stages[3]); }},
      {"candidate_seconds", [](R r) { return formatted("%.3f", r.run.stages[4]); }},
      {"cover_seconds", [](R r) { return formatted("%.3f", r.run.stages[5]); }},
      {"boundary_seconds", [](R r) { return formatted("%.3f", r.run.stages[6]); }},
  };
  return columns;
}

template <class Field>
std::string csv_line(const Field& field)
{
  std::string line;
  for (const Column& column : per_model_columns()) line += (line.empty() ? "" : ",") + field(column);
  return line + "\n";
}

// A model's human segmentations, and the mean number of their parts.
std::vector<SM::Labels> read_humans(const fs::path& seg_dir, double& human_parts)
{
  std::vector<SM::Labels> humans;
  human_parts = 0.;
  if (fs::exists(seg_dir))
    for (const auto& entry : fs::directory_iterator(seg_dir)) {
      humans.push_back(read_labels(entry.path()));
      human_parts += double(std::set<std::size_t>(humans.back().begin(), humans.back().end()).size());
    }
  if (!humans.empty()) human_parts /= double(humans.size());
  return humans;
}

// The means of the scores over a group of models (a category, or all).
struct Sums
{
  double ri = 0, hd = 0, gce = 0, lce = 0, cd = 0, seconds = 0;
  std::size_t n = 0, cd_n = 0;

  void add(const Scores& s, double run_seconds)
  {
    ri += s.rand_index_error;
    hd += s.hamming;
    gce += s.gce;
    lce += s.lce;
    seconds += run_seconds;
    ++n;
    if (!std::isnan(s.cut)) {
      cd += s.cut;
      ++cd_n;
    }
  }
};

using Sums_by_group = std::map<std::pair<std::string, std::string>, Sums>;  // (method, category or "all")

// Segments the model `id` by every method, writes its lines of per_model.csv and adds
// its scores to `sums`.
void run_model(const Options& options, std::size_t id, std::ofstream& per_model, Sums_by_group& sums)
{
  Mesh mesh;
  const fs::path off = options.data / "off" / (std::to_string(id) + ".off");
  if (!CGAL::IO::read_polygon_mesh(off.string(), mesh)) {
    std::cerr << "cannot read " << off << "\n";
    return;
  }
  Model_result result;
  result.id = id;
  result.faces = num_faces(mesh);
  const std::vector<SM::Labels> humans = read_humans(options.data / "seg" / std::to_string(id), result.human_parts);
  const SM::Indexed_mesh indexed_mesh = SM::indexed_mesh_of(mesh);
  const std::vector<double> area = SM::face_areas_of(mesh);
  for (const std::string& method : options.methods) {
    fs::create_directories(options.out / method);
    const fs::path seg = options.out / method / (std::to_string(id) + ".seg");
    result.method = method;
    result.run = run_in_child(method, options.gcd, off, seg);
    const SM::Labels labels = result.run.ok ? read_labels(seg) : SM::Labels();
    result.scored = result.run.ok && labels.size() == result.faces;
    result.scores = result.scored ? SM::mean_scores(indexed_mesh, area, labels, humans) : Scores();
    result.parts = std::set<std::size_t>(labels.begin(), labels.end()).size();
    const std::string line = csv_line([&](const Column& column) { return column.value(result); });
    per_model << line << std::flush;
    std::cout << line << std::flush;
    if (!result.scored) continue;
    for (const std::string& group : {category(id), std::string("all")})
      sums[{method, group}].add(result.scores, result.run.seconds);
  }
}

void write_summaries(const fs::path& out, const Sums_by_group& sums)
{
  std::ofstream per_category(out / "per_category.csv"), overall(out / "overall.csv");
  const char* header = "method,group,models,rand_index_error,hamming,gce,lce,cut_discrepancy,mean_seconds\n";
  per_category << header;
  overall << header;
  for (const auto& [key, sum] : sums) {
    char line[256];
    std::snprintf(line, sizeof line, "%s,%s,%zu,%.5f,%.5f,%.5f,%.5f,%.5f,%.3f\n", key.first.c_str(), key.second.c_str(),
                  sum.n, sum.ri / sum.n, sum.hd / sum.n, sum.gce / sum.n, sum.lce / sum.n,
                  sum.cd_n ? sum.cd / sum.cd_n : std::nan(""), sum.seconds / sum.n);
    (key.second == "all" ? overall : per_category) << line;
  }
}

}  // namespace

int main(int argc, char** argv)
{
  if (argc == 13 && std::string(argv[1]) == "--segment")
    return segment_in_this_process(
        argv[2], argv[3], argv[4],
        Gcd_settings{std::stoul(argv[5]), on_or_off(argv[6]), on_or_off(argv[7]), on_or_off(argv[8]),
                     on_or_off(argv[9]), on_or_off(argv[10]), on_or_off(argv[11]), on_or_off(argv[12])});
  Options options;
  try {
    options = parse(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  fs::create_directories(options.out);
  std::ofstream per_model(options.out / "per_model.csv");
  per_model << csv_line([](const Column& column) { return std::string(column.name); });
  Sums_by_group sums;
  for (std::size_t id : options.ids) run_model(options, id, per_model, sums);
  write_summaries(options.out, sums);
  return 0;
}
