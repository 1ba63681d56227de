// Profiles per second, on tubes of 10K and 200K faces whose profiles have the same
// length (64 segments), beside CGAL's Polygon_mesh_slicer on the same planes; and rays
// per second for the first hit that starts a profile around an axis point, beside the
// AABB tree's own first_intersection on the same rays.
//
//   ./build/benchmark/benchmark_profile_slicer

#include "Synthetic_shapes.h"

#include <CGAL/Generalized_cylinder_decomposition/Profile_slicer.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/1_slicing/first_ray_hit.h>

#include <CGAL/Polygon_mesh_slicer.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <vector>

namespace {

namespace GCD = CGAL::Generalized_cylinder_decomposition;
using Synthetic_shapes::Kernel;
using Synthetic_shapes::Mesh;
using Point_3 = Kernel::Point_3;
using Plane_3 = Kernel::Plane_3;

// A tube of radius 0.1 and length 1, 64 vertices around, with rings enough for about
// `faces` faces: the profiles stay the same while the mesh grows.
const Mesh& tube(std::size_t faces)
{
  static std::map<std::size_t, std::unique_ptr<Mesh>> meshes;
  auto& mesh = meshes[faces];
  if (!mesh) {
    Synthetic_shapes::Sweep_options options;
    options.vertices_around = 64;
    options.rings_along = faces / 128 + 1;
    mesh = std::make_unique<Mesh>(Synthetic_shapes::sweep(
        Synthetic_shapes::circle(0.1), Synthetic_shapes::straight_axis(Point_3(0, 0, 0), Point_3(0, 0, 1)),
        options));
  }
  return *mesh;
}

// Planes across the tube at many heights, so that the queries do not repeat one
// another; orthogonal to the axis, so that every profile has the same 128 segments on
// both meshes (a tilted plane would cross more rings of the finer mesh).
std::vector<Plane_3> query_planes()
{
  std::vector<Plane_3> planes;
  for (int i = 0; i < 97; ++i) planes.emplace_back(0., 0., 1., -(0.05 + 0.9 * (i + 0.37) / 97.));
  return planes;
}

// Runs `query(k)`, which cuts a profile for the k-th plane, over and over.
template <class Query>
void run_queries(benchmark::State& state, const Mesh& mesh, std::size_t planes, Query query)
{
  std::size_t i = 0, points = 0;
  for (auto _ : state) {
    const std::size_t profile_points = query(i++ % planes);
    points += profile_points;
    benchmark::DoNotOptimize(profile_points);
  }
  state.counters["faces"] = double(mesh.number_of_faces());
  state.counters["profiles_per_second"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["points_per_profile"] = double(points) / double(state.iterations());
}

void profile_around(benchmark::State& state)
{
  const Mesh& mesh = tube(std::size_t(state.range(0)));
  const GCD::Profile_slicer<Mesh> slicer(mesh);
  const std::vector<Plane_3> planes = query_planes();
  run_queries(state, mesh, planes.size(), [&](std::size_t k) {
    return slicer.profile_around(planes[k], planes[k].projection(Point_3(0, 0, 0.5)))->points.size();
  });
}

void profile_through(benchmark::State& state)
{
  const Mesh& mesh = tube(std::size_t(state.range(0)));
  const GCD::Profile_slicer<Mesh> slicer(mesh);
  const std::vector<Plane_3> planes = query_planes();
  run_queries(state, mesh, planes.size(), [&](std::size_t k) {
    return slicer.profile_through(planes[k], planes[k].projection(Point_3(0.1, 0, 0.5)))->points.size();
  });
}

// The walk alone: the face the start point lies in is known, as it is for a surface
// sample, so the AABB tree is not queried.
void profile_through_known_face(benchmark::State& state)
{
  const Mesh& mesh = tube(std::size_t(state.range(0)));
  const GCD::Profile_slicer<Mesh> slicer(mesh);
  const std::vector<Plane_3> planes = query_planes();
  std::vector<std::pair<Point_3, Mesh::Face_index>> starts;
  for (const Plane_3& plane : planes) {
    const auto profile = slicer.profile_through(plane, plane.projection(Point_3(0.1, 0, 0.5)));
    starts.emplace_back(profile->points[0], profile->faces[0]);
  }
  run_queries(state, mesh, planes.size(), [&](std::size_t k) {
    return slicer.profile_through(planes[k], starts[k].first, starts[k].second)->points.size();
  });
}

// The peer: CGAL's slicer, which finds every polyline of the plane with an AABB tree
// over the edges.
void cgal_polygon_mesh_slicer(benchmark::State& state)
{
  const Mesh& mesh = tube(std::size_t(state.range(0)));
  const CGAL::Polygon_mesh_slicer<Mesh, Kernel> slicer(mesh);
  const std::vector<Plane_3> planes = query_planes();
  run_queries(state, mesh, planes.size(), [&](std::size_t k) {
    std::vector<std::vector<Point_3>> polylines;
    slicer(planes[k], std::back_inserter(polylines));
    return polylines.empty() ? std::size_t(0) : polylines[0].size();
  });
}

// Rays from the axis in the planes of query_planes(), eight per plane as profile_around
// casts them, out to the tube's wall.
std::vector<Kernel::Ray_3> query_rays()
{
  std::vector<Kernel::Ray_3> rays;
  for (const Plane_3& plane : query_planes())
    for (int k = 0; k < 8; ++k) {
      const double angle = 2. * 3.14159265358979323846 * (k + 0.1) / 8.;
      rays.emplace_back(plane.projection(Point_3(0, 0, 0.5)), Kernel::Vector_3(std::cos(angle), std::sin(angle), 0.));
    }
  return rays;
}

// Runs `hit(k)`, which returns whether the k-th ray hits, over and over.
template <class Hit>
void run_rays(benchmark::State& state, const Mesh& mesh, std::size_t rays, Hit hit)
{
  std::size_t i = 0, hits = 0;
  for (auto _ : state) hits += hit(i++ % rays);
  state.counters["faces"] = double(mesh.number_of_faces());
  state.counters["rays_per_second"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["hit_share"] = double(hits) / double(state.iterations());
}

void first_ray_hit(benchmark::State& state)
{
  const Mesh& mesh = tube(std::size_t(state.range(0)));
  const GCD::Profile_slicer<Mesh> slicer(mesh);
  const std::vector<Kernel::Ray_3> rays = query_rays();
  run_rays(state, mesh, rays.size(), [&](std::size_t k) {
    return bool(GCD::internal::first_ray_hit(slicer.aabb_tree(), rays[k], slicer.face_index_map()));
  });
}

// The peer: the AABB tree's first_intersection, whose queue of nodes is a heap made for
// each ray.
void cgal_first_intersection(benchmark::State& state)
{
  const Mesh& mesh = tube(std::size_t(state.range(0)));
  const GCD::Profile_slicer<Mesh> slicer(mesh);
  const std::vector<Kernel::Ray_3> rays = query_rays();
  run_rays(state, mesh, rays.size(),
           [&](std::size_t k) { return bool(slicer.aabb_tree().first_intersection(rays[k])); });
}

BENCHMARK(profile_around)->Arg(10000)->Arg(200000)->Unit(benchmark::kMicrosecond);
BENCHMARK(profile_through)->Arg(10000)->Arg(200000)->Unit(benchmark::kMicrosecond);
BENCHMARK(profile_through_known_face)->Arg(10000)->Arg(200000)->Unit(benchmark::kMicrosecond);
BENCHMARK(cgal_polygon_mesh_slicer)->Arg(10000)->Arg(200000)->Unit(benchmark::kMicrosecond);
BENCHMARK(first_ray_hit)->Arg(10000)->Arg(200000)->Unit(benchmark::kMicrosecond);
BENCHMARK(cgal_first_intersection)->Arg(10000)->Arg(200000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
