// Google Benchmark: the paper's applications beside their CGAL peers, in the same run, on
// Princeton Segmentation Benchmark models (GCD_PSB_IDS, GCD_PSB_ROOT as for the other
// benchmarks). Each mesh is decomposed once, outside the timings; the decomposition's own
// time is what benchmark_decomposition_stages measures.
//
// - the curve skeleton of a decomposition, beside CGAL's mean curvature flow skeleton of
//   the mesh (which needs no decomposition: add the decomposition's time to compare whole
//   runs);
// - the skeleton+profile approximation with 50 profile curves and 500 control points,
//   beside CGAL's variational shape approximation with 100 proxies.

#include "Default_decomposition.h"
#include "Psb_models.h"

#include <CGAL/Generalized_cylinder_decomposition/approximate_shape.h>
#include <CGAL/Generalized_cylinder_decomposition/extract_curve_skeleton.h>
#include <CGAL/generalized_cylinder_decomposition.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_approximation/approximate_triangle_mesh.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>

#include <benchmark/benchmark.h>

#include <array>
#include <iterator>
#include <map>
#include <vector>

namespace GCD = CGAL::Generalized_cylinder_decomposition;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Cylinder = GCD::Generalized_cylinder<Mesh, Kernel>;
using Skeleton = CGAL::Mean_curvature_flow_skeletonization<Mesh>::Skeleton;

namespace {

struct Decomposed
{
  Mesh mesh;
  std::vector<Cylinder> cylinders;
};

const Decomposed& decomposed(int id)
{
  static std::map<int, Decomposed> cache;
  auto it = cache.find(id);
  if (it == cache.end()) {
    Decomposed d{Psb_models::model<Mesh>(id), {}};
    auto part = d.mesh.add_property_map<Mesh::Face_index, std::size_t>("f:part", 0).first;
    CGAL::generalized_cylinder_decomposition(d.mesh, part,
                                             CGAL::parameters::generalized_cylinders(std::back_inserter(d.cylinders)));
    it = cache.emplace(id, std::move(d)).first;
  }
  return it->second;
}

void curve_skeleton_of_decomposition(benchmark::State& state)
{
  const int id = int(state.range(0));
  const Decomposed& d = decomposed(id);
  const auto part = d.mesh.property_map<Mesh::Face_index, std::size_t>("f:part").first;
  for (auto _ : state) {
    Skeleton skeleton;
    CGAL::extract_curve_skeleton(d.mesh, part, d.cylinders, skeleton);
    benchmark::DoNotOptimize(num_vertices(skeleton));
  }
  Psb_models::label_with_model(state, id, d.mesh);
}

void mean_curvature_flow_skeleton(benchmark::State& state)
{
  const int id = int(state.range(0));
  const Mesh& mesh = Psb_models::model<Mesh>(id);
  for (auto _ : state) {
    Skeleton skeleton;
    CGAL::extract_mean_curvature_flow_skeleton(mesh, skeleton);
    benchmark::DoNotOptimize(num_vertices(skeleton));
  }
  Psb_models::label_with_model(state, id, mesh);
}

void skeleton_profile_approximation(benchmark::State& state)
{
  const int id = int(state.range(0));
  const Decomposed& d = decomposed(id);
  for (auto _ : state) {
    Mesh approximation;
    CGAL::approximate_shape(d.mesh, d.cylinders, approximation,
                            CGAL::parameters::number_of_profiles(50).number_of_control_points(500));
    benchmark::DoNotOptimize(num_faces(approximation));
  }
  Psb_models::label_with_model(state, id, d.mesh);
}

void variational_shape_approximation(benchmark::State& state)
{
  const int id = int(state.range(0));
  const Mesh& mesh = Psb_models::model<Mesh>(id);
  for (auto _ : state) {
    std::vector<Kernel::Point_3> anchors;
    std::vector<std::array<std::size_t, 3>> triangles;
    CGAL::Surface_mesh_approximation::approximate_triangle_mesh(
        mesh, CGAL::parameters::seeding_method(CGAL::Surface_mesh_approximation::INCREMENTAL)
                  .max_number_of_proxies(100)
                  .anchors(std::back_inserter(anchors))
                  .triangles(std::back_inserter(triangles)));
    benchmark::DoNotOptimize(triangles.size());
  }
  Psb_models::label_with_model(state, id, mesh);
}

void each_model(benchmark::internal::Benchmark* b)
{
  for (int id : Psb_models::model_ids()) b->Arg(id);
  b->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK(curve_skeleton_of_decomposition)->Apply(each_model);
BENCHMARK(mean_curvature_flow_skeleton)->Apply(each_model);
BENCHMARK(skeleton_profile_approximation)->Apply(each_model);
BENCHMARK(variational_shape_approximation)->Apply(each_model);
BENCHMARK_MAIN();
