// The paper's applications (section 6): the curve skeleton of a decomposition, the
// skeleton+profile approximation and its errors.

#include "Default_decomposition.h"
#include <CGAL/Generalized_cylinder_decomposition/Curve_skeleton.h>
#include <CGAL/Generalized_cylinder_decomposition/approximate_shape.h>
#include <CGAL/Generalized_cylinder_decomposition/extract_curve_skeleton.h>
#include <CGAL/Generalized_cylinder_decomposition/measure_approximation_errors.h>
#include <CGAL/generalized_cylinder_decomposition.h>

#include <CGAL/Mean_curvature_flow_skeletonization.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/Random.h>
#include <CGAL/squared_distance_3.h>

#include <boost/graph/connected_components.hpp>

#include <gtest/gtest.h>

#include "Synthetic_shapes.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace GCD = CGAL::Generalized_cylinder_decomposition;
using Synthetic_shapes::Kernel;
using Synthetic_shapes::Mesh;
using Synthetic_shapes::Point_3;
using Cylinder = GCD::Generalized_cylinder<Mesh, Kernel>;
using Skeleton = GCD::Curve_skeleton<Mesh, Point_3>;

namespace {

// points per surface for the mean distances: fewer than the default, for the sanitizers' sake
constexpr std::size_t error_samples = 20000;

struct Decomposed
{
  Mesh mesh;
  std::vector<Cylinder> cylinders;
};

Decomposed decomposed(Mesh mesh, std::size_t samples = 500)
{
  Decomposed result{std::move(mesh), {}};
  auto part = result.mesh.add_property_map<Mesh::Face_index, std::size_t>("f:decomposed", 0).first;
  CGAL::generalized_cylinder_decomposition(
      result.mesh, part,
      CGAL::parameters::generalized_cylinders(std::back_inserter(result.cylinders)).number_of_samples(samples));
  return result;
}

Skeleton skeleton_of(const Decomposed& d)
{
  Skeleton skeleton;
  CGAL::extract_curve_skeleton(d.mesh, d.mesh.property_map<Mesh::Face_index, std::size_t>("f:decomposed").first,
                               d.cylinders, skeleton);
  return skeleton;
}

double diagonal_of(const Mesh& mesh)
{
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  return std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                   CGAL::square(box.zmax() - box.zmin()));
}

double distance_to_polyline(const Point_3& p, const std::vector<Point_3>& polyline)
{
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i)
    best = std::min(best, std::sqrt(CGAL::squared_distance(p, Kernel::Segment_3(polyline[i], polyline[i + 1]))));
  return best;
}

// the arc length along `polyline` of the point of it nearest to `p`
double arc_length_of_nearest(const Point_3& p, const std::vector<Point_3>& polyline)
{
  double best = std::numeric_limits<double>::infinity(), at = 0., walked = 0.;
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    const Kernel::Vector_3 ab = polyline[i + 1] - polyline[i];
    const double length = std::sqrt(ab.squared_length());
    const double t = std::clamp((p - polyline[i]) * ab / ab.squared_length(), 0., 1.);
    const double d = std::sqrt(CGAL::squared_distance(p, polyline[i] + t * ab));
    if (d < best) {
      best = d;
      at = walked + t * length;
    }
    walked += length;
  }
  return at;
}

double polyline_length(const std::vector<Point_3>& polyline)
{
  double length = 0.;
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) length += std::sqrt(CGAL::squared_distance(polyline[i], polyline[i + 1]));
  return length;
}

std::size_t skeleton_components(const Skeleton& skeleton)
{
  std::vector<std::size_t> component(num_vertices(skeleton));
  return num_vertices(skeleton) == 0 ? 0 : boost::connected_components(skeleton, component.data());
}

std::size_t mesh_components(const Mesh& mesh)
{
  std::vector<std::size_t> component(num_faces(mesh));
  return CGAL::Polygon_mesh_processing::connected_components(
      mesh, CGAL::make_property_map(component));
}

// The fraction of the length of `axis` that the skeleton edges lying within `tolerance` of
// it cover, by the arc lengths their ends project to.
double covered_fraction(const Skeleton& skeleton, const std::vector<Point_3>& axis, double tolerance)
{
  std::vector<std::pair<double, double>> intervals;
  for (auto [e, end] = edges(skeleton); e != end; ++e) {
    const Point_3& a = skeleton[source(*e, skeleton)].point;
    const Point_3& b = skeleton[target(*e, skeleton)].point;
    if (distance_to_polyline(a, axis) > tolerance || distance_to_polyline(b, axis) > tolerance) continue;
    const double s = arc_length_of_nearest(a, axis), t = arc_length_of_nearest(b, axis);
    intervals.emplace_back(std::min(s, t), std::max(s, t));
  }
  std::sort(intervals.begin(), intervals.end());
  double covered = 0., reach = -1.;
  for (const auto& [s, t] : intervals) {
    if (t <= reach) continue;
    covered += t - std::max(s, reach);
    reach = t;
  }
  return covered / polyline_length(axis);
}

// A part along z from 0 to 1 cut by 11 planes, its section at z with the 64 points at
// `radius(z, k)` from the axis, k = 0, ..., 63 counterclockwise.
GCD::internal::Sliced_part part_with_radii(const std::function<double(double, int)>& radius)
{
  std::vector<GCD::internal::Section_points> sections;
  for (int i = 0; i <= 10; ++i) {
    const double z = 0.1 * i;
    GCD::internal::Section_points s{{0., 0., z}, {0., 0., 1.}, {}, true};
    for (int k = 0; k < 64; ++k) {
      const double angle = 2. * CGAL_PI * k / 64.;
      s.points.push_back({radius(z, k) * std::cos(angle), radius(z, k) * std::sin(angle), z});
    }
    sections.push_back(std::move(s));
  }
  return GCD::internal::rectified_about_axis(sections, 64);
}

