// The paper's applications on one mesh, beside their peers, one CSV line per run
// (scripts/applications_suite.sh runs it on the Princeton Segmentation Benchmark):
//
//   applications_suite skeleton MESH
//     the curve skeleton of the decomposition beside CGAL's mean curvature flow skeleton:
//     times, vertices, connected components (and the mesh's), branches, and how centred
//     each is (below);
//   applications_suite approximation MESH PROFILES [OUTPUT_PREFIX]
//     the skeleton+profile approximation at the paper's two budgets (I: PROFILES profile
//     curves and 10 control points each; II: half the curves and a fifth of the points)
//     beside CGAL's Variational_shape_approximation at the same cost: a control point is
//     two scalars, an anchor three, so the peer gets at most 2 #C / 3 anchors; and beside
//     the paper's Figure 24 peer: the same approximation with the same budget along the
//     branches of CGAL's mean curvature flow skeleton, each branch a part of the
//     skeleton-driven segmentation (Skeleton_driven_parts.h). Errors H, M12 and M21 in
//     percent of the diagonal. With OUTPUT_PREFIX, the six approximations are written to
//     OUTPUT_PREFIX{ours,vsa,mcf_axes}_{I,II}.off, to be looked at.
//
// How centred a skeleton is: for each skeleton vertex, its distance to the surface over
// the mean distance from it to the mesh vertices it stands for (1 in the middle of a
// round tube, 0 on the surface), averaged over the mesh vertices.

#include "Default_decomposition.h"
#include "Default_mesh_reading.h"
#include "Skeleton_driven_parts.h"
#include <CGAL/Generalized_cylinder_decomposition/Curve_skeleton.h>
#include <CGAL/Generalized_cylinder_decomposition/IO/read_and_repair_mesh.h>
#include <CGAL/Generalized_cylinder_decomposition/approximate_shape.h>
#include <CGAL/Generalized_cylinder_decomposition/extract_curve_skeleton.h>
#include <CGAL/Generalized_cylinder_decomposition/measure_approximation_errors.h>
#include <CGAL/generalized_cylinder_decomposition.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mean_curvature_flow_skeletonization.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_approximation/approximate_triangle_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <boost/graph/connected_components.hpp>

#include <array>
#include <chrono>
#include <cstdio>
#include <exception>
#include <iostream>
#include <iterator>
#include <tuple>
#include <string>
#include <vector>

namespace GCD = CGAL::Generalized_cylinder_decomposition;
namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Cylinder = GCD::Generalized_cylinder<Mesh, Kernel>;
using Mcf = CGAL::Mean_curvature_flow_skeletonization<Mesh>;
using Skeleton = Mcf::Skeleton;  // both skeletons in the same type
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::size_t components_of(const Skeleton& skeleton)
{
  std::vector<std::size_t> component(num_vertices(skeleton));
  return num_vertices(skeleton) == 0 ? 0 : boost::connected_components(skeleton, component.data());
}

double centredness(const Skeleton& skeleton, const Mesh& mesh, const Tree& tree)
{
  double sum = 0.;
  std::size_t weight = 0;
  for (auto v : CGAL::make_range(vertices(skeleton))) {
    const auto& listed = skeleton[v].vertices;
    if (listed.empty()) continue;
    double radius = 0.;
    for (auto w : listed) radius += std::sqrt(CGAL::squared_distance(skeleton[v].point, mesh.point(w)));
    radius /= double(listed.size());
    if (!(radius > 0.)) continue;
    const double to_surface = std::sqrt(tree.squared_distance(skeleton[v].point));
    sum += std::min(1., to_surface / radius) * double(listed.size());
    weight += listed.size();
  }
  return weight ? sum / double(weight) : 0.;
}

struct Decomposed
{
  std::vector<std::size_t> part;  // by face index
  std::vector<Cylinder> cylinders;
  double seconds = 0.;
};

