// Cylindricity evaluations per second: from an axis on a mesh (slicing its dense
// profiles) and from profiles already cut (the measure alone).
//
//   ./build/benchmark/benchmark_cylindricity

#include "Synthetic_shapes.h"

#include <CGAL/Generalized_cylinder_decomposition/Cylindricity_measure.h>
#include <CGAL/Generalized_cylinder_decomposition/Profile_slicer.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

namespace GCD = CGAL::Generalized_cylinder_decomposition;
using Synthetic_shapes::Kernel;
using Synthetic_shapes::Mesh;
using Point_3 = Kernel::Point_3;

struct Case
{
  Synthetic_shapes::Labeled_shape shape;
  std::vector<Point_3> axis;
};

// 0: straight tube, 1: tube bent by 1.5 radians, 2: vase (needs control profiles); each
// with its unit-length axis.
Case make_case(int which)
{
  if (which == 1) {
    std::vector<Point_3> axis;
    const double angle = 1.5, radius = 1. / angle;
    for (int i = 0; i <= 200; ++i) {
      const double theta = angle * i / 200.;
      axis.emplace_back(radius - radius * std::cos(theta), 0, radius * std::sin(theta));
    }
    return {Synthetic_shapes::bent_tube(angle), axis};
  }
  const std::vector<Point_3> straight = {Point_3(0, 0, 0), Point_3(0, 0, 1)};
  if (which == 2) return {Synthetic_shapes::vase(), straight};
  return {Synthetic_shapes::straight_tube(), straight};
}

void measure_on_mesh(benchmark::State& state)
{
  const Case test = make_case(int(state.range(0)));
  const GCD::Profile_slicer<Mesh> slicer(test.shape.mesh);
  const GCD::Cylindricity_measure<Kernel> measure;
  std::size_t sections = 0;
  for (auto _ : state) {
    const auto evaluation = measure(slicer, test.axis, 1.);
    sections += evaluation.sections.size();
    benchmark::DoNotOptimize(evaluation.cylindricity);
  }
  state.SetLabel(test.shape.name);
  state.counters["evaluations_per_second"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["profiles_per_evaluation"] = double(sections) / double(state.iterations());
}

void measure_from_profiles(benchmark::State& state)
{
  const Case test = make_case(int(state.range(0)));
  const GCD::Profile_slicer<Mesh> slicer(test.shape.mesh);
  const GCD::Cylindricity_measure<Kernel> measure;
  const auto sections = measure(slicer, test.axis, 1.).sections;
  for (auto _ : state) benchmark::DoNotOptimize(measure(sections).cylindricity);
  state.SetLabel(test.shape.name);
  state.counters["evaluations_per_second"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["profiles_per_evaluation"] = double(sections.size());
}

BENCHMARK(measure_on_mesh)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(measure_from_profiles)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