// The same part with circular profiles of `radius(z)`.
GCD::internal::Sliced_part part_with_radius(const std::function<double(double)>& radius)
{
  return part_with_radii([&radius](double z, int) { return radius(z); });
}

}  // namespace

// Section 6: one branch along every part's axis, each within 1% of the diagonal of the
// axis the part was swept along, joined where the parts meet into one skeleton per
// connected component of the mesh.
class SkeletonOfJunctions : public ::testing::TestWithParam<std::string>
{
};

TEST_P(SkeletonOfJunctions, FollowsEveryPartAxisAndJoinsThem)
{
  Synthetic_shapes::Labeled_shape shape;
  for (const auto& entry : Synthetic_shapes::catalogue_entries())
    if (entry.name == GetParam()) shape = entry.make();
  ASSERT_FALSE(shape.part_axes.empty());
  const Decomposed d = decomposed(shape.mesh);
  ASSERT_EQ(d.cylinders.size(), shape.expected_parts);
  const Skeleton skeleton = skeleton_of(d);
  const double tolerance = 0.01 * diagonal_of(d.mesh);

  EXPECT_EQ(skeleton_components(skeleton), mesh_components(d.mesh));
  for (auto v : CGAL::make_range(vertices(skeleton))) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& axis : shape.part_axes) nearest = std::min(nearest, distance_to_polyline(skeleton[v].point, axis));
    EXPECT_LE(nearest, tolerance) << "skeleton vertex " << skeleton[v].point << " is on no part's axis";
  }
  for (std::size_t p = 0; p < shape.part_axes.size(); ++p)
    EXPECT_GE(covered_fraction(skeleton, shape.part_axes[p], tolerance), 0.6)
        << shape.part_names[p] << ": too little of its axis has a skeleton branch along it";
}

#ifdef GCD_REDUCED_SUITE  // under the sanitizers
INSTANTIATE_TEST_SUITE_P(Catalogue, SkeletonOfJunctions, ::testing::Values("t_junction", "y_junction"));
#else
// Not four_legged_animal: its decomposition describes the body by a vertical axis (its
// horizontal slices, which the legs do not disturb) rather than by its length, so no
// skeleton of that decomposition follows the body's true axis; a quality issue of the
// decomposition (issue 13), not of the skeleton.
INSTANTIATE_TEST_SUITE_P(Catalogue, SkeletonOfJunctions,
                         ::testing::Values("straight_tube", "t_junction", "x_junction", "y_junction", "table"));
#endif

TEST(Skeleton, ListsEveryMeshVertexOnceByASkeletonVertexOfItsPart)
{
  const Decomposed d = decomposed(Synthetic_shapes::t_junction().mesh);
  const Skeleton skeleton = skeleton_of(d);
  std::set<Mesh::Vertex_index> listed;
  std::size_t count = 0;
  for (auto v : CGAL::make_range(vertices(skeleton))) {
    listed.insert(skeleton[v].vertices.begin(), skeleton[v].vertices.end());
    count += skeleton[v].vertices.size();
  }
  EXPECT_EQ(count, num_vertices(d.mesh));
  EXPECT_EQ(listed.size(), num_vertices(d.mesh));
}

TEST(Skeleton, FillsTheMeanCurvatureFlowSkeletonTypeAlike)
{
  const Decomposed d = decomposed(Synthetic_shapes::t_junction().mesh);
  CGAL::Mean_curvature_flow_skeletonization<Mesh>::Skeleton mcf_type;
  CGAL::extract_curve_skeleton(d.mesh, d.mesh.property_map<Mesh::Face_index, std::size_t>("f:decomposed").first,
                               d.cylinders, mcf_type);
  const Skeleton ours = skeleton_of(d);
  ASSERT_EQ(num_vertices(mcf_type), num_vertices(ours));
  ASSERT_EQ(num_edges(mcf_type), num_edges(ours));
  for (std::size_t v = 0; v < num_vertices(ours); ++v) EXPECT_EQ(mcf_type[v].point, ours[v].point);
}

TEST(Skeleton, HasOneComponentPerMeshComponentOnOpenAndSeparateParts)
{
  namespace S = Synthetic_shapes;
  Mesh two = S::sweep(S::circle(0.1), S::straight_axis(Point_3(0, 0, 0), Point_3(0, 0, 1)));
  Mesh other = S::sweep(S::circle(0.1), S::straight_axis(Point_3(1, 0, 0), Point_3(1, 0, 1)));
  CGAL::copy_face_graph(other, two);
  S::Sweep_options open;
  open.capped = false;
  const Mesh open_tube = S::sweep(S::circle(0.1), S::straight_axis(Point_3(0, 0, 0), Point_3(0, 0, 1)), open);
  for (const Mesh& mesh : {two, open_tube}) {
    // fewer samples: an open tube is one of the slow cases of the merging (issue 16)
    const Decomposed d = decomposed(mesh, 100);
    const Skeleton skeleton = skeleton_of(d);
    EXPECT_EQ(skeleton_components(skeleton), mesh_components(d.mesh));
    EXPECT_GT(num_edges(skeleton), 0u);
  }
}

TEST(SkeletonBranches, SplitsAtJunctionsAndKeepsCycles)
{
  Skeleton star;  // three arms of two edges each, and a separate triangle
  for (int i = 0; i < 10; ++i) add_vertex(star);
  for (auto [a, b] : std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {0, 3}, {3, 4}, {0, 5}, {5, 6}, {7, 8}, {8, 9}, {9, 7}})
    add_edge(a, b, star);
  const auto branches = GCD::skeleton_branches(star);
  ASSERT_EQ(branches.size(), 4u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(branches[i].size(), 3u);
    EXPECT_EQ(branches[i].front(), 0u);
  }
  EXPECT_EQ(branches[3].size(), 4u);
  EXPECT_EQ(branches[3].front(), branches[3].back());
}