Decomposed decompose(Mesh& mesh)
{
  Decomposed d;
  auto part = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:part", 0).first;
  const auto start = std::chrono::steady_clock::now();
  CGAL::generalized_cylinder_decomposition(mesh, part,
                                           CGAL::parameters::generalized_cylinders(std::back_inserter(d.cylinders)));
  d.seconds = seconds_since(start);
  return d;
}

int run_skeleton(Mesh& mesh, const std::string& name)
{
  std::vector<std::size_t> face_component(num_faces(mesh));
  const std::size_t mesh_components = PMP::connected_components(mesh, CGAL::make_property_map(face_component));
  Decomposed d = decompose(mesh);
  const auto part = mesh.property_map<Mesh::Face_index, std::size_t>("f:part").first;
  Skeleton ours;
  auto start = std::chrono::steady_clock::now();
  CGAL::extract_curve_skeleton(mesh, part, d.cylinders, ours);
  const double ours_seconds = seconds_since(start);
  Tree tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.accelerate_distance_queries();

  Skeleton peer;
  std::string peer_status = "ok";
  start = std::chrono::steady_clock::now();
  try {
    CGAL::extract_mean_curvature_flow_skeleton(mesh, peer);
  } catch (const std::exception& error) {
    peer_status = std::string("threw: ") + error.what();
  }
  const double peer_seconds = seconds_since(start);
  for (char& c : peer_status)
    if (c == ',' || c == '\n') c = ' ';
  std::printf("%s,%zu,%zu,%zu,%.3f,%.4f,%zu,%zu,%zu,%.4f,%.3f,%zu,%zu,%zu,%.4f,%s\n", name.c_str(),
              std::size_t(num_faces(mesh)), mesh_components, d.cylinders.size(), d.seconds, ours_seconds,
              std::size_t(num_vertices(ours)), components_of(ours), GCD::skeleton_branches(ours).size(),
              centredness(ours, mesh, tree), peer_seconds, std::size_t(num_vertices(peer)), components_of(peer),
              num_vertices(peer) ? GCD::skeleton_branches(peer).size() : 0, centredness(peer, mesh, tree),
              peer_status.c_str());
  return 0;
}

// CGAL's variational shape approximation with at most `anchors` anchors: the most proxies
// whose output has no more anchors than that, by bisection on the number of proxies.
struct Peer_approximation
{
  Mesh mesh;
  std::size_t proxies = 0, anchors = 0, triangles = 0;
};

Peer_approximation variational_approximation(const Mesh& mesh, std::size_t anchor_budget)
{
  const auto run = [&](std::size_t proxies, Peer_approximation& result) {
    std::vector<Point> anchors;
    std::vector<std::array<std::size_t, 3>> triangles;
    CGAL::Surface_mesh_approximation::approximate_triangle_mesh(
        mesh, CGAL::parameters::seeding_method(CGAL::Surface_mesh_approximation::INCREMENTAL)
                  .max_number_of_proxies(proxies)
                  .number_of_iterations(20)
                  .anchors(std::back_inserter(anchors))
                  .triangles(std::back_inserter(triangles)));
    result = Peer_approximation{};
    result.proxies = proxies;
    result.anchors = anchors.size();
    result.triangles = triangles.size();
    std::vector<std::vector<std::size_t>> polygons;
    for (const auto& t : triangles) polygons.push_back({t[0], t[1], t[2]});
    PMP::orient_polygon_soup(anchors, polygons);
    PMP::polygon_soup_to_polygon_mesh(anchors, polygons, result.mesh);
  };
  Peer_approximation best, trial;
  std::size_t low = 4, high = std::max<std::size_t>(anchor_budget, 8);
  run(low, best);
  while (low + 1 < high) {
    const std::size_t middle = (low + high) / 2;
    run(middle, trial);
    if (trial.anchors <= anchor_budget && num_faces(trial.mesh) > 0) {
      best = std::move(trial);
      low = middle;
    } else {
      high = middle;
    }
  }
  return best;
}

