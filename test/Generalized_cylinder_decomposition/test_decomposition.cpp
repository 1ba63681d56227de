// The decomposition on the synthetic shapes against their ground truth, the exact cover
// against the greedy merging baseline, and the free function's contract: every face a
// part, ids 0..n-1, determinism, both mesh types, the hooks, bad input.

#include "Default_decomposition.h"
#include "Synthetic_shapes.h"
#include "../../benchmark/metrics/Segmentation_metrics.h"

#include <CGAL/generalized_cylinder_decomposition.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/5_merging/greedy_growth.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/5_merging/lazy_merging.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/9_labels/boundary_refinement.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/generators.h>

#include <gtest/gtest.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <vector>

// Every allocation of this thread through operator new is counted, so that a test can
// tell that a piece of code allocates nothing (the library's containers allocate through
// std::allocator, hence operator new). Every form the program may call is replaced, so
// that what one form allocates the matching form frees (the sanitizers check it).
namespace {
thread_local std::size_t allocations_of_this_thread = 0;

void* counted_malloc(std::size_t size) noexcept
{
  ++allocations_of_this_thread;
  return std::malloc(size == 0 ? 1 : size);
}

void* counted_allocation(std::size_t size)
{
  if (void* p = counted_malloc(size)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) { return counted_allocation(size); }
void* operator new[](std::size_t size) { return counted_allocation(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return counted_malloc(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return counted_malloc(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace GCD = CGAL::Generalized_cylinder_decomposition;
namespace GI = GCD::internal;
using Synthetic_shapes::Kernel;
using Synthetic_shapes::Mesh;
using face_descriptor = Mesh::Face_index;

namespace {

struct Decomposed
{
  std::size_t parts = 0;
  std::vector<std::size_t> labels;  // by face index
  std::vector<GCD::Generalized_cylinder<Mesh, Kernel>> cylinders;
  GCD::Decomposition_statistics statistics;
};

template <class Parameters>
Decomposed decompose(const Mesh& mesh, const Parameters& np)
{
  Decomposed d;
  std::map<face_descriptor, std::size_t> parts;
  d.parts = CGAL::generalized_cylinder_decomposition(
      mesh, boost::make_assoc_property_map(parts),
      np.generalized_cylinders(std::back_inserter(d.cylinders)).statistics(&d.statistics));
  for (face_descriptor f : faces(mesh)) d.labels.push_back(parts.count(f) ? parts[f] : std::size_t(-1));
  return d;
}

Decomposed decompose(const Mesh& mesh) { return decompose(mesh, CGAL::parameters::overlapping_cover(false)); }

std::vector<std::size_t> ground_truth(const Synthetic_shapes::Labeled_shape& shape)
{
  std::vector<std::size_t> labels;
  for (face_descriptor f : faces(shape.mesh)) labels.push_back(shape.part_of(f));
  return labels;
}

// 1 - Rand index of `d` against the ground truth of `shape`
double error_against_truth(const Decomposed& d, const Synthetic_shapes::Labeled_shape& shape)
{
  return Segmentation_metrics::rand_index_error(d.labels, ground_truth(shape));
}

// Under the sanitizers (ten times slower) the suite runs on three of the shapes.
const std::vector<Synthetic_shapes::Labeled_shape>& shapes()
{
  static const std::vector<Synthetic_shapes::Labeled_shape> catalogue = [] {
    std::vector<Synthetic_shapes::Labeled_shape> all = Synthetic_shapes::catalogue();
#ifdef GCD_REDUCED_SUITE
    std::vector<Synthetic_shapes::Labeled_shape> some;
    for (auto& shape : all)
      if (shape.name == "vase" || shape.name == "t_junction" || shape.name == "y_junction")
        some.push_back(std::move(shape));
    return some;
#else
    return all;
#endif
  }();
  return catalogue;
}

const Synthetic_shapes::Labeled_shape& shape_named(const std::string& name)
{
  for (const auto& shape : shapes())
    if (shape.name == name) return shape;
  throw std::invalid_argument("no synthetic shape " + name);
}

// The shape of the proportions catalogue named `name`, made.
Synthetic_shapes::Labeled_shape proportions_shape_named(const std::string& name)
{
  for (const auto& entry : Synthetic_shapes::proportions_catalogue_entries())
    if (entry.name == name) return entry.make();
  throw std::invalid_argument("no synthetic shape " + name);
}

// The free function's contract on one decomposition: every face in exactly one part,
// ids 0 .. n - 1, one cylinder per part listing its faces, measured parts well formed;
// with `costs_add_up`, each part's cylindricity its straightness plus its profile
// variation and the objective the sum of the parts' costs. The proportions catalogue does
// not meet the last two: a joint part is priced as the simplest cylinder while its terms
// are those measured on its sections, and the objective is the cover's cost as solved,
// before the parts are cut at steps and waists, their boundaries moved (which may empty
// one) and a hollow part's inner wall taken into the outer one.
void expect_every_face_in_one_part(const Synthetic_shapes::Labeled_shape& shape, const Decomposed& d,
                                   bool costs_add_up = true)
{
  ASSERT_EQ(d.labels.size(), num_faces(shape.mesh));
  std::set<std::size_t> used(d.labels.begin(), d.labels.end());
  EXPECT_EQ(used.size(), d.parts) << shape.name;
  EXPECT_EQ(*used.rbegin() + 1, d.parts) << shape.name;
  ASSERT_EQ(d.cylinders.size(), d.parts);
  std::size_t faces_in_parts = 0;
  for (std::size_t i = 0; i < d.parts; ++i) {
    EXPECT_EQ(d.cylinders[i].part, i);
    faces_in_parts += d.cylinders[i].faces.size();
    for (face_descriptor f : d.cylinders[i].faces) EXPECT_EQ(d.labels[std::size_t(f)], i);
    if (d.cylinders[i].is_measured) {
      EXPECT_GE(d.cylinders[i].axis.size(), 2u);
      EXPECT_GE(d.cylinders[i].control_sections.size(), 2u);
      EXPECT_EQ(d.cylinders[i].control_sections.size(), d.cylinders[i].control_profiles.size());
      if (costs_add_up) {
        EXPECT_NEAR(d.cylinders[i].cylindricity, d.cylinders[i].straightness + d.cylinders[i].profile_variation,
                    1e-12);
      }
    }
  }
  EXPECT_EQ(faces_in_parts, num_faces(shape.mesh)) << shape.name;
  EXPECT_EQ(d.statistics.parts, d.parts);
  EXPECT_TRUE(d.statistics.proven_optimal) << shape.name;
  if (!costs_add_up) return;
  double cost = 0.;
  for (const auto& cylinder : d.cylinders) {
    EXPECT_GE(cylinder.joint_cost, 0.);
    cost += cylinder.cylindricity + cylinder.joint_cost;
  }
  EXPECT_NEAR(cost, d.statistics.objective, 1e-9) << shape.name;
}

void print_table_header()
{
  std::printf("| shape | faces | expected parts | found | 1 - Rand index | #lc | #nc | blocks | joints | #cc | seconds |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
}

// Decomposes `shape` at the defaults, checks the result's contract and prints its row of
// the synthetic table; returns the decomposition and its 1 - Rand index.
std::pair<Decomposed, double> decompose_into_table(const Synthetic_shapes::Labeled_shape& shape,
                                                  bool costs_add_up = true)
{
  Decomposed d = decompose(shape.mesh);
  expect_every_face_in_one_part(shape, d, costs_add_up);
  const double error = error_against_truth(d, shape);
  const auto& s = d.statistics;
  std::printf("| %s | %zu | %zu | %zu | %.4f | %zu | %zu | %zu | %zu | %zu | %.2f |\n", shape.name.c_str(),
              std::size_t(num_faces(shape.mesh)), shape.expected_parts, d.parts, error, s.local_cylinders,
              s.non_local_cylinders, s.building_blocks, s.joints, s.candidate_cylinders, s.total_seconds);
  return {std::move(d), error};
}

}  // namespace

// The shapes of the proportions catalogue (hollow parts with thick walls, thin parts on
// wide or flat ones, bodies with fins or limbs, several sizes of each); under the
// sanitizers, the one that the cylinders cut lengthwise mended and a paddle.
std::vector<Synthetic_shapes::Labeled_shape> proportions_shapes()
{
  std::vector<Synthetic_shapes::Labeled_shape> made;
  for (const auto& entry : Synthetic_shapes::proportions_catalogue_entries()) {
#ifdef GCD_REDUCED_SUITE
    if (entry.name != "finned_body_015_150" && entry.name != "paddle_080") continue;
#endif
    made.push_back(entry.make());
  }
  return made;
}

// Every synthetic shape, of both catalogues, gets its part count, and the mean
// 1 - Rand index against the ground truth is at most 0.03 (issue #13).
TEST(Decomposition, SyntheticShapesGetTheirPartCountsWithEveryFaceInOnePart)
{
  std::size_t exact = 0, count = 0;
  double error_sum = 0.;
  print_table_header();
  const auto check = [&](const Synthetic_shapes::Labeled_shape& shape, bool costs_add_up) {
    const auto [d, error] = decompose_into_table(shape, costs_add_up);
    exact += d.parts == shape.expected_parts ? 1 : 0;
    error_sum += error;
    ++count;
    EXPECT_EQ(d.parts, shape.expected_parts) << shape.name;
  };
  for (const auto& shape : shapes()) check(shape, true);
  for (const auto& shape : proportions_shapes()) check(shape, false);
  const double mean_error = error_sum / double(count);
  std::printf("exact part count: %zu of %zu, mean 1 - Rand index %.4f\n", exact, count, mean_error);
  EXPECT_LE(mean_error, 0.03);
}

TEST(Decomposition, OverlappingCoverOfTheXHasTwoParts)
{
  for (const auto& shape : shapes()) {
    if (shape.name != "x_junction") continue;
    const Decomposed d = decompose(shape.mesh, CGAL::parameters::overlapping_cover(true));
    std::printf("x_junction overlapping cover: %zu parts (expected %zu), objective %.4f\n", d.parts,
                shape.expected_overlapping_parts, d.statistics.objective);
    EXPECT_EQ(d.parts, shape.expected_overlapping_parts);
    const Decomposed e = decompose(shape.mesh);
    std::printf("x_junction exact cover: %zu parts, objective %.4f\n", e.parts, e.statistics.objective);
    EXPECT_LT(d.parts, e.parts);
  }
}

namespace {

// Runs `pipeline` up to its candidates and returns the greedy merging baseline, grown
// from the same local cylinders.
GI::Greedy_decomposition candidates_and_greedy_baseline(Default_decomposition::Decomposition<>& pipeline)
{
  pipeline.sample();
  pipeline.build_local_cylinders();
  GI::Greedy_decomposition greedy =
      GI::greedy_merging(pipeline.slicer(), pipeline.measure(), pipeline.measured_local_cylinders(),
                         pipeline.face_neighbours_by_index(), pipeline.face_areas(), pipeline.section_spacing(),
                         pipeline.normalization_length(), GI::Candidate_parameters().unmeasured_cost);
  pipeline.merge();
  pipeline.build_blocks_and_joints();
  pipeline.build_candidates();
  return greedy;
}

}  // namespace

// One run of the pipeline per shape, for the two stages that have a baseline:
// - the exact cover against the greedy merging baseline. The decomposition grows
//   cylinders as this baseline does, and a merged cylinder takes a grown one's
//   description where the two cover the same faces and the grown one is simpler. That
//   bounds nothing by construction: a grown cylinder that covers what no merged one does
//   is not a candidate, and the cover is made of blocks and joints, so the test can fail.
// - the refined boundaries against the blocks' ones. The refinement moves the cuts to the
//   creases where parts meet, which is where the ground truth of the shapes with
//   junctions puts them: the part counts must not change, nor the mean 1 - Rand index
//   over all of them get worse (the whole catalogue's: on the sanitizers' t and y alone it
//   is not better, so it is left to the optimized build).
TEST(Decomposition, ExactCoverAndRefinedBoundariesDoAtLeastAsWellAsTheirBaselines)
{
  std::printf("| shape | exact cover objective | parts | greedy objective | parts | greedy uncovered area |"
              " 1 - RI refined | 1 - RI at the blocks |\n"
              "| --- | --- | --- | --- | --- | --- | --- | --- |\n");
  double refined_sum = 0., blocks_sum = 0.;
  std::size_t with_junctions = 0;
  for (const auto& shape : shapes()) {
    Default_decomposition::Decomposition<> pipeline(shape.mesh);
    const GI::Greedy_decomposition greedy = candidates_and_greedy_baseline(pipeline);
    const GCD::Set_cover cover = pipeline.solve(GCD::Exact_cover_solver());
    EXPECT_LE(cover.cost, greedy.objective + 1e-12) << shape.name;

    std::vector<std::size_t> face_part;
    auto parts = pipeline.parts(cover, face_part);
    const std::vector<std::size_t> blocks_labels = face_part;
    const std::size_t blocks_parts = parts.size();
    ASSERT_TRUE(pipeline.refine_boundaries(parts, face_part));
    EXPECT_EQ(parts.size(), blocks_parts) << shape.name;
    const double refined_error = Segmentation_metrics::rand_index_error(face_part, ground_truth(shape));
    const double blocks_error = Segmentation_metrics::rand_index_error(blocks_labels, ground_truth(shape));
    std::printf("| %s | %.4f | %zu | %.4f | %zu | %.4f | %.4f | %.4f |\n", shape.name.c_str(), cover.cost,
                cover.sets.size(), greedy.objective, greedy.part_cylindricity.size(), greedy.uncovered_share,
                refined_error, blocks_error);
    if (shape.expected_parts < 2) continue;
    refined_sum += refined_error;
    blocks_sum += blocks_error;
    ++with_junctions;
  }
  ASSERT_GT(with_junctions, 0u);
#ifndef GCD_REDUCED_SUITE
  EXPECT_LE(refined_sum / double(with_junctions), blocks_sum / double(with_junctions));
#endif
}

// The exact cover costs at most the greedy baseline on the proportions too (thick walls,
// plates, fins and limbs), where joints are priced and parts of their own.
TEST(Decomposition, ExactCoverOfTheProportionsCostsAtMostTheGreedyBaseline)
{
  for (const auto& shape : proportions_shapes()) {
    Default_decomposition::Decomposition<> pipeline(shape.mesh);
    const GI::Greedy_decomposition greedy = candidates_and_greedy_baseline(pipeline);
    EXPECT_LE(pipeline.solve(GCD::Exact_cover_solver()).cost, greedy.objective + 1e-12) << shape.name;
  }
}

// A flat strip 30 by 4 in the plane z = 0, a triangle mesh of unit squares, with what the
// boundary refinement reads of its faces.
struct Strip
{
  Mesh mesh;
  decltype(get(CGAL::face_index, std::declval<Mesh&>())) face_index;
  std::vector<face_descriptor> face_list;
  std::vector<double> area;
  std::vector<GI::Vec3> centroid, normal;

  Strip()
  {
    CGAL::make_grid(30, 4, mesh, [](std::size_t i, std::size_t j) { return Kernel::Point_3(double(i), double(j), 0.); },
                    true);
    face_index = get(CGAL::face_index, mesh);
    face_list.resize(num_faces(mesh));
    for (face_descriptor f : faces(mesh)) face_list[get(face_index, f)] = f;
    for (face_descriptor f : face_list) {
      const auto p = GI::face_points(f, mesh, get(CGAL::vertex_point, mesh));
      area.push_back(GI::triangle_area(p));
      centroid.push_back(GI::triangle_centroid(p));
      normal.push_back(GI::triangle_normal(p));
    }
  }

  // `face_part` refined between `parts`
  void refine(std::vector<std::size_t>& face_part, const std::vector<GI::Part_profiles>& parts,
              const GI::Boundary_refinement_parameters& parameters) const
  {
    const auto neighbours = GI::face_neighbours(mesh, face_index);
    GI::Boundary_refinement<Mesh, decltype(get(CGAL::vertex_point, mesh)), decltype(face_index)>(
        mesh, get(CGAL::vertex_point, mesh), face_index, face_list, neighbours, area, centroid, normal, parameters)
        .refine(face_part, parts);
  }
};

// A strip of three parts along x (true boundaries at x = 10 and 20), each described by
// profiles across the strip at every unit of its own third, starts with both boundaries
// three units inside the middle part: the middle part must grow to both of its ends. Only
// an alpha expansion that grows every label does this (CGAL 5.5's MaxFlow variant grows
// the first label only).
TEST(Boundary_refinement, EveryPartGrowsToWhereItDescribesTheSurface)
{
  const Strip strip;
  const auto& centroid = strip.centroid;
  std::vector<GI::Part_profiles> parts(3);
  for (std::size_t k = 0; k < 3; ++k) {
    parts[k].spacing = 1.;
    for (double x = 10. * double(k) + 0.5; x < 10. * double(k + 1); x += 1.) {
      parts[k].begin.push_back(parts[k].points.size());
      parts[k].axis_points.push_back({x, 2., 0.});
      parts[k].directions.push_back({1., 0., 0.});
      for (double y = 0.; y <= 4.; y += 0.25) parts[k].points.push_back({x, y, 0.});
    }
    parts[k].begin.push_back(parts[k].points.size());
  }
  std::vector<std::size_t> face_part;
  for (const GI::Vec3& c : centroid) face_part.push_back(c[0] < 13. ? 0 : (c[0] < 17. ? 1 : 2));
  GI::Boundary_refinement_parameters parameters;
  parameters.rings = 8;
  strip.refine(face_part, parts, parameters);
  for (std::size_t f = 0; f < centroid.size(); ++f) {
    const double x = centroid[f][0];
    // within a unit and a half of a true boundary both parts describe a face
    const std::size_t expected = x < 8.5 ? 0 : (x > 11.5 && x < 18.5 ? 1 : (x > 21.5 ? 2 : face_part[f]));
    EXPECT_EQ(face_part[f], expected) << "face at x = " << x;
  }
}

// A flat strip that two parts describe about alike by distance: a part along x (profiles
// across the strip at every unit, as in the test above), and one whose axis stands across
// the strip, whose single profile lies flat on it, through every face (as the last profile
// of a peg runs onto the plate it stands on), so that by distance alone it is the better.
// The faces near the boundary, whose normals run along the standing part's axis, must go
// to the part along x; with the alignment weight at 0, they stay.
TEST(Boundary_refinement, AFaceAcrossAPartsAxisGoesToThePartItRunsAlong)
{
  const Strip strip;
  const auto& centroid = strip.centroid;
  std::vector<GI::Part_profiles> parts(2);
  parts[0].spacing = 1.;
  parts[0].begin.push_back(0);
  parts[0].axis_points.push_back({15., 2., 0.});
  parts[0].directions.push_back({0., 0., 1.});
  parts[0].points = centroid;
  parts[0].begin.push_back(parts[0].points.size());
  parts[1].spacing = 1.;
  for (double x = 0.5; x < 30.; x += 1.) {
    parts[1].begin.push_back(parts[1].points.size());
    parts[1].axis_points.push_back({x, 2., 0.});
    parts[1].directions.push_back({1., 0., 0.});
    for (double y = 0.; y <= 4.; y += 0.25) parts[1].points.push_back({x, y, 0.});
  }
  parts[1].begin.push_back(parts[1].points.size());
  const auto refined = [&](double alignment_weight) {
    std::vector<std::size_t> face_part;
    for (const GI::Vec3& c : centroid) face_part.push_back(c[0] < 15. ? 0 : 1);
    GI::Boundary_refinement_parameters parameters;
    parameters.alignment_weight = alignment_weight;
    strip.refine(face_part, parts, parameters);
    return face_part;
  };
  const std::vector<std::size_t> with = refined(GI::Boundary_refinement_parameters().alignment_weight);
  const std::vector<std::size_t> without = refined(0.);
  for (std::size_t f = 0; f < centroid.size(); ++f) {
    if (!(centroid[f][0] > 14. && centroid[f][0] < 15.)) continue;
    EXPECT_EQ(with[f], 1u) << "face at x = " << centroid[f][0];
    EXPECT_EQ(without[f], 0u) << "face at x = " << centroid[f][0];
  }
}

// Under the sanitizers, on 200 samples: what runs on the threads is the same code
TEST(Decomposition, SameSeedSameLabelsAnyThreadCount)
{
  const auto& shape = shape_named("y_junction");
#ifdef GCD_REDUCED_SUITE
  const auto np = CGAL::parameters::overlapping_cover(false).random_seed(7u).number_of_samples(200);
#else
  const auto np = CGAL::parameters::overlapping_cover(false).random_seed(7u);
#endif
  const Decomposed a = decompose(shape.mesh, np);
#ifdef CGAL_LINKED_WITH_TBB
  for (int threads : {1, 2, 8}) {
    // the arena has that many slots, and the global limit lets TBB start that many threads
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    Decomposed b;
    tbb::task_arena(threads).execute([&] { b = decompose(shape.mesh, np); });
    EXPECT_EQ(a.labels, b.labels) << threads << " threads";
    EXPECT_EQ(a.statistics.objective, b.statistics.objective) << threads << " threads";
  }
#endif
  const Decomposed c = decompose(shape.mesh, np);
  EXPECT_EQ(a.labels, c.labels);
}

TEST(Decomposition, PolyhedronAndSurfaceMeshAgree)
{
  using Polyhedron = CGAL::Polyhedron_3<Kernel>;
  const auto& shape = shape_named("t_junction");
  Polyhedron polyhedron;
  CGAL::copy_face_graph(shape.mesh, polyhedron);
  std::map<Polyhedron::Facet_const_handle, std::size_t> parts;
  const std::size_t n =
      CGAL::generalized_cylinder_decomposition(polyhedron, boost::make_assoc_property_map(parts));
  const Decomposed d = decompose(shape.mesh);
  EXPECT_EQ(n, d.parts);
  EXPECT_EQ(parts.size(), num_faces(shape.mesh));
  // same faces in the same order: copy_face_graph keeps the order of the faces
  std::vector<std::size_t> labels;
  for (auto f : faces(polyhedron)) labels.push_back(parts[f]);
  EXPECT_LT(Segmentation_metrics::rand_index_error(labels, d.labels), 1e-12);
}

namespace {

// A measure that prices every cylinder at twice the default: the decomposition must not
// change, and its objective must double.
struct Doubled_measure
{
  using Geom_traits = Kernel;
  using Section = GCD::Cross_section<Kernel>;
  using Evaluation = GCD::Cylindricity_evaluation<Kernel>;
  GCD::Cylindricity_measure<Kernel> base;
  mutable std::shared_ptr<std::size_t> calls = std::make_shared<std::size_t>(0);

  template <class Slicer, class PointRange>
  Evaluation operator()(const Slicer& slicer, const PointRange& axis, double length) const
  {
    return doubled(base(slicer, axis, length));
  }
  template <class SectionRange>
  Evaluation operator()(const SectionRange& sections, double length) const
  {
    return doubled(base(sections, length));
  }
  Evaluation doubled(Evaluation e) const
  {
    ++*calls;
    e.cylindricity *= 2.;
    e.straightness *= 2.;
    e.profile_variation *= 2.;
    return e;
  }
};

// The exact cover solver, counting its calls.
struct Counting_solver
{
  std::shared_ptr<std::size_t> calls = std::make_shared<std::size_t>(0);
  GCD::Set_cover_result operator()(std::size_t n, const std::vector<std::vector<std::size_t>>& sets,
                                   const std::vector<double>& costs, const std::vector<double>& weights) const
  {
    ++*calls;
    return GCD::Exact_cover_solver()(n, sets, costs, weights);
  }
};

}  // namespace

TEST(Decomposition, CustomMeasureAndSolverAreUsed)
{
  const auto& shape = shape_named("t_junction");
  // the thresholds scale with the measure, so the local cylinders stay the same
  Doubled_measure measure;
  Counting_solver solver;
  const Decomposed plain = decompose(shape.mesh);
  const Decomposed doubled =
      decompose(shape.mesh, CGAL::parameters::cylindricity_measure(measure).cover_solver(solver)
                                .cylindricity_threshold(0.30));
  EXPECT_GT(*measure.calls, 0u);
  EXPECT_EQ(*solver.calls, 1u);
  EXPECT_EQ(plain.labels, doubled.labels);
  // the parts' cylindricities double; what their joints cost is priced in area, not by the measure
  ASSERT_EQ(plain.cylinders.size(), doubled.cylinders.size());
  for (std::size_t i = 0; i < plain.cylinders.size(); ++i) {
    EXPECT_NEAR(doubled.cylinders[i].cylindricity, 2. * plain.cylinders[i].cylindricity, 1e-9);
    EXPECT_NEAR(doubled.cylinders[i].joint_cost, plain.cylinders[i].joint_cost, 1e-9);
  }
}

// With joint_pricing(false) a candidate takes the joints it borders for free: no part
// pays for one, and the objective is the parts' cylindricities alone. The T's bar takes
// the junction, which none of its profiles describes whole, and pays for it by default.
TEST(Decomposition, JointPricingCanBeTurnedOff)
{
  const auto& shape = shape_named("t_junction");
  const Decomposed priced = decompose(shape.mesh);
  const Decomposed free = decompose(shape.mesh, CGAL::parameters::joint_pricing(false));
  double priced_joints = 0., free_joints = 0., cylindricities = 0.;
  for (const auto& cylinder : priced.cylinders) priced_joints += cylinder.joint_cost;
  for (const auto& cylinder : free.cylinders) {
    free_joints += cylinder.joint_cost;
    cylindricities += cylinder.cylindricity;
  }
  EXPECT_GT(priced_joints, 0.);
  EXPECT_EQ(free_joints, 0.);
  EXPECT_NEAR(free.statistics.objective, cylindricities, 1e-9);
}

// A thin rod through a wide drum, as a bird's wings through its body: the two halves of
// the rod are collinear and alike, so a chain of them through the drum bends nowhere and
// its pieces' profiles match. Measured on the sections cut across the drum too (the
// default, joint_measurement), the chain's profiles grow to the drum's and shrink back,
// and no part takes both halves; measured on the rod's own sections alone, one does.
TEST(Decomposition, AChainThroughAWideJointIsMeasuredAcrossIt)
{
  using Synthetic_shapes::circle;
  using Synthetic_shapes::straight_axis;
  std::vector<Mesh> parts = {Synthetic_shapes::sweep(circle(0.05), straight_axis({-0.9, 0, 0}, {0.9, 0, 0})),
                             Synthetic_shapes::sweep(circle(0.3), straight_axis({-0.2, 0, 0}, {0.2, 0, 0}))};
  const Synthetic_shapes::Labeled_shape shape =
      Synthetic_shapes::union_of_parts("rod_through_drum", std::move(parts), {"rod", "drum"});
  // the parts that take faces of the rod on both sides of the drum
  const auto spanning = [&](const Decomposed& d) {
    std::set<std::size_t> left, right;
    for (face_descriptor f : faces(shape.mesh)) {
      const double x = CGAL::centroid(shape.mesh.point(shape.mesh.source(shape.mesh.halfedge(f))),
                                      shape.mesh.point(shape.mesh.target(shape.mesh.halfedge(f))),
                                      shape.mesh.point(shape.mesh.target(shape.mesh.next(shape.mesh.halfedge(f)))))
                           .x();
      if (x < -0.4) left.insert(d.labels[f.idx()]);
      if (x > 0.4) right.insert(d.labels[f.idx()]);
    }
    std::size_t both = 0;
    for (std::size_t part : left) both += right.count(part);
    return both;
  };
  // the drum a part of its own (joint_parts, the default) is another way for no chain to
  // take both halves, so the measurement alone is compared without it
  const Decomposed by_default = decompose(shape.mesh);
  const Decomposed measured = decompose(shape.mesh, CGAL::parameters::joint_parts(false));
  const Decomposed unmeasured = decompose(shape.mesh, CGAL::parameters::joint_measurement(false).joint_parts(false));
  std::printf("rod through drum: %zu parts measured across the joint, %zu not\n", measured.parts, unmeasured.parts);
  EXPECT_EQ(spanning(by_default), 0u);
  EXPECT_EQ(spanning(measured), 0u);
  EXPECT_EQ(spanning(unmeasured), 1u);
}

// A round body that four limbs leave: no cylinder describes the body (its local
// cylinders, as long as it is wide, are no cylinders), so it is a joint between the
// limbs. By default it is a part of its own; with joint_parts(false) it goes to one of
// the limbs, which pays for its area.
TEST(Decomposition, ABodyNoCylinderDescribesIsAPartOfItsOwn)
{
  const Synthetic_shapes::Labeled_shape shape = proportions_shape_named("limbed_body_1000_060");
  const Decomposed parts = decompose(shape.mesh);
  const Decomposed absorbed = decompose(shape.mesh, CGAL::parameters::joint_parts(false));
  const double parts_error = error_against_truth(parts, shape);
  const double absorbed_error = error_against_truth(absorbed, shape);
  std::printf("limbed body: %zu parts, 1 - Rand index %.4f; without joint parts %zu, %.4f\n", parts.parts,
              parts_error, absorbed.parts, absorbed_error);
  const auto joint_parts = [](const Decomposed& d) {
    return std::count_if(d.cylinders.begin(), d.cylinders.end(),
                         [](const auto& c) { return c.chained_cylinders == 0; });
  };
  EXPECT_EQ(parts.parts, 5u);
  EXPECT_EQ(joint_parts(parts), 1);
  EXPECT_LT(parts_error, 0.08);
  EXPECT_EQ(joint_parts(absorbed), 0);
  // the body goes to one of the limbs: a part fewer, and the body's faces in it (the
  // graph cut gives some of them back to the other limbs: 0.1164 at the band of 12 rings)
  EXPECT_EQ(absorbed.parts, 4u);
  EXPECT_GT(absorbed_error, parts_error + 0.1);
}

// A cup with a thick wall (0.12 of its 0.2 radius): a plane across its body cuts an inner
// and an outer profile. By default (inner_and_outer_walls) a local cylinder follows the
// wall its sample lies on, each wall is described by its own cylinder, and the part
// described along the outer wall takes in the inner wall's part: the body is one part, the
// handle another, and the body holds its inner wall's description. Without it, every
// cylinder follows the inner wall, and the outer wall has none of its own.
TEST(Decomposition, AHollowPartIsDescribedAlongBothWalls)
{
  const Synthetic_shapes::Labeled_shape shape = proportions_shape_named("cup_wall_120");
  const Decomposed walls = decompose(shape.mesh);
  const Decomposed innermost = decompose(shape.mesh, CGAL::parameters::inner_and_outer_walls(false));
  const double walls_error = error_against_truth(walls, shape);
  const double innermost_error = error_against_truth(innermost, shape);
  std::printf("thick cup: %zu parts, 1 - Rand index %.4f; following the innermost wall %zu, %.4f\n", walls.parts,
              walls_error, innermost.parts, innermost_error);
  EXPECT_EQ(walls.parts, 2u);
  EXPECT_LT(walls_error, innermost_error);
  // the mean distance of a section's points to its axis point
  const auto radius = [](const auto& section) {
    double sum = 0.;
    for (const auto& p : section.points)
      sum += std::sqrt(CGAL::to_double(CGAL::squared_distance(p, section.axis_point)));
    return sum / double(section.points.size());
  };
  std::size_t hollow = 0;
  for (const auto& part : walls.cylinders) {
    if (part.inner_walls.empty()) continue;
    ++hollow;
    ASSERT_EQ(part.inner_walls.size(), 1u);
    const auto& inner = part.inner_walls.front();
    EXPECT_EQ(inner.part, part.part);
    ASSERT_FALSE(part.control_sections.empty());
    ASSERT_FALSE(inner.control_sections.empty());
    EXPECT_EQ(part.control_sections.front().wall, 1u);
    EXPECT_EQ(inner.control_sections.front().wall, 0u);
    EXPECT_NEAR(radius(part.control_sections.front()), 0.2, 0.02);
    EXPECT_NEAR(radius(inner.control_sections.front()), 0.08, 0.02);
  }
  EXPECT_EQ(hollow, 1u);
  for (const auto& part : innermost.cylinders) EXPECT_TRUE(part.inner_walls.empty());
}

// A shaft that narrows at a shoulder: the measure prices the step by the control profiles
// around it, less than a second axis costs, so the cover keeps the shaft whole; by
// default (step_splitting) the part is cut at the step.
TEST(Decomposition, AStepInTheProfileCutsThePart)
{
  using Synthetic_shapes::circle;
  using Synthetic_shapes::straight_axis;
  std::vector<Mesh> parts = {Synthetic_shapes::sweep(circle(0.2), straight_axis({0, 0, 0}, {0, 0, 0.7})),
                             Synthetic_shapes::sweep(circle(0.14), straight_axis({0, 0, 0.65}, {0, 0, 1.4}))};
  const Synthetic_shapes::Labeled_shape shape =
      Synthetic_shapes::union_of_parts("stepped_shaft", std::move(parts), {"wide", "narrow"});
  const Decomposed cut = decompose(shape.mesh);
  const Decomposed whole = decompose(shape.mesh, CGAL::parameters::step_splitting(false));
  const Decomposed unrefined = decompose(shape.mesh, CGAL::parameters::boundary_refinement(false));
  const double cut_error = error_against_truth(cut, shape);
  std::printf("stepped shaft: %zu parts, 1 - Rand index %.4f; without step splitting %zu; without the graph cut %zu\n",
              cut.parts, cut_error, whole.parts, unrefined.parts);
  EXPECT_EQ(cut.parts, 2u);
  EXPECT_LT(cut_error, 0.05);
  EXPECT_EQ(whole.parts, 1u);
  EXPECT_EQ(unrefined.parts, 2u);  // the cut at the step does not need the graph cut
  for (const auto& part : cut.cylinders) EXPECT_TRUE(part.is_measured);
}

// A head on a body, two ellipsoids that meet at a neck: no cylinder describes either, so
// the cover keeps them as one joint part; by default (waist_splitting) the part is cut at
// its waist. The cut ends about a section spacing past the crease, on the head (1 - Rand
// index 0.079): the graph cut does not pull it down to the crease.
TEST(Decomposition, AWaistCutsThePart)
{
  std::vector<Mesh> parts = {Synthetic_shapes::ellipsoid({0, 0, 0}, 0.45, 0.4, 0.55),
                             Synthetic_shapes::ellipsoid({0, 0, 0.8}, 0.3, 0.28, 0.33)};
  const Synthetic_shapes::Labeled_shape shape =
      Synthetic_shapes::union_of_parts("head_on_body", std::move(parts), {"body", "head"});
  const Decomposed cut = decompose(shape.mesh);
  const Decomposed whole = decompose(shape.mesh, CGAL::parameters::waist_splitting(false));
  const double cut_error = error_against_truth(cut, shape);
  const double whole_error = error_against_truth(whole, shape);
  std::printf("head on body: %zu parts, 1 - Rand index %.4f; without waist splitting %zu, %.4f\n", cut.parts,
              cut_error, whole.parts, whole_error);
  EXPECT_EQ(cut.parts, 2u);
  EXPECT_LT(cut_error, 0.1);
  EXPECT_EQ(whole.parts, 1u);
  EXPECT_GT(whole_error, 0.4);
}

// A ball with one rod: no cylinder describes the ball, which borders the rod's cylinder
// alone. Absorbed as the rod's cap, it made one part; a joint larger than the blocks it
// borders is no cap, and the ball is a part of its own.
TEST(Decomposition, ABodyLargerThanItsOneLimbIsNoCap)
{
  using Synthetic_shapes::circle;
  using Synthetic_shapes::straight_axis;
  std::vector<Mesh> parts = {Synthetic_shapes::ellipsoid({0, 0, 0}, 0.5, 0.45, 0.55),
                             Synthetic_shapes::sweep(circle(0.06), straight_axis({0, 0, 0.45}, {0, 0, 1.}))};
  const Synthetic_shapes::Labeled_shape shape =
      Synthetic_shapes::union_of_parts("ball_with_rod", std::move(parts), {"ball", "rod"});
  const Decomposed d = decompose(shape.mesh);
  const double error = error_against_truth(d, shape);
  std::printf("ball with rod: %zu parts, 1 - Rand index %.4f\n", d.parts, error);
  EXPECT_EQ(d.parts, 2u);
  EXPECT_LT(error, 0.06);
}

TEST(Decomposition, BadInputRaisesInvalidInput)
{
  Mesh empty;
  auto map = empty.add_property_map<face_descriptor, std::size_t>("f:p", 0).first;
  EXPECT_THROW(CGAL::generalized_cylinder_decomposition(empty, map), GCD::Invalid_input);

  Mesh quad;
  const auto a = quad.add_vertex({0, 0, 0}), b = quad.add_vertex({1, 0, 0}), c = quad.add_vertex({1, 1, 0}),
             e = quad.add_vertex({0, 1, 0});
  quad.add_face(a, b, c, e);
  auto quad_map = quad.add_property_map<face_descriptor, std::size_t>("f:p", 0).first;
  EXPECT_THROW(CGAL::generalized_cylinder_decomposition(quad, quad_map), GCD::Invalid_input);

  Mesh nan;
  CGAL::make_tetrahedron(Kernel::Point_3(std::nan(""), 0, 0), Kernel::Point_3(1, 0, 0), Kernel::Point_3(0, 1, 0),
                         Kernel::Point_3(0, 0, 1), nan);
  auto nan_map = nan.add_property_map<face_descriptor, std::size_t>("f:p", 0).first;
  EXPECT_THROW(CGAL::generalized_cylinder_decomposition(nan, nan_map), GCD::Invalid_input);

  std::map<face_descriptor, std::size_t> parts;
  EXPECT_THROW(CGAL::generalized_cylinder_decomposition(shapes()[0].mesh, boost::make_assoc_property_map(parts),
                                                        CGAL::parameters::cylindricity_threshold(-1.)),
               GCD::Invalid_input);
}

// The run stops at the first call of the callback that returns false, whatever the stage
// (a call past each threshold exists: the end of every stage calls it), and leaves the
// output untouched; the fractions never go back. On 150 samples: every stage runs, in a
// fraction of the time 500 take, and the contract does not depend on the count.
TEST(Decomposition, CallbackCancelsInAnyStage)
{
  const Synthetic_shapes::Labeled_shape shape = Synthetic_shapes::t_junction();
  constexpr std::size_t samples = 150;
  std::vector<double> whole_run;
  std::map<face_descriptor, std::size_t> parts;
  CGAL::generalized_cylinder_decomposition<CGAL::Sequential_tag>(
      shape.mesh, boost::make_assoc_property_map(parts),
      CGAL::parameters::overlapping_cover(false).number_of_samples(samples).callback(
          std::function<bool(double)>([&](double x) {
            whole_run.push_back(x);
            return true;
          })));
  ASSERT_GE(whole_run.size(), 8u);  // the end of each of the seven stages, and the last call
  EXPECT_TRUE(std::is_sorted(whole_run.begin(), whole_run.end()));
  EXPECT_EQ(whole_run.back(), 1.);
  for (double threshold : {0., 0.01, 0.1, 0.3, 0.5, 0.7, 0.86, 0.9, 0.93, 0.97}) {
    std::map<face_descriptor, std::size_t> untouched;
    for (face_descriptor f : faces(shape.mesh)) untouched[f] = 77;
    std::vector<GCD::Generalized_cylinder<Mesh, Kernel>> cylinders;
    GCD::Decomposition_statistics statistics;
    std::vector<double> seen;
    const std::size_t n = CGAL::generalized_cylinder_decomposition<CGAL::Sequential_tag>(
        shape.mesh, boost::make_assoc_property_map(untouched),
        CGAL::parameters::statistics(&statistics)
            .generalized_cylinders(std::back_inserter(cylinders))
            .number_of_samples(samples)
            .callback(std::function<bool(double)>([&](double x) {
              seen.push_back(x);
              return x <= threshold;
            })));
    EXPECT_EQ(n, 0u) << "stopped past " << threshold;
    EXPECT_TRUE(statistics.cancelled);
    ASSERT_FALSE(seen.empty());
    EXPECT_GT(seen.back(), threshold);
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end() - 1, [&](double x) { return x <= threshold; }))
        << "the callback was called again after it returned false";
    EXPECT_TRUE(cylinders.empty());
    for (face_descriptor f : faces(shape.mesh)) EXPECT_EQ(untouched[f], 77u);
  }
}

// A stage's polls reach the callback as fractions within the stage's range that never go
// back, only on the thread that began the stage, and none after it returned false.
TEST(Progress, PollsInsideAStageAndStopsOnTheOwnerThread)
{
  std::vector<double> seen;
  GI::Progress progress(
      [&](double x) {
        seen.push_back(x);
        return x < 0.3;
      },
      0.);
  progress.begin_stage(0.2, 0.6);
  progress.poll(0.1);
  progress.poll(0.05);  // a share that goes back is reported as the last one
  EXPECT_THROW(progress.poll(0.5), GI::Run_cancelled);
  EXPECT_TRUE(progress.cancelled());
  EXPECT_THROW(progress.poll(0.6), GI::Run_cancelled);
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_DOUBLE_EQ(seen[0], 0.24);
  EXPECT_DOUBLE_EQ(seen[1], 0.24);
  EXPECT_DOUBLE_EQ(seen[2], 0.4);
  EXPECT_FALSE(progress.end_stage());

  GI::Progress other_thread([&](double) { ADD_FAILURE() << "called off the owner thread"; return true; }, 0.);
  other_thread.begin_stage(0., 1.);
  std::thread([&] { other_thread.poll(0.5); }).join();
}

namespace {

// A grid of unit squares, `columns` wide and `rows` high, face r * columns + c.
struct Face_grid
{
  std::size_t columns, rows;
  std::vector<std::vector<std::size_t>> neighbours;
  std::vector<double> area;

  Face_grid(std::size_t c, std::size_t r) : columns(c), rows(r), neighbours(c * r), area(c * r, 1.)
  {
    for (std::size_t y = 0; y < rows; ++y)
      for (std::size_t x = 0; x < columns; ++x) {
        auto& n = neighbours[y * columns + x];
        if (x > 0) n.push_back(y * columns + x - 1);
        if (x + 1 < columns) n.push_back(y * columns + x + 1);
        if (y > 0) n.push_back((y - 1) * columns + x);
        if (y + 1 < rows) n.push_back((y + 1) * columns + x);
      }
  }

  // the faces of columns [x0, x1] and rows [y0, y1]
  std::vector<std::size_t> box(std::size_t x0, std::size_t x1, std::size_t y0, std::size_t y1) const
  {
    std::vector<std::size_t> faces;
    for (std::size_t y = y0; y <= y1; ++y)
      for (std::size_t x = x0; x <= x1; ++x) faces.push_back(y * columns + x);
    return faces;
  }
};

struct Cover_only
{
  std::vector<std::size_t> faces;  // sorted
  std::vector<GI::Dense_section<Kernel>> sections;  // none but where a test needs them
};

Cover_only cover_of(std::vector<std::vector<std::size_t>> boxes)
{
  Cover_only c;
  for (auto& b : boxes) c.faces.insert(c.faces.end(), b.begin(), b.end());
  std::sort(c.faces.begin(), c.faces.end());
  c.faces.erase(std::unique(c.faces.begin(), c.faces.end()), c.faces.end());
  return c;
}

std::vector<Cover_only> kept(const Face_grid& grid, const std::vector<Cover_only>& cylinders)
{
  return GI::drop_contained_or_crossing(cylinders, grid.neighbours, grid.area, GI::Building_block_parameters());
}

}  // namespace

// A large cylinder (the left half of the grid) and a smaller one overlapping it on 20% to
// 80% of its own area: kept when the overlap is one piece (a limb that continues the
// body), dropped when the overlap is two and at least 40% of it (it runs across the body,
// in and out again), kept when the two pieces are less (a handle, on the body at its two
// ends), and dropped when it lies mostly inside.
TEST(Building_blocks, CylindersCrossingOrInsideALargerOneAreDropped)
{
  const Face_grid grid(20, 20);
  const Cover_only body = cover_of({grid.box(0, 9, 0, 19)});
  const Cover_only limb = cover_of({grid.box(5, 15, 2, 7)});  // 30 of its 66 faces on the body
  // 16 of its 32 faces on the body, in two rows
  const Cover_only across = cover_of({grid.box(2, 15, 2, 2), grid.box(2, 15, 7, 7), grid.box(15, 15, 3, 6)});
  // 10 of its 26 faces on the body, in two rows
  const Cover_only handle = cover_of({grid.box(5, 15, 2, 2), grid.box(5, 15, 7, 7), grid.box(15, 15, 3, 6)});
  const Cover_only inside = cover_of({grid.box(2, 5, 2, 5), grid.box(10, 10, 2, 2)});
  EXPECT_EQ(kept(grid, {body, limb}).size(), 2u);
  EXPECT_EQ(kept(grid, {body, across}).size(), 1u);
  EXPECT_EQ(kept(grid, {body, handle}).size(), 2u);
  EXPECT_EQ(kept(grid, {body, inside}).size(), 1u);
  // the one dropped is the smaller, whichever comes first
  const std::vector<Cover_only> left = kept(grid, {across, body});
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left.front().faces, body.faces);
}

namespace {

// The sections of `mesh` by planes of normal `normal` through `count` points from `first`
// to `last`.
std::vector<GI::Dense_section<Kernel>> sections_of(const Mesh& mesh, const GI::Vec3& first, const GI::Vec3& last,
                                                   const GI::Vec3& normal, std::size_t count)
{
  const GCD::Profile_slicer<Mesh> slicer(mesh);
  std::vector<GI::Dense_section<Kernel>> sections(count);
  for (std::size_t i = 0; i < count; ++i) {
    const GI::Vec3 point = GI::lerp(first, last, double(i) / double(count - 1));
    EXPECT_TRUE((GI::cut_dense_section<GCD::Profile_slicer<Mesh>, Kernel>(slicer, point, normal, sections[i])));
  }
  return sections;
}

Cover_only with_sections(Cover_only cover, std::vector<GI::Dense_section<Kernel>> sections)
{
  cover.sections = std::move(sections);
  return cover;
}

}  // namespace

// A cylinder cut by planes along a tube (long thin loops swept across its thickness) is cut
// lengthwise; the tube cut across is not, nor is a drum, whose round profiles reach far
// beyond its short axis, nor a plate cut along its length.
TEST(Building_blocks, ACylinderCutAlongATubeIsCutLengthwise)
{
  const double reach = GI::Building_block_parameters().lengthwise_reach;
  const Mesh tube = Synthetic_shapes::straight_tube().mesh;  // radius 0.1, from z = 0 to 1
  EXPECT_TRUE(GI::cut_lengthwise(Cover_only{{}, sections_of(tube, {0., -0.08, 0.5}, {0., 0.08, 0.5}, {0., 1., 0.}, 9)},
                                 reach));
  EXPECT_FALSE(GI::cut_lengthwise(Cover_only{{}, sections_of(tube, {0., 0., 0.1}, {0., 0., 0.9}, {0., 0., 1.}, 9)},
                                  reach));
  const Mesh drum = Synthetic_shapes::sweep(
      Synthetic_shapes::circle(0.5), Synthetic_shapes::straight_axis(Kernel::Point_3(0, 0, 0), Kernel::Point_3(0, 0, 0.2)));
  EXPECT_FALSE(GI::cut_lengthwise(Cover_only{{}, sections_of(drum, {0., 0., 0.02}, {0., 0., 0.18}, {0., 0., 1.}, 9)},
                                  reach));
  const Mesh plate = Synthetic_shapes::box(Kernel::Point_3(0, 0, 0), 1., 0.6, 0.05);
  EXPECT_FALSE(GI::cut_lengthwise(Cover_only{{}, sections_of(plate, {-0.45, 0., 0.}, {0.45, 0., 0.}, {1., 0., 0.}, 9)},
                                  reach));
}

// Of a cylinder and a larger one that crosses it, the larger is dropped when it is cut
// lengthwise and the smaller is not (fins that cut a body's own cylinder in two left a
// cylinder across the whole body the larger: finned_body_015_150 of the proportions lost
// its body so); otherwise the smaller goes, as before.
TEST(Building_blocks, ALargerCylinderCutLengthwiseLosesItsCrossing)
{
  const Face_grid grid(20, 20);
  const Cover_only body = cover_of({grid.box(0, 9, 0, 19)});
  // 220 faces, 80 of them on the body, in two pieces
  const Cover_only across = cover_of({grid.box(0, 19, 2, 5), grid.box(0, 19, 12, 15), grid.box(10, 19, 6, 11)});
  const Mesh tube = Synthetic_shapes::straight_tube().mesh;
  const Cover_only across_lengthwise =
      with_sections(across, sections_of(tube, {0., -0.08, 0.5}, {0., 0.08, 0.5}, {0., 1., 0.}, 9));
  for (bool body_first : {true, false}) {
    const auto in_order = [&](const Cover_only& other) {
      return body_first ? std::vector<Cover_only>{body, other} : std::vector<Cover_only>{other, body};
    };
    const std::vector<Cover_only> plain = kept(grid, in_order(across));
    ASSERT_EQ(plain.size(), 1u);
    EXPECT_EQ(plain.front().faces, across.faces);
    const std::vector<Cover_only> lengthwise = kept(grid, in_order(across_lengthwise));
    ASSERT_EQ(lengthwise.size(), 1u);
    EXPECT_EQ(lengthwise.front().faces, body.faces);
  }
}

// Only a kept cylinder drops another: a fin's own cylinder lies mostly inside a larger one
// that takes a stripe of the body with the fin, and that one lies mostly inside the
// body's; the fin keeps its own (finned_body_015_300 of the proportions lost its dorsal
// fin so), in whatever order the three come.
TEST(Building_blocks, ACylinderDroppedByALargerOneDropsNoOther)
{
  const Face_grid grid(20, 20);
  const Cover_only body = cover_of({grid.box(0, 9, 0, 19)});
  const Cover_only stripe = cover_of({grid.box(0, 11, 0, 9)});  // 100 of its 120 faces on the body
  // 20 of its 22 faces on the stripe, none on the body
  const Cover_only fin = cover_of({grid.box(10, 11, 0, 9), grid.box(12, 12, 0, 1)});
  for (const std::vector<Cover_only>& order : {std::vector<Cover_only>{body, stripe, fin},
                                               std::vector<Cover_only>{fin, stripe, body},
                                               std::vector<Cover_only>{stripe, fin, body}}) {
    const std::vector<Cover_only> left = kept(grid, order);
    ASSERT_EQ(left.size(), 2u);
    EXPECT_TRUE(std::any_of(left.begin(), left.end(), [&](const Cover_only& c) { return c.faces == body.faces; }));
    EXPECT_TRUE(std::any_of(left.begin(), left.end(), [&](const Cover_only& c) { return c.faces == fin.faces; }));
  }
}

namespace {

struct Priced_cover
{
  std::vector<std::size_t> faces;  // sorted
  double cost = 0.;
  double cylindricity() const { return cost; }
};

Priced_cover priced(const Cover_only& cover, double cost) { return Priced_cover{cover.faces, cost}; }

}  // namespace

// A merged cylinder takes the cheaper of the grown cylinders that cover the same faces
// (each on 90% of the other), and nothing from one that covers less, more, or costs more.
TEST(Non_local_cylinders, TheCheaperOfTwoCylindersOfTheSameCoverIsKept)
{
  const Face_grid grid(20, 20);
  const Cover_only tube = cover_of({grid.box(0, 19, 5, 9)});              // 100 faces
  const Cover_only nearly = cover_of({grid.box(1, 19, 5, 9)});            // 95 of them
  const Cover_only part = cover_of({grid.box(0, 14, 5, 9)});              // 75 of them
  const Cover_only beyond = cover_of({grid.box(0, 19, 5, 9), grid.box(0, 19, 10, 11)});  // and 40 more
  std::vector<Priced_cover> merged{priced(tube, 0.5)};
  GI::take_cheaper_of_same_cover(merged, {priced(part, 0.1), priced(beyond, 0.2), priced(nearly, 0.6)}, grid.area,
                                 0.9);
  EXPECT_EQ(merged.front().faces, tube.faces);
  EXPECT_EQ(merged.front().cost, 0.5);
  GI::take_cheaper_of_same_cover(merged, {priced(nearly, 0.45), priced(tube, 0.4), priced(part, 0.1)}, grid.area, 0.9);
  EXPECT_EQ(merged.front().faces, tube.faces);
  EXPECT_EQ(merged.front().cost, 0.4);
  GI::take_cheaper_of_same_cover(merged, {priced(nearly, 0.3)}, grid.area, 0.9);
  EXPECT_EQ(merged.front().faces, nearly.faces);
  EXPECT_EQ(merged.front().cost, 0.3);
}

// The pairs of covers that share a face or an edge, against that definition, with more
// covers than a block of the masks holds (512): small boxes scattered over a grid.
TEST(Lazy_merging, PairsAreTheCoversThatShareAFaceOrAnEdge)
{
  const Face_grid grid(60, 60);
  std::mt19937 random(7);
  std::vector<Cover_only> covers;
  for (int k = 0; k < 1100; ++k) {
    const std::size_t x = random() % 56, y = random() % 56;
    covers.push_back(cover_of({grid.box(x, x + random() % 4, y, y + random() % 4)}));
  }
  const auto pairs =
      GI::overlapping_or_touching_pairs(covers, GI::face_incidence(covers, grid.area.size()), grid.neighbours);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> expected;
  for (std::uint32_t i = 0; i < covers.size(); ++i) {
    std::vector<bool> near(grid.area.size(), false);  // the cover of i and its neighbours
    for (std::size_t f : covers[i].faces) {
      near[f] = true;
      for (std::size_t g : grid.neighbours[f]) near[g] = true;
    }
    for (std::uint32_t j = i + 1; j < covers.size(); ++j)
      if (std::any_of(covers[j].faces.begin(), covers[j].faces.end(), [&](std::size_t f) { return near[f]; }))
        expected.emplace_back(i, j);
  }
  EXPECT_EQ(pairs, expected);
  const auto across_blocks = [](const auto& p) { return p.first < 512 && p.second >= 512; };
  const auto in_second_block = [](const auto& p) { return p.first >= 512; };
  EXPECT_TRUE(std::any_of(expected.begin(), expected.end(), across_blocks));
  EXPECT_TRUE(std::any_of(expected.begin(), expected.end(), in_second_block));
}

// Sections for a fresh description are cut from the first axis point to the last, so that
// it spans what it replaces; the resampling of a part's own axis stays half an interval
// inside its ends.
TEST(Axis_sections, ResamplingOnTheEndsKeepsBothEnds)
{
  const std::vector<GI::Vec3> axis{{0., 0., 0.}, {1., 0., 0.}, {1., 1., 0.}};
  const auto between = GI::resample_axis(axis, 0.25, 3, 512, GI::Axis_ends::on_the_ends);
  ASSERT_EQ(between.size(), 9u);
  for (std::size_t k = 0; k < between.size(); ++k) {
    const double s = 0.25 * double(k);  // arc length
    const GI::Vec3 expected = s <= 1. ? GI::Vec3{s, 0., 0.} : GI::Vec3{1., s - 1., 0.};
    EXPECT_NEAR(GI::norm(GI::sub(between[k].point, expected)), 0., 1e-12) << k;
  }
  EXPECT_NEAR(GI::norm(GI::sub(between.front().tangent, GI::Vec3{1., 0., 0.})), 0., 1e-12);
  EXPECT_NEAR(GI::norm(GI::sub(between.back().tangent, GI::Vec3{0., 1., 0.})), 0., 1e-12);
  const auto inside = GI::resample_axis(axis, 0.25, 3, 512);
  ASSERT_EQ(inside.size(), 8u);
  EXPECT_NEAR(GI::norm(GI::sub(inside.front().point, GI::Vec3{0.125, 0., 0.})), 0., 1e-12);
  EXPECT_NEAR(GI::norm(GI::sub(inside.back().point, GI::Vec3{1., 0.875, 0.})), 0., 1e-12);
}

// A gap cut once and kept gives the sections cutting it again gives, to the last bit:
// the merge trials that meet it again measure what they would have measured; past its
// budget the cache cuts and keeps nothing.
TEST(Gap_section_cache, AGapKeptIsTheGapCutAgain)
{
  const Synthetic_shapes::Labeled_shape shape = Synthetic_shapes::straight_tube();
  const GCD::Profile_slicer<Mesh> slicer(shape.mesh);
  using Section = GI::Dense_section<Kernel>;
  const auto cut = [&](const GI::Vec3& p, const GI::Vec3& t) {
    Section s;
    EXPECT_TRUE((GI::cut_dense_section<GCD::Profile_slicer<Mesh>, Kernel>(slicer, p, t, s)));
    return s;
  };
  // tilted a little, so that the Hermite curve between them bends
  const Section a = cut({0.01, 0., 0.2}, GI::normalized({0.1, 0., 1.}));
  const Section b = cut({-0.01, 0.02, 0.8}, GI::normalized({0., -0.1, 1.}));
  const double spacing = 0.02;
  const std::vector<Section> reference = GI::gap_sections(slicer, a, b, spacing);
  ASSERT_GT(reference.size(), 10u);
  const auto expect_same = [&](const std::vector<Section>& sections) {
    ASSERT_EQ(sections.size(), reference.size());
    for (std::size_t i = 0; i < sections.size(); ++i) {
      EXPECT_EQ(sections[i].section.points, reference[i].section.points);
      EXPECT_EQ(sections[i].section.axis_point, reference[i].section.axis_point);
      EXPECT_EQ(sections[i].faces, reference[i].faces);
    }
  };
  GI::Gap_section_cache<GCD::Profile_slicer<Mesh>, Kernel> cache(slicer, spacing);
  std::vector<Section> first_scratch, second_scratch, no_gap_scratch;
  const std::vector<Section>& first = cache(a, b, first_scratch);
  expect_same(first);
  EXPECT_EQ(cache.size(), 1u);
  // met again, the gap is the kept one, not cut into the scratch again
  const std::vector<Section>& second = cache(a, b, second_scratch);
  EXPECT_EQ(&second, &first);
  EXPECT_TRUE(second_scratch.empty());
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_TRUE(cache(a, a, no_gap_scratch).empty());
  GI::Gap_section_cache<GCD::Profile_slicer<Mesh>, Kernel> no_room(slicer, spacing, 0);
  std::vector<Section> not_kept_scratch;
  const std::vector<Section>& not_kept = no_room(a, b, not_kept_scratch);
  EXPECT_EQ(&not_kept, &not_kept_scratch);
  expect_same(not_kept);
  EXPECT_EQ(no_room.size(), 0u);
}


// A merge trial measures the sections of both halves and of the gap between them in one
// order along the axis, every normal turned forward, without touching the halves: a
// half whose normals run the other way is turned in copies. Whether the gap's sections
// are the cache's kept ones or cut for the trial alone changes nothing.
TEST(Merged_sections, OneOrderAlongTheAxisAndTheHalvesUntouched)
{
  const Synthetic_shapes::Labeled_shape shape = Synthetic_shapes::straight_tube();
  const GCD::Profile_slicer<Mesh> slicer(shape.mesh);
  using Section = GI::Dense_section<Kernel>;
  const auto cut = [&](double z, double direction) {
    Section s;
    EXPECT_TRUE((GI::cut_dense_section<GCD::Profile_slicer<Mesh>, Kernel>(slicer, {0., 0., z}, {0., 0., direction}, s)));
    return s;
  };
  std::vector<Section> lower, upper;
  // each half's sections a spacing apart, so that the one gap is between the halves
  const double spacing = 0.02;
  for (double z : {0.20, 0.22, 0.24, 0.26}) lower.push_back(cut(z, 1.));
  for (double z : {0.80, 0.78, 0.76, 0.74}) upper.push_back(cut(z, -1.));  // runs down
  GI::Gap_section_cache<GCD::Profile_slicer<Mesh>, Kernel> keeping(slicer, spacing), no_room(slicer, spacing, 0);
  GI::Merge_workspace<Kernel> kept_workspace, own_workspace;
  const GI::Merged_sections<Kernel> kept_gap(lower, upper, keeping, kept_workspace);
  const GI::Merged_sections<Kernel> own_gap(lower, upper, no_room, own_workspace);
  EXPECT_EQ(keeping.size(), 1u);
  EXPECT_EQ(no_room.size(), 0u);
  const std::size_t gap = GI::gap_sections(slicer, lower.back(), upper.back(), spacing).size();
  ASSERT_GT(gap, 5u);
  for (const GI::Merged_sections<Kernel>* trial : {&kept_gap, &own_gap}) {
    ASSERT_EQ(trial->size(), lower.size() + upper.size() + gap);
    const std::vector<Section> copied = trial->materialized();
    std::size_t i = 0;
    double previous_z = -1.;
    for (const GCD::Cross_section<Kernel>& s : trial->cross_sections()) {
      EXPECT_GT(s.axis_point.z(), previous_z);
      EXPECT_GT(s.axis_direction.z(), 0.);
      previous_z = s.axis_point.z();
      EXPECT_EQ(copied[i].section.points, s.points);
      EXPECT_EQ(copied[i].section.axis_direction, s.axis_direction);
      ++i;
    }
    EXPECT_EQ(copied.front().faces, lower.front().faces);
    EXPECT_EQ(copied.back().faces, upper.front().faces);
  }
  for (const Section& s : upper) EXPECT_LT(s.section.axis_direction.z(), 0.);
}

// Two halves of a vase's body, four sections each, with a gap between them, to merge.
class Merge_trial : public ::testing::Test
{
protected:
  using Section = GI::Dense_section<Kernel>;
  using Measure = GCD::Cylindricity_measure<Kernel>;
  using Cylinder = GI::Measured_cylinder<Kernel, Measure::Evaluation>;

  Cylinder half(std::initializer_list<double> heights) const
  {
    Cylinder c;
    for (double z : heights) {
      Section s;
      EXPECT_TRUE((GI::cut_dense_section<GCD::Profile_slicer<Mesh>, Kernel>(slicer, {0., 0., z}, {0., 0., 1.}, s)));
      c.faces = GI::sorted_union(c.faces, s.faces);
      c.sections.push_back(std::move(s));
    }
    c.evaluation = GI::kept_evaluation(GI::measure_sections(measure, c.sections, 1.));
    return c;
  }

  const Synthetic_shapes::Labeled_shape shape = Synthetic_shapes::vase();
  const GCD::Profile_slicer<Mesh> slicer{shape.mesh};
  const Measure measure;
  const double spacing = 0.02;
  const Cylinder lower = half({0.15, 0.17, 0.19, 0.21}), upper = half({0.55, 0.57, 0.59, 0.61});
};

// A merge trial that stops at its bound allocates nothing once the gap between its halves
// is cut and kept and the thread's buffers have grown to it: the measure and the trial's
// assembly work in buffers of the thread. The first trial cuts the gap (the cache keeps
// its sections) and grows the buffers; the trials after it count no allocation, whether
// the measure stops at Es or after Ev (the bound equal to the merge's whole cylindricity).
TEST_F(Merge_trial, AStoppedTrialAllocatesNothing)
{
  ASSERT_TRUE(lower.evaluation.is_valid && upper.evaluation.is_valid);
  GI::Gap_section_cache<GCD::Profile_slicer<Mesh>, Kernel> gaps(slicer, spacing);
  const Cylinder whole = GI::merged_cylinder(gaps, measure, lower, upper, 1.);
  ASSERT_TRUE(whole.evaluation.is_valid);
  ASSERT_EQ(gaps.size(), 1u);
  ASSERT_GT(whole.evaluation.control_profile_indices.size(), 2u) << "the measure inserts control profiles";
  for (double bound : {whole.cylindricity(), 0.5 * (whole.evaluation.straightness + whole.cylindricity()),
                       whole.evaluation.straightness, 0.}) {
    GI::merged_cylinder(gaps, measure, lower, upper, 1., bound);  // grows the buffers
    const std::size_t before = allocations_of_this_thread;
    const Cylinder stopped = GI::merged_cylinder(gaps, measure, lower, upper, 1., bound);
    const std::size_t allocations = allocations_of_this_thread - before;
    EXPECT_FALSE(stopped.evaluation.is_valid) << bound;
    EXPECT_EQ(allocations, 0u) << bound;
  }
}

// A trial that cuts its gap, which the cache has no room to keep, allocates what the cut
// sections hold and nothing else once the thread's buffers have grown: the list of the
// sections, and each section's points and faces. The rays that find where a profile
// starts, the walks and the profiles walked and dropped work in buffers of the thread.
TEST_F(Merge_trial, CuttingAGapAllocatesOnlyTheSectionsCut)
{
  ASSERT_TRUE(lower.evaluation.is_valid && upper.evaluation.is_valid);
  const std::size_t gap = GI::gap_sections(slicer, lower.sections.back(), upper.sections.front(), spacing).size();
  ASSERT_GT(gap, 10u);
  GI::Gap_section_cache<GCD::Profile_slicer<Mesh>, Kernel> no_room(slicer, spacing, 0);
  const double bound = 0.;  // the measure stops at once: it allocates nothing (above)
  GI::merged_cylinder(no_room, measure, lower, upper, 1., bound);  // grows the buffers
  const std::size_t before = allocations_of_this_thread;
  GI::merged_cylinder(no_room, measure, lower, upper, 1., bound);
  const std::size_t allocations = allocations_of_this_thread - before;
  EXPECT_EQ(no_room.size(), 0u);
  EXPECT_EQ(allocations, 1 + 2 * gap);
}