TEST(Approximation, OfAStraightTubeIsWithinATenthOfAPercent)
{
  const Decomposed d = decomposed(Synthetic_shapes::straight_tube().mesh);
  Mesh approximation;
  const GCD::Approximation_counts counts = CGAL::approximate_shape(
      d.mesh, d.cylinders, approximation, CGAL::parameters::number_of_profiles(2).number_of_control_points(64));
  EXPECT_EQ(counts.cylinders, 1u);
  // a straight tube is described about as well by one profile as by two, and a profile
  // that lowers no error is not spent
  EXPECT_GE(counts.profiles, 1u);
  EXPECT_LE(counts.profiles, 2u);
  EXPECT_EQ(counts.control_points, 64u);
  EXPECT_TRUE(CGAL::is_closed(approximation));
  const GCD::Approximation_errors errors = CGAL::measure_approximation_errors(d.mesh, approximation, error_samples);
  EXPECT_LT(errors.hausdorff, 0.1);
  EXPECT_LT(errors.mean_original_to_approximation, errors.hausdorff);
  EXPECT_LT(errors.mean_approximation_to_original, errors.hausdorff);
}

// The decomposition's axis of a blob-like part may run at a slant or across it; the
// approximation sweeps the part along the axis that describes it best. Here the part is
// a tube given an axis that zigzags along it at about 31 degrees (its planes cut tilted
// ellipses that cross each other inside the tube), then one straight across it (its
// planes cut the tube lengthwise).
TEST(Approximation, SweepsAPartAlongItsOwnAxisWhateverAxisItIsGiven)
{
  const Mesh mesh = Synthetic_shapes::straight_tube().mesh;
  std::vector<Point_3> zigzag;
  for (int i = 0; i <= 10; ++i) zigzag.emplace_back(i % 2 == 0 ? 0.03 : -0.03, 0., 0.1 * i);
  for (const auto& axis : {zigzag, std::vector<Point_3>{Point_3(-0.1, 0., 0.5), Point_3(0.1, 0., 0.5)}}) {
    Cylinder gc;
    gc.is_measured = true;
    gc.axis = axis;
    for (auto f : faces(mesh)) gc.faces.push_back(f);
    Mesh approximation;
    const auto counts = CGAL::approximate_shape(mesh, std::vector<Cylinder>{gc}, approximation,
                                                CGAL::parameters::number_of_profiles(2).number_of_control_points(64));
    EXPECT_EQ(counts.cylinders, 1u);
    EXPECT_TRUE(CGAL::is_closed(approximation));
    EXPECT_LT(CGAL::measure_approximation_errors(mesh, approximation, error_samples).hausdorff, 0.1)
        << "given an axis of " << axis.size() << " points";
  }
}

// Circles of radius 1 along z, every 0.1, as sections of a straight part.
std::vector<GCD::internal::Section_points> straight_sections(std::size_t count)
{
  std::vector<GCD::internal::Section_points> sections;
  for (std::size_t i = 0; i < count; ++i) {
    GCD::internal::Section_points s{{0., 0., 0.1 * double(i)}, {0., 0., 1.}, {}, true};
    for (int k = 0; k < 32; ++k) {
      const double angle = 2. * CGAL_PI * k / 32.;
      s.points.push_back({std::cos(angle), std::sin(angle), 0.1 * double(i)});
    }
    sections.push_back(std::move(s));
  }
  return sections;
}

// The section turned by `angle` about the x axis through its axis point.
GCD::internal::Section_points tilted(GCD::internal::Section_points s, double angle)
{
  const auto turn = [&](const GCD::internal::Vec3& v) {
    return GCD::internal::Vec3{v[0], std::cos(angle) * v[1] - std::sin(angle) * v[2],
                               std::sin(angle) * v[1] + std::cos(angle) * v[2]};
  };
  for (auto& p : s.points) p = GCD::internal::add(s.axis_point, turn(GCD::internal::sub(p, s.axis_point)));
  s.axis_direction = turn(s.axis_direction);
  return s;
}

TEST(Approximation, SweepsOnlyThroughSectionsWhosePlanesDoNotCrossInsideThem)
{
  // parallel sections are all kept
  EXPECT_EQ(GCD::internal::non_crossing_sections(straight_sections(10)).size(), 10u);
  // a section turned by 30 degrees crosses its neighbours 0.1 away within radius 1
  std::vector<GCD::internal::Section_points> sections = straight_sections(10);
  sections[4] = tilted(sections[4], CGAL_PI / 6.);
  const auto kept = GCD::internal::non_crossing_sections(sections);
  ASSERT_EQ(kept.size(), 9u);
  for (const auto& s : kept) EXPECT_NE(s.axis_point[2], sections[4].axis_point[2]);
  // where the axis turns more sharply than the profile is wide, the turned end is dropped
  sections = straight_sections(10);
  for (std::size_t i = 7; i < 10; ++i) sections[i] = tilted(sections[i], 0.3 * double(i - 6));
  EXPECT_EQ(GCD::internal::non_crossing_sections(sections).size(), 7u);
}