void print_errors(const GCD::Approximation_errors& e) {
  std::printf(",%.3f,%.3f,%.3f", e.hausdorff, e.mean_original_to_approximation, e.mean_approximation_to_original);
}

// The approximation of `cylinders` with p profile curves and c control points: prints its
// counts and seconds, then its errors; writes it to `output` unless that is empty.
GCD::Approximation_counts print_approximation(const Mesh& mesh, const std::vector<Cylinder>& cylinders, std::size_t p,
                                              std::size_t c, const std::string& output)
{
  Mesh approximation;
  const auto start = std::chrono::steady_clock::now();
  const GCD::Approximation_counts counts = CGAL::approximate_shape(
      mesh, cylinders, approximation, CGAL::parameters::number_of_profiles(p).number_of_control_points(c));
  std::printf(",%zu,%zu,%zu,%zu,%.3f", counts.cylinders, counts.profiles, counts.control_points,
              counts.parts_left_out, seconds_since(start));
  print_errors(CGAL::measure_approximation_errors(mesh, approximation));
  if (!output.empty()) CGAL::IO::write_polygon_mesh(output, approximation);
  return counts;
}

int run_approximation(Mesh& mesh, const std::string& name, std::size_t profiles, const std::string& prefix)
{
  Decomposed d = decompose(mesh);
  Skeleton skeleton;
  auto start = std::chrono::steady_clock::now();
  CGAL::extract_mean_curvature_flow_skeleton(mesh, skeleton);
  const std::vector<Cylinder> skeleton_parts = gcd_benchmark::skeleton_driven_parts<Mesh, Kernel>(mesh, skeleton);
  const double skeleton_seconds = seconds_since(start);
  for (const auto& [label, p, c] : {std::make_tuple("I", profiles, 10 * profiles),
                                     std::make_tuple("II", profiles / 2, 2 * profiles)}) {
    const auto output = [&](const char* method) {
      return prefix.empty() ? std::string() : prefix + method + "_" + label + ".off";
    };
    std::printf("%s,%s", name.c_str(), label);
    const GCD::Approximation_counts counts = print_approximation(mesh, d.cylinders, p, c, output("ours"));
    start = std::chrono::steady_clock::now();
    const Peer_approximation peer = variational_approximation(mesh, 2 * counts.control_points / 3);
    std::printf(",%zu,%zu,%zu,%.3f", peer.proxies, peer.anchors, peer.triangles, seconds_since(start));
    print_errors(CGAL::measure_approximation_errors(mesh, peer.mesh));
    if (!prefix.empty()) CGAL::IO::write_polygon_mesh(output("vsa"), peer.mesh);
    std::printf(",%.3f", skeleton_seconds);
    print_approximation(mesh, skeleton_parts, p, c, output("mcf_axes"));
    std::printf("\n");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv)
{
  const std::string mode = argc > 1 ? argv[1] : "";
  if (argc < 3 || (mode != "skeleton" && mode != "approximation") || (mode == "approximation" && argc < 4)) {
    std::cerr << "usage: applications_suite skeleton MESH | applications_suite approximation MESH PROFILES "
                 "[OUTPUT_PREFIX]\n";
    return 2;
  }
  Mesh mesh;
  GCD::Mesh_repair_report repairs;
  if (!GCD::read_and_repair_mesh(argv[2], mesh, repairs)) {
    std::cerr << argv[2] << ": " << repairs.error << "\n";
    return 1;
  }
  std::string name = argv[2];
  name = name.substr(name.find_last_of('/') + 1);
  try {
    if (mode == "skeleton") return run_skeleton(mesh, name);
    return run_approximation(mesh, name, std::stoul(argv[3]), argc > 4 ? argv[4] : "");
  } catch (const std::exception& error) {
    std::cerr << argv[2] << ": " << error.what() << "\n";
    return 3;
  }
}
