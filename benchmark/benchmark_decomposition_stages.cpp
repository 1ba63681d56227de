// Each stage of the decomposition on meshes of the Princeton Segmentation Benchmark, the
// whole free function, and CGAL's segmentation_via_sdf_values as the peer, in one run.
//
//   ./build/release/benchmark/benchmark_decomposition_stages [--benchmark_* flags]
//
// The data root is $GCD_PSB_ROOT, by default ../shared/data/psb beside the repository;
// the models are $GCD_PSB_IDS (comma-separated), by default 1,101,181,285. A stage is
// timed alone: the stages before it run with the clock paused, so that each benchmark
// says what one stage costs on one model, at the paper's defaults.

#include "Default_decomposition.h"
#include "Psb_models.h"

#include <CGAL/generalized_cylinder_decomposition.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/mesh_segmentation.h>

#include <benchmark/benchmark.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace {

namespace GCD = CGAL::Generalized_cylinder_decomposition;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Pipeline = Default_decomposition::Decomposition<>;

const Mesh& model(int id) { return Psb_models::model<Mesh>(id); }

enum class Stage { sampling, local_cylinders, merging, building_blocks, candidates, cover };

// Runs the stages before `stage` untimed, then `stage` timed, once per iteration.
template <Stage stage>
void decomposition_stage(benchmark::State& state)
{
  const Mesh& mesh = model(int(state.range(0)));
  std::optional<Pipeline> built;  // destroyed with the clock paused, at the next iteration
  for (auto _ : state) {
    state.PauseTiming();
    built.reset();
    Pipeline& pipeline = built.emplace(mesh);
    const auto timed = [&](Stage s, auto&& run) {
      if (s == stage) state.ResumeTiming();
      run();
      if (s == stage) state.PauseTiming();
    };
    timed(Stage::sampling, [&] { pipeline.sample(); });
    if (stage >= Stage::local_cylinders) timed(Stage::local_cylinders, [&] { pipeline.build_local_cylinders(); });
    if (stage >= Stage::merging) timed(Stage::merging, [&] { pipeline.merge(); });
    if (stage >= Stage::building_blocks) timed(Stage::building_blocks, [&] { pipeline.build_blocks_and_joints(); });
    if (stage >= Stage::candidates) timed(Stage::candidates, [&] { pipeline.build_candidates(); });
    if (stage >= Stage::cover)
      timed(Stage::cover, [&] { benchmark::DoNotOptimize(pipeline.solve(GCD::Exact_cover_solver())); });
    const auto& s = pipeline.statistics();
    state.counters["local_cylinders"] = double(s.local_cylinders);
    state.counters["merges_measured"] = double(s.merges_tried);
    state.counters["non_local_cylinders"] = double(s.non_local_cylinders);
    state.counters["candidates"] = double(s.candidate_cylinders);
    state.ResumeTiming();
  }
  Psb_models::label_with_model(state, int(state.range(0)), mesh);
}

// `threads` 0: as many as TBB gives (all cores); CGAL's SDF segmentation is sequential.
template <int threads>
void whole_decomposition(benchmark::State& state)
{
  const Mesh& mesh = model(int(state.range(0)));
#ifdef CGAL_LINKED_WITH_TBB
  std::optional<tbb::global_control> limit;
  if (threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, threads);
#endif
  for (auto _ : state) {
    std::map<Mesh::Face_index, std::size_t> parts;
    benchmark::DoNotOptimize(CGAL::generalized_cylinder_decomposition(mesh, boost::make_assoc_property_map(parts)));
  }
  Psb_models::label_with_model(state, int(state.range(0)), mesh);
}

void sdf_segmentation(benchmark::State& state)
{
  const Mesh& mesh = model(int(state.range(0)));
  for (auto _ : state) {
    state.PauseTiming();
    Mesh copy = mesh;
    auto segment_map = copy.add_property_map<Mesh::Face_index, std::size_t>("f:segment").first;
    state.ResumeTiming();
    benchmark::DoNotOptimize(CGAL::segmentation_via_sdf_values(copy, segment_map));
  }
  Psb_models::label_with_model(state, int(state.range(0)), mesh);
}

template <class Function>
void add(const char* name, Function function, int id)
{
  benchmark::RegisterBenchmark(name, function)->Arg(id)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
}

void register_benchmarks()
{
  for (int id : Psb_models::model_ids()) {
    add("stage_sampling", decomposition_stage<Stage::sampling>, id);
    add("stage_local_cylinders", decomposition_stage<Stage::local_cylinders>, id);
    add("stage_merging", decomposition_stage<Stage::merging>, id);
    add("stage_building_blocks", decomposition_stage<Stage::building_blocks>, id);
    add("stage_candidates", decomposition_stage<Stage::candidates>, id);
    add("stage_cover", decomposition_stage<Stage::cover>, id);
    add("generalized_cylinder_decomposition", whole_decomposition<0>, id);
    add("generalized_cylinder_decomposition_one_thread", whole_decomposition<1>, id);
    add("cgal_segmentation_via_sdf_values", sdf_segmentation, id);
  }
}

}  // namespace

int main(int argc, char** argv)
{
  register_benchmarks();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