// A flat strip bent in its wide plane, as a fish's trunk: at full resolution it is swept
// best through its lengthwise sections along a straight principal axis, but their two
// end sections are slivers. Given at most two profiles, it must be swept along its bend,
// whose profiles say what the strip is (along the straight axis with two: M12 4.6%, M21
// 1.1%).
TEST(Approximation, SweepsAPartAlongTheAxisItsShareOfTheBudgetDescribesBest)
{
  constexpr double bend_radius = 0.6, bend_angle = 2.;
  const Mesh mesh = Synthetic_shapes::sweep(
      Synthetic_shapes::ellipse(0.3, 0.05),
      Synthetic_shapes::circular_arc_axis(Point_3(0., 0., 0.), bend_radius, Kernel::Vector_3(1., 0., 0.),
                                          Kernel::Vector_3(0., 0., 1.), 0., bend_angle));
  Cylinder gc;
  gc.is_measured = true;
  for (int i = 0; i <= 20; ++i) {
    const double angle = bend_angle * i / 20.;
    gc.axis.emplace_back(bend_radius * std::cos(angle), 0., bend_radius * std::sin(angle));
  }
  for (auto f : faces(mesh)) gc.faces.push_back(f);
  Mesh approximation;
  const auto counts = CGAL::approximate_shape(mesh, std::vector<Cylinder>{gc}, approximation,
                                              CGAL::parameters::number_of_profiles(2).number_of_control_points(64));
  EXPECT_GE(counts.profiles, 1u);
  EXPECT_LE(counts.profiles, 2u);
  const GCD::Approximation_errors errors = CGAL::measure_approximation_errors(mesh, approximation, error_samples);
  EXPECT_LT(errors.mean_original_to_approximation, 0.25);
  EXPECT_LT(errors.mean_approximation_to_original, 0.25);
}

// A round tube with eight control points per profile would be octagons, 0.75% of the
// diagonal inside it: its curves are splines through their control points.
TEST(Approximation, ProfileCurvesAreRoundWhereTheProfileIs)
{
  const Decomposed d = decomposed(Synthetic_shapes::straight_tube().mesh);
  Mesh approximation;
  CGAL::approximate_shape(d.mesh, d.cylinders, approximation,
                          CGAL::parameters::number_of_profiles(2).number_of_control_points(16));
  const GCD::Approximation_errors errors = CGAL::measure_approximation_errors(d.mesh, approximation, error_samples);
  EXPECT_LT(errors.hausdorff, 0.2);
  EXPECT_LT(errors.mean_original_to_approximation, 0.05);
}

// A figure of quality, left to the optimized build: the sanitizers' build runs the same
// code (approximate_shape, measure_approximation_errors) in the tests around it, and this
// one alone took 76 s there.
#ifndef GCD_REDUCED_SUITE
TEST(Approximation, ErrorsFallAsTheBudgetGrows)
{
  for (const auto& shape : {Synthetic_shapes::vase(), Synthetic_shapes::bent_tube(CGAL_PI / 2.)}) {
    const Decomposed d = decomposed(shape.mesh);
    double previous = std::numeric_limits<double>::infinity();
    // both budgets grow, as in the paper's Figure 22
    for (const auto& [profiles, control_points] :
         std::vector<std::pair<std::size_t, std::size_t>>{{3, 30}, {6, 120}, {12, 360}, {24, 960}}) {
      Mesh approximation;
      const auto counts = CGAL::approximate_shape(
          d.mesh, d.cylinders, approximation,
          CGAL::parameters::number_of_profiles(profiles).number_of_control_points(control_points));
      EXPECT_LE(counts.profiles, profiles);
      EXPECT_LE(counts.control_points, control_points);
      const double mean = CGAL::measure_approximation_errors(d.mesh, approximation, error_samples).mean_original_to_approximation;
      EXPECT_LT(mean, previous) << shape.name << " at " << profiles << " profiles";
      previous = mean;
    }
  }
}
#endif

// Every part of the Y junction is there, its tube swept about the middle of its axis (the
// union's trimming at the junction may leave slivers of a part apart from the rest of it).
TEST(Approximation, KeepsEveryPartOfAJunctionAndItsMinimumBudget)
{
  const Synthetic_shapes::Labeled_shape shape = Synthetic_shapes::y_junction();
  const Decomposed d = decomposed(shape.mesh);
  Mesh approximation;
  const auto counts = CGAL::approximate_shape(d.mesh, d.cylinders, approximation,
                                              CGAL::parameters::number_of_profiles(1).number_of_control_points(1));
  EXPECT_EQ(counts.cylinders, 3u);
  EXPECT_EQ(counts.parts_left_out, 0u);
  EXPECT_EQ(counts.profiles, 3u);         // one profile for each part
  EXPECT_EQ(counts.control_points, 9u);   // three control points on each closed profile
  EXPECT_GE(mesh_components(approximation), 3u);
  for (const auto& axis : shape.part_axes) {
    const Point_3 middle = CGAL::midpoint(axis.front(), axis.back());
    double nearest = std::numeric_limits<double>::infinity();
    for (auto v : vertices(approximation))
      nearest = std::min(nearest, std::sqrt(CGAL::squared_distance(approximation.point(v), middle)));
    EXPECT_LT(nearest, 0.12) << "the part from " << axis.front() << " to " << axis.back();
  }
}

// A part's end is on the surface, and capped, when its axis carried on leaves the shape
// through the part's own faces: the lower half of a straight tube (axis 0 to 1 along z) is
// capped at its bottom, and open at its middle, where the axis carried on leaves through
// the upper half's cap. The ring's centre carried on to where the lower half's faces end
// (the middle) is no nearer the surface there than at a torso's end toward its chest.
TEST(Approximation, CapsAnEndWhereItsAxisLeavesThroughThePartsOwnFaces)
{
  const Mesh mesh = Synthetic_shapes::straight_tube().mesh;
  const GCD::Profile_slicer<Mesh> slicer(mesh);
  std::vector<Mesh::Face_index> lower;
  for (Mesh::Face_index f : faces(mesh)) {
    double z = 0.;
    for (auto v : vertices_around_face(halfedge(f, mesh), mesh)) z += mesh.point(v).z() / 3.;
    if (z < 0.5) lower.push_back(f);
  }
  EXPECT_TRUE(GCD::internal::leaves_through_own_faces(slicer, lower, {0., 0., 0.05}, {0., 0., -1.}));
  EXPECT_FALSE(GCD::internal::leaves_through_own_faces(slicer, lower, {0., 0., 0.45}, {0., 0., 1.}));
  EXPECT_TRUE(GCD::internal::leaves_through_own_faces(slicer, lower, {0., 0., 0.25}, {1., 0., 0.}));
}

