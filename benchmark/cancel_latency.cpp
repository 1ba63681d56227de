// How soon a run stops once its callback returns false, in each stage, and how often the
// callback is called (not a Google Benchmark: one run per stage, on one mesh).
//
//   cancel_latency MESH
//
// First a whole run records every call of the callback (its time and fraction); then, for
// each stage, a run whose callback returns false at its first call past the middle of the
// stage (the median fraction the whole run reported inside it), timed from that return
// to the function's return. Prints the longest times between two calls of the whole run
// (and the fractions they were between) and one line per stage.

#include "Default_decomposition.h"
#include <CGAL/generalized_cylinder_decomposition.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace GCD = CGAL::Generalized_cylinder_decomposition;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Clock = std::chrono::steady_clock;

namespace {

struct Stage_range
{
  const char* name;
  double from, to;  // the fractions of the run the stage reports (see Decomposition.h)
};

constexpr Stage_range stages[] = {{"sampling", 0., 0.02},       {"local cylinders", 0.02, 0.45},
                                  {"merging", 0.45, 0.85},      {"blocks and joints", 0.85, 0.88},
                                  {"candidates", 0.88, 0.92},   {"cover", 0.92, 0.96},
                                  {"boundary refinement", 0.96, 0.99}};

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

std::size_t decompose(const Mesh& mesh, const std::function<bool(double)>& callback, GCD::Decomposition_statistics& s)
{
  auto part = mesh.property_map<Mesh::Face_index, std::size_t>("f:part").first;
  return CGAL::generalized_cylinder_decomposition(mesh, part, CGAL::parameters::statistics(&s).callback(callback));
}

}  // namespace

int main(int argc, char** argv)
{
  if (argc < 2) {
    std::fprintf(stderr, "usage: cancel_latency MESH\n");
    return 2;
  }
  Mesh mesh;
  if (!CGAL::IO::read_polygon_mesh(argv[1], mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::fprintf(stderr, "cannot read a triangle mesh from %s\n", argv[1]);
    return 1;
  }
  mesh.add_property_map<Mesh::Face_index, std::size_t>("f:part", 0);
  GCD::Decomposition_statistics statistics;

  std::vector<Clock::time_point> call_times;
  std::vector<double> fractions;
  const Clock::time_point start = Clock::now();
  decompose(mesh, [&](double fraction) {
    call_times.push_back(Clock::now());
    fractions.push_back(fraction);
    return true;
  }, statistics);
  std::printf("%s: whole run %.2f s, %zu calls, the first after %.3f s\n", argv[1], seconds(start, Clock::now()),
              call_times.size(), call_times.empty() ? 0. : seconds(start, call_times.front()));
  std::vector<std::size_t> gaps;
  for (std::size_t i = 1; i < call_times.size(); ++i) gaps.push_back(i);
  std::sort(gaps.begin(), gaps.end(), [&](std::size_t a, std::size_t b) {
    return seconds(call_times[a - 1], call_times[a]) > seconds(call_times[b - 1], call_times[b]);
  });
  for (std::size_t k = 0; k < std::min<std::size_t>(3, gaps.size()); ++k)
    std::printf("  between two calls: %.3f s, from fraction %.4f to %.4f\n",
                seconds(call_times[gaps[k] - 1], call_times[gaps[k]]), fractions[gaps[k] - 1], fractions[gaps[k]]);

  double worst = 0.;
  for (const Stage_range& stage : stages) {
    std::vector<double> inside;
    for (double f : fractions)
      if (f > stage.from && f < stage.to) inside.push_back(f);
    const double middle = inside.empty() ? stage.from : inside[inside.size() / 2];
    Clock::time_point stopped_at;
    double stopped_fraction = -1.;
    const std::size_t parts = decompose(
        mesh,
        [&](double fraction) {
          if (fraction < middle || fraction <= stage.from) return true;
          stopped_fraction = fraction;
          stopped_at = Clock::now();
          return false;
        },
        statistics);
    const double latency = seconds(stopped_at, Clock::now());
    worst = std::max(worst, latency);
    std::printf("stop in %-20s at fraction %.3f: returned %zu parts, cancelled %s, %.4f s after the callback\n",
                stage.name, stopped_fraction, parts, statistics.cancelled ? "yes" : "no", latency);
  }
  std::printf("longest time from the callback's false to the return: %.4f s\n", worst);
  return 0;
}