// An end inside the shape, where the part goes on narrowing past its last section (as a
// limb into a joint), follows it: an open frustum (radius 0.2 at z = 0 to 0.05 at z = 1),
// swept through its sections up to z = 0.5, is carried on to z = 1 and narrowed there to
// about the radius of its faces, not left as wide as its last section (0.125), and not
// closed by a fan where the mesh has no cap.
TEST(Approximation, AnEndInsideTheShapeNarrowsAsThePartDoes)
{
  namespace S = Synthetic_shapes;
  S::Sweep_options open;
  open.capped = false;
  const Mesh mesh = S::sweep(S::circle_with_radius([](double t) { return 0.2 - 0.15 * t; }),
                             S::straight_axis(Point_3(0, 0, 0), Point_3(0, 0, 1)), open);
  const GCD::Profile_slicer<Mesh> slicer(mesh);
  const auto vpm = get(CGAL::vertex_point, mesh);
  const std::vector<Mesh::Face_index> all(faces(mesh).begin(), faces(mesh).end());
  const std::vector<GCD::internal::Vec3> axis{{0., 0., 0.}, {0., 0., 0.5}};
  GCD::internal::Sliced_part part = GCD::internal::rectified_about_axis(
      GCD::internal::cross_sections_of_part(slicer, mesh, vpm, all, axis, 0.05, 0), 64);
  for (std::size_t i = 0; i < part.curves.size(); ++i) part.chosen.push_back(i);
  const GCD::internal::Part_rings rings = GCD::internal::part_rings(slicer, mesh, vpm, all, part, part.curves);
  EXPECT_FALSE(rings.capped[1]);
  const std::vector<GCD::internal::Vec3>& last = rings.rings.back();
  const GCD::internal::Vec3 centre = GCD::internal::ring_centre(last);
  EXPECT_NEAR(centre[2], 1., 0.02);
  double widest = 0.;
  for (const auto& p : last) widest = std::max(widest, GCD::internal::norm(GCD::internal::sub(p, centre)));
  EXPECT_NEAR(widest, 0.05, 0.015);
}

// Near a junction, a plane across a part's axis also cuts its neighbour: the part's
// section there is its own stretches alone, joined across the neighbour. The Y junction's
// stem (radius 0.1, up to z = 0) is cut every 0.05 up its axis; above z = -0.12, where the
// branches leave it, its sections keep only points of its own faces, all within its
// radius of the axis, where the plane's whole profile reaches out along the branches.
TEST(Approximation, SectionsNearAJunctionAreThePartsOwnStretches)
{
  const Synthetic_shapes::Labeled_shape shape = Synthetic_shapes::y_junction();
  const Mesh& mesh = shape.mesh;
  std::vector<Mesh::Face_index> stem;
  for (Mesh::Face_index f : faces(mesh))
    if (shape.part_of(f) == 0) stem.push_back(f);
  const GCD::Profile_slicer<Mesh> slicer(mesh);
  const std::vector<GCD::internal::Vec3> axis{{0., 0., -0.8}, {0., 0., 0.}};
  const auto sections = GCD::internal::part_sections(slicer, mesh, get(CGAL::vertex_point, mesh), stem, axis, 0.05);
  const auto radius = [](const GCD::internal::Vec3& p) { return std::hypot(p[0], p[1]); };
  std::size_t near_junction = 0;
  double whole_profile_reach = 0.;
  for (const auto& s : sections)
    if (s.section.axis_point[2] > -0.12)
      for (const auto& p : s.section.points) whole_profile_reach = std::max(whole_profile_reach, radius(p));
  for (const auto& s : GCD::internal::own_stretches_of(sections, 0.5)) {
    if (!(s.axis_point[2] > -0.12)) continue;
    ++near_junction;
    for (const auto& p : s.points) EXPECT_LE(radius(p), 0.1 + 1e-9) << "at z = " << s.axis_point[2];
  }
  EXPECT_GE(near_junction, 1u);
  EXPECT_GT(whole_profile_reach, 0.12);
}

// A closed box of half-width `half` about `centre`, as a swept part and its solid.
GCD::internal::Swept_part box_part(const GCD::internal::Vec3& centre, double half, bool cavity_wall = false)
{
  std::vector<std::vector<GCD::internal::Vec3>> rings(2);
  for (int r = 0; r < 2; ++r)
    for (const auto& [x, y] : std::vector<std::pair<double, double>>{{-1., -1.}, {1., -1.}, {1., 1.}, {-1., 1.}})
      rings[r].push_back({centre[0] + half * x, centre[1] + half * y, centre[2] + half * (r == 0 ? -1. : 1.)});
  GCD::internal::Swept_part part;
  GCD::internal::add_swept_surface(part.surface, rings, true,
                                   {GCD::internal::ring_centre(rings[0]), GCD::internal::ring_centre(rings[1])});
  if (cavity_wall)
    part.is_cavity_wall = true;
  else
    part.solid = part.surface;
  return part;
}

bool inside_box(const GCD::internal::Vec3& p, const GCD::internal::Vec3& centre, double half)
{
  for (int k = 0; k < 3; ++k)
    if (!(std::abs(p[k] - centre[k]) < half)) return false;
  return true;
}

// Where parts overlap, what lies inside another part's solid is no part of the surface
// of their union, unless it lies on the mesh; a cavity's wall bounds no solid, and is
// kept. Two boxes overlap, each with one side (two triangles) inside the other; a small
// one, a cavity's wall, lies inside the first.
TEST(Approximation, SurfaceIsTheUnionsLeavingOutWhatLiesInsideAnotherPart)
{
  using GCD::internal::Vec3;
  const Vec3 a{0., 0., 0.}, b{0.75, 0., 0.}, cavity{-0.25, 0., 0.};
  const std::vector<GCD::internal::Swept_part> parts{box_part(a, 0.5), box_part(b, 0.3), box_part(cavity, 0.15, true)};
  const auto off_the_mesh = [](const Kernel::Point_3&) { return false; };
  const GCD::internal::Triangle_soup united = GCD::internal::union_surface<Kernel>(parts, off_the_mesh);
  std::size_t in_a = 0, in_b = 0, of_cavity = 0;
  for (const auto& t : united.triangles) {
    const Vec3 c = GCD::internal::triangle_centroid({united.points[t[0]], united.points[t[1]], united.points[t[2]]});
    in_a += inside_box(c, a, 0.5 - 1e-9) ? 1 : 0;  // not on its own surface
    in_b += inside_box(c, b, 0.3 - 1e-9) ? 1 : 0;
    of_cavity += inside_box(c, cavity, 0.16) ? 1 : 0;
  }
  EXPECT_EQ(in_b, 0u);
  EXPECT_EQ(in_a, of_cavity);  // the cavity's wall alone, all of it
  EXPECT_EQ(of_cavity, parts[2].surface.triangles.size());
  EXPECT_EQ(united.triangles.size(),
            parts[0].surface.triangles.size() - 2 + parts[1].surface.triangles.size() - 2 + of_cavity);
  // on the mesh, every triangle is kept
  const auto on_the_mesh = [](const Kernel::Point_3&) { return true; };
  const std::size_t all = parts[0].surface.triangles.size() + parts[1].surface.triangles.size() + of_cavity;
  EXPECT_EQ(GCD::internal::union_surface<Kernel>(parts, on_the_mesh).triangles.size(), all);
}

// Between its chosen profile curves, a part whose profiles vary smoothly is nearer its
// profiles along a Catmull-Rom spline through the curves than linearly between them (the
// paper's higher-order interpolation): circles of radius 1 + 0.5 sin(pi z), z in [0, 1],
// chosen at z = 0, 0.5 and 1. Where the profiles vary linearly, the choice stays linear.
TEST(Approximation, InterpolatesProfilesAlongASplineWhereTheyVarySmoothly)
{
  GCD::internal::Sliced_part smooth = part_with_radius([](double z) { return 1. + 0.5 * std::sin(CGAL_PI * z); });
  smooth.chosen = {0, 5, 10};
  std::vector<GCD::internal::Rectified_curve> chosen;
  for (std::size_t i : smooth.chosen) chosen.push_back(smooth.curves[i]);
  const auto matched = GCD::internal::matched_curves(chosen);
  const double linear = GCD::internal::mean_profile_error(smooth, GCD::internal::curves_along(smooth, matched, false));
  const double cubic = GCD::internal::mean_profile_error(smooth, GCD::internal::curves_along(smooth, matched, true));
  EXPECT_LT(cubic, 0.5 * linear);
  // the rings follow the spline: at z = 0.2, radius 1 + 0.5 sin(0.2 pi) = 1.294
  const auto rings = GCD::internal::interpolated_rings(smooth, chosen);
  ASSERT_EQ(rings.size(), 11u);
  EXPECT_NEAR(GCD::internal::norm(GCD::internal::sub(rings[2][0], GCD::internal::ring_centre(rings[2]))),
              1. + 0.5 * std::sin(0.2 * CGAL_PI), 0.5 * (1. + 0.5 * std::sin(0.2 * CGAL_PI) - (1. + 0.5 * 0.4)));

  GCD::internal::Sliced_part cone = part_with_radius([](double z) { return 1. + 0.5 * z; });
  cone.chosen = {0, 5, 10};
  chosen.clear();
  for (std::size_t i : cone.chosen) chosen.push_back(cone.curves[i]);
  EXPECT_LT(GCD::internal::mean_profile_error(
                cone, GCD::internal::curves_along(cone, GCD::internal::matched_curves(chosen), false)),
            1e-9);
}

// Every part starts with one profile swept unchanged along it, and the budget goes where
// the parts vary: with three profiles for a tube and a cone, the tube keeps one and the
// cone gets its two ends; the tube's one profile is swept along its whole axis.
TEST(Approximation, APartKeepsOneProfileUnlessItVaries)
{
  std::vector<GCD::internal::Sliced_part> parts{part_with_radius([](double) { return 1.; }),
                                                part_with_radius([](double z) { return 1. + 0.5 * z; })};
  EXPECT_EQ(GCD::internal::choose_profiles(parts, 3), 3u);
  EXPECT_EQ(parts[0].chosen, std::vector<std::size_t>({5}));
  EXPECT_EQ(parts[1].chosen, std::vector<std::size_t>({0, 10}));
  std::vector<GCD::internal::Rectified_curve> one{parts[0].curves[5]};
  const auto rings = GCD::internal::interpolated_rings(parts[0], one);
  ASSERT_EQ(rings.size(), 11u);
  EXPECT_NEAR(rings.front()[0][2], 0., 1e-12);
  EXPECT_NEAR(rings.back()[0][2], 1., 1e-12);
  EXPECT_NEAR(GCD::internal::norm(GCD::internal::sub(rings.back()[0], GCD::internal::ring_centre(rings.back()))), 1.,
              1e-9);
  // a budget below one profile per part gets one for each
  EXPECT_EQ(GCD::internal::choose_profiles(parts, 1), 2u);
  EXPECT_EQ(parts[1].chosen, std::vector<std::size_t>({5}));
}

// For each number of profiles, the dynamic programming places them where the summed error
// of the dense profiles to their sweep is least: on a part that narrows at one point and
// swells at another, the same as the least of every placement of two to five profiles
// (both ends and those between), summed here interval by interval.
TEST(Approximation, PlacesProfilesWhereTheSummedErrorIsLeast)
{
  namespace I = GCD::internal;
  const I::Sliced_part part = part_with_radius([](double z) { return 1. + 0.6 * std::abs(z - 0.3) * std::sin(7. * z); });
  const std::size_t n = part.curves.size();
  const auto interval_error = [&part](std::size_t first, std::size_t last) {
    double sum = 0.;
    const std::size_t offset = I::best_cyclic_offset(part.curves[first], part.curves[last]);
    for (std::size_t i = first + 1; i < last; ++i)
      sum += I::profile_error(part.curves[i], I::interpolate(part.curves[first], part.curves[last], offset,
                                                             I::interpolation_parameter(part, first, last, i)));
    return sum;
  };
  const I::Profile_placements placements = I::optimal_placements(part, 5);
  ASSERT_EQ(placements.error.size(), 6u);
  for (std::size_t k = 2; k <= 5; ++k) {
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t mask = 0; mask < (std::size_t(1) << (n - 2)); ++mask) {  // which sections between the ends
      std::vector<std::size_t> chosen{0};
      for (std::size_t i = 1; i + 1 < n; ++i)
        if (mask & (std::size_t(1) << (i - 1))) chosen.push_back(i);
      chosen.push_back(n - 1);
      if (chosen.size() != k) continue;
      double error = 0.;
      for (std::size_t c = 0; c + 1 < k; ++c) error += interval_error(chosen[c], chosen[c + 1]);
      least = std::min(least, error);
    }
    EXPECT_NEAR(placements.error[k], least, 1e-12) << k << " profiles";
    ASSERT_EQ(placements.chosen[k].size(), k);
    double error = 0.;
    for (std::size_t c = 0; c + 1 < k; ++c) error += interval_error(placements.chosen[k][c], placements.chosen[k][c + 1]);
    EXPECT_NEAR(error, least, 1e-12) << k << " profiles";
  }
}

// A second profile can gain nothing alone: on a part that swells in the middle, its two
// ends describe it worse than its middle profile swept unchanged. With room for one more
// profile, it keeps its middle one and the profile is not spent (the worst-first insertion
// would give it its ends); with room for two, it takes both at once, its ends and its
// middle.
TEST(Approximation, GivesTwoProfilesAtOnceWhereOneAloneGainsNothing)
{
  namespace I = GCD::internal;
  std::vector<I::Sliced_part> parts{part_with_radius([](double) { return 1.; }),
                                    part_with_radius([](double z) { return 1. + 0.5 * std::sin(CGAL_PI * z); })};
  const I::Profile_placements swollen = I::optimal_placements(parts[1], 3);
  EXPECT_GT(swollen.error[2], swollen.error[1]);
  EXPECT_EQ(I::choose_profiles(parts, 3), 2u);
  EXPECT_EQ(parts[1].chosen, std::vector<std::size_t>({5}));
  EXPECT_EQ(I::choose_profiles(parts, 4), 4u);
  EXPECT_EQ(parts[0].chosen, std::vector<std::size_t>({5}));
  EXPECT_EQ(parts[1].chosen, std::vector<std::size_t>({0, 5, 10}));
}

// The budget goes to what is wrong all round before what is wrong at one point: swept
// with its middle profile, a tube with a spike on one section is far from that section
// at the spike alone (in Hausdorff distance, over twice as far as the cone's ends are from
// its middle), a cone is 0.15 from its ends all round; a profile more refines the cone.
TEST(Approximation, RefinesAPartWrongAllRoundBeforeOneWithASpike)
{
  std::vector<GCD::internal::Sliced_part> parts{
      part_with_radii([](double z, int k) { return std::abs(z - 0.3) < 1e-9 && k == 16 ? 1.5 : 1.; }),
      part_with_radius([](double z) { return 1. + 0.3 * z; })};
  EXPECT_GT(GCD::internal::hausdorff_distance(parts[0].curves[3], parts[0].curves[5]),
            2. * GCD::internal::hausdorff_distance(parts[1].curves[0], parts[1].curves[5]));
  EXPECT_EQ(GCD::internal::choose_profiles(parts, 3), 3u);
  EXPECT_EQ(parts[0].chosen, std::vector<std::size_t>({5}));
  EXPECT_EQ(parts[1].chosen, std::vector<std::size_t>({0, 10}));
}

// Control points placed by least squares describe a profile better than the samples they
// were chosen at: through six control points of a 2 by 1 ellipse, the curve is nearer to
// it than the polygon or the spline through those samples, by more than half.
TEST(Approximation, PlacesControlPointsWhereTheirCurveIsNearestToTheProfile)
{
  namespace I = GCD::internal;
  std::vector<I::Vec2> dense;
  for (int i = 0; i < 1024; ++i)
    dense.push_back({2. * std::cos(2. * CGAL_PI * i / 1024.), std::sin(2. * CGAL_PI * i / 1024.)});
  const I::Rectified_curve ellipse{I::resample(dense, true, 64), true};
  std::vector<I::Controlled_curve> curves{{&ellipse, {}}};
  EXPECT_EQ(I::choose_control_points(curves, 6), 6u);
  std::vector<I::Vec2> controls;
  for (std::size_t i : curves[0].controls) controls.push_back(ellipse.samples[i]);
  const I::Rectified_curve polygon{I::resample(controls, true, 64), true};
  const I::Rectified_curve spline{I::resample(I::spline_through(controls, true, 16), true, 64), true};
  const double through_samples = std::min(I::profile_error(polygon, ellipse), I::profile_error(spline, ellipse));
  const double fitted = I::profile_error(I::curve_through_controls(curves[0]), ellipse);
  EXPECT_LT(fitted, 0.5 * through_samples) << "through the samples " << through_samples;
}

// The nearest-segment search that skips runs of segments by their boxes finds the same
// minimum as one through every segment: the mean distances between curves of random
// points (zig-zags, whose nearest segments jump about) equal those of a plain search, to
// the last bit, closed and open, from one sample up to more segments than the runs cover.
TEST(Approximation, MeanDistanceEqualsASearchThroughEverySegment)
{
  namespace I = GCD::internal;
  CGAL::Random random(7);
  const auto random_curve = [&](std::size_t n, bool closed) {
    I::Rectified_curve c{{}, closed};
    for (std::size_t k = 0; k < n; ++k) c.samples.push_back({random.get_double(-1., 1.), random.get_double(-1., 1.)});
    return c;
  };
  const auto plain_mean_distance = [](const I::Rectified_curve& from, const I::Rectified_curve& to) {
    double sum = 0.;
    for (const I::Vec2& p : from.samples) {
      double minimum = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < I::polyline_segments(to); ++j)
        minimum = std::min(minimum, I::squared_distance_to_polyline_segment(p, to, j));
      sum += std::sqrt(minimum);
    }
    return sum / double(from.samples.size());
  };
  for (const bool closed : {true, false})
    for (const std::size_t n : {1u, 2u, 9u, 64u, 300u}) {
      const I::Rectified_curve from = random_curve(64, true), to = random_curve(n, closed);
      EXPECT_EQ(I::directed_mean_distance(from, to), plain_mean_distance(from, to)) << n << " samples, closed " << closed;
    }
}

// A control point on which no sample weighs has nothing to be placed by: it stays where it
// was rather than where a singular system of normal equations would put it. The samples of
// a square's first side, at parameters in [0, 1), weigh on the first two control points of
// the polygon only.
TEST(Approximation, KeepsAControlPointNoSampleWeighsOnWhereItWas)
{
  namespace I = GCD::internal;
  const std::vector<I::Vec2> corners{{0., 0.}, {1., 0.}, {1., 1.}, {0., 1.}};
  const I::Rectified_curve side{{{0., 0.1}, {0.25, 0.1}, {0.5, 0.1}, {0.75, 0.1}}, true};
  const I::Controlled_curve curve{&side, {0, 1, 2, 3}};
  const std::vector<I::Vec2> placed = I::least_squares_controls(curve, {0., 0.25, 0.5, 0.75}, false, corners);
  ASSERT_EQ(placed.size(), 4u);
  for (std::size_t a : {2u, 3u}) {
    EXPECT_EQ(placed[a][0], corners[a][0]) << "control point " << a;
    EXPECT_EQ(placed[a][1], corners[a][1]) << "control point " << a;
  }
  EXPECT_NEAR(placed[0][1], 0.1, 1e-9);
  EXPECT_NEAR(placed[1][1], 0.1, 1e-9);
}

TEST(ApproximationErrors, AreZeroForTheSameSurfaceAndTheOffsetOfAWiderOneEveryTime)
{
  namespace S = Synthetic_shapes;
  const Mesh tube = S::sweep(S::circle(0.1), S::straight_axis(Point_3(0, 0, 0), Point_3(0, 0, 1)));
  const GCD::Approximation_errors same = CGAL::measure_approximation_errors(tube, tube, error_samples);
  EXPECT_NEAR(same.hausdorff, 0., 1e-3);
  // "every time": measured again, the same; left to the optimized build, since the
  // sanitizers check the same code in the first measurement (the test took 101 s there)
#ifndef GCD_REDUCED_SUITE
  const GCD::Approximation_errors again = CGAL::measure_approximation_errors(tube, tube, error_samples);
  EXPECT_EQ(same.mean_original_to_approximation, again.mean_original_to_approximation);
#endif
  EXPECT_NEAR(same.mean_original_to_approximation, 0., 1e-6);
  EXPECT_NEAR(same.mean_approximation_to_original, 0., 1e-6);

  S::Sweep_options open;
  open.capped = false;
  const Mesh inner = S::sweep(S::circle(0.1), S::straight_axis(Point_3(0, 0, 0), Point_3(0, 0, 1)), open);
  const Mesh outer = S::sweep(S::circle(0.105), S::straight_axis(Point_3(0, 0, 0), Point_3(0, 0, 1)), open);
  const GCD::Approximation_errors wider = CGAL::measure_approximation_errors(inner, outer, error_samples);
#ifndef GCD_REDUCED_SUITE
  // the same seed, the same sample points (CGAL 5.5 draws some from its default generator)
  const GCD::Approximation_errors wider_again = CGAL::measure_approximation_errors(inner, outer, error_samples);
  EXPECT_EQ(wider.mean_original_to_approximation, wider_again.mean_original_to_approximation);
  EXPECT_EQ(wider.mean_approximation_to_original, wider_again.mean_approximation_to_original);
#endif
  const double offset = 100. * 0.005 / diagonal_of(inner);  // in percent of the diagonal
  EXPECT_NEAR(wider.hausdorff, offset, 0.05 * offset);
  EXPECT_NEAR(wider.mean_original_to_approximation, offset, 0.05 * offset);
  EXPECT_NEAR(wider.mean_approximation_to_original, offset, 0.05 * offset);
}
