// Tests of the local generalized cylinders: samples, ROSA axes, and the local
// cylinders built on them, on shapes whose axes are known.

#include "Synthetic_shapes.h"

#include <CGAL/Generalized_cylinder_decomposition/Cylindricity_measure.h>
#include <CGAL/Generalized_cylinder_decomposition/Profile_slicer.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/4_local_cylinders/local_cylinders.h>
#include <CGAL/Generalized_cylinder_decomposition/internal/3_sampling/surface_samples.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/transform.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <random>
#include <vector>

namespace {

namespace GCD = CGAL::Generalized_cylinder_decomposition;
namespace GI = CGAL::Generalized_cylinder_decomposition::internal;
using Synthetic_shapes::Kernel;
using Synthetic_shapes::Mesh;
using Point_3 = Kernel::Point_3;
using Vector_3 = Kernel::Vector_3;
using Slicer = GCD::Profile_slicer<Mesh>;
using Measure = GCD::Cylindricity_measure<Kernel>;
using Sample = GI::Surface_sample<Mesh::Face_index>;
using Cylinder = GI::Local_cylinder<Measure::Evaluation, Mesh::Face_index>;

constexpr double pi = 3.14159265358979323846;

double bounding_box_diagonal(const Mesh& mesh)
{
  const CGAL::Bbox_3 b = CGAL::Polygon_mesh_processing::bbox(mesh);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

struct Stage
{
  std::vector<Sample> samples;
  std::vector<Cylinder> cylinders;
};

template <class ConcurrencyTag = CGAL::Sequential_tag>
Stage run_stage(const Mesh& mesh, std::size_t samples, unsigned int seed = 1,
                const GI::Local_cylinder_parameters& parameters = GI::Local_cylinder_parameters())
{
  const Slicer slicer(mesh);
  Stage stage;
  stage.samples = GI::sample_surface(mesh, mesh.points(), samples, seed);
  stage.cylinders =
      GI::local_cylinders<ConcurrencyTag>(slicer, Measure(), stage.samples, bounding_box_diagonal(mesh), parameters);
  return stage;
}

double angle_degrees(const GI::Vec3& a, const GI::Vec3& b)
{
  const double c = std::min(1., std::abs(GI::dot(GI::normalized(a), GI::normalized(b))));
  return std::acos(c) * 180. / pi;
}

std::vector<const Cylinder*> cylinders_of(const Stage& stage, std::size_t sample)
{
  std::vector<const Cylinder*> result;
  for (const Cylinder& c : stage.cylinders)
    if (c.sample == sample) result.push_back(&c);
  return result;
}

double median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values.empty() ? 0. : values[values.size() / 2];
}

TEST(Surface_samples, AreDeterministicSpreadAndOnTheirFaces)
{
  const Mesh mesh = Synthetic_shapes::four_legged_animal().mesh;
  const auto a = GI::sample_surface(mesh, mesh.points(), 500, 7);
  const auto b = GI::sample_surface(mesh, mesh.points(), 500, 7);
  const auto c = GI::sample_surface(mesh, mesh.points(), 500, 8);
  ASSERT_EQ(a.size(), 500u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].point, b[i].point);
    EXPECT_EQ(a[i].face, b[i].face);
  }
  EXPECT_NE(a[0].point, c[0].point) << "another seed gives other samples";

  for (const Sample& s : a) {
    const auto p = GI::face_points(s.face, mesh, mesh.points());
    GI::Vec3 q{0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(s.barycentric[k], 0.);
      q = GI::add(q, GI::scale(p[k], s.barycentric[k]));
    }
    EXPECT_NEAR(s.barycentric[0] + s.barycentric[1] + s.barycentric[2], 1., 1e-12);
    EXPECT_LT(GI::norm(GI::sub(q, s.point)), 1e-12);
    EXPECT_NEAR(GI::norm(s.normal), 1., 1e-12);
    EXPECT_NEAR(GI::dot(s.normal, GI::triangle_normal(p)), 1., 1e-12);
  }

  // Blue noise: the closest two samples are far apart compared with plain random
  // samples (the first 500 candidates, which are uniform by area).
  const auto closest_pair = [](const std::vector<Sample>& samples) {
    double best = 1e300;
    for (std::size_t i = 0; i < samples.size(); ++i)
      for (std::size_t j = i + 1; j < samples.size(); ++j)
        best = std::min(best, GI::norm(GI::sub(samples[i].point, samples[j].point)));
    return best;
  };
  const auto random = GI::sample_surface(mesh, mesh.points(), 500, 7, 1);  // one candidate each: no selection
  const double spread = closest_pair(a), unspread = closest_pair(random);
  std::cout << "closest samples: " << spread << " (farthest-point), " << unspread << " (random)\n";
  EXPECT_GT(spread, 5. * unspread);
}

// Where a face's halfedge loop starts is the data structure's choice (copy_face_graph
// does not keep it), not the shape's: the samples and the local cylinders must not
// change with it, to the last bit.
TEST(Local_cylinders, DoNotDependOnWhereEachFaceLoopStarts)
{
  const Mesh mesh = Synthetic_shapes::t_junction().mesh;
  Mesh turned = mesh;
  std::size_t i = 0;
  for (auto f : faces(turned)) {
    const auto h = halfedge(f, turned);
    set_halfedge(f, i % 3 == 0 ? h : i % 3 == 1 ? next(h, turned) : prev(h, turned), turned);
    ++i;
  }
  const Stage a = run_stage(mesh, 200), b = run_stage(turned, 200);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    EXPECT_EQ(a.samples[k].point, b.samples[k].point) << "sample " << k;
    EXPECT_EQ(a.samples[k].face, b.samples[k].face) << "sample " << k;
  }
  ASSERT_EQ(a.cylinders.size(), b.cylinders.size());
  for (std::size_t k = 0; k < a.cylinders.size(); ++k) {
    EXPECT_EQ(a.cylinders[k].sample, b.cylinders[k].sample);
    EXPECT_EQ(a.cylinders[k].evaluation.cylindricity, b.cylinders[k].evaluation.cylindricity);
    EXPECT_EQ(a.cylinders[k].faces, b.cylinders[k].faces);
  }
}

TEST(Local_cylinders, StraightCylindersInSeveralOrientations)
{
  const std::vector<Vector_3> axes = {Vector_3(0, 0, 1), Vector_3(1, 1, 1), Vector_3(1, -2, 0.5)};
  for (const Vector_3& axis : axes) {
    // The unit tube along z, rotated so that its axis is `axis`.
    const Vector_3 t = axis / std::sqrt(axis.squared_length());
    Mesh mesh = Synthetic_shapes::straight_tube().mesh;
    CGAL::Polygon_mesh_processing::transform(Synthetic_shapes::rotation_from_z(axis), mesh);
    const Stage stage = run_stage(mesh, 200);
    const GI::Vec3 true_axis = GI::to_array(t);
    std::size_t checked = 0;
    double worst = 0.;
    for (std::size_t i = 0; i < stage.samples.size(); ++i) {
      const double height = GI::dot(stage.samples[i].point, true_axis);
      const double across = std::abs(GI::dot(stage.samples[i].normal, true_axis));
      if (height < 0.2 || height > 0.8 || across > 0.5) continue;  // caps and their rims
      ++checked;
      double best = 90.;
      for (const Cylinder* cylinder : cylinders_of(stage, i))
        best = std::min(best, angle_degrees(cylinder->direction, true_axis));
      EXPECT_LT(best, 1.) << "sample " << i << " of the tube along " << axis;
      worst = std::max(worst, best);
    }
    std::cout << "tube along " << axis << ": " << checked << " samples away from the caps, worst axis error "
              << worst << " degrees\n";
    EXPECT_GT(checked, 50u);
  }
}

// The median angle between each local cylinder and the tangent of the true axis at the
// axis point nearest to it.
double median_axis_error(const Stage& stage, const std::function<Point_3(double)>& axis_curve)
{
  std::vector<GI::Vec3> points, tangents;
  for (int i = 0; i <= 2000; ++i) {
    const double t = i / 2000.;
    points.push_back(GI::to_array(axis_curve(t)));
    tangents.push_back(GI::normalized(GI::sub(GI::to_array(axis_curve(std::min(1., t + 1e-4))),
                                              GI::to_array(axis_curve(std::max(0., t - 1e-4))))));
  }
  std::vector<double> errors;
  for (const Cylinder& cylinder : stage.cylinders) {
    std::size_t nearest = 0;
    for (std::size_t i = 1; i < points.size(); ++i)
      if (GI::norm(GI::sub(points[i], cylinder.axis_point)) < GI::norm(GI::sub(points[nearest], cylinder.axis_point)))
        nearest = i;
    errors.push_back(angle_degrees(cylinder.direction, tangents[nearest]));
  }
  return median(errors);
}

TEST(Local_cylinders, FollowCurvedAxes)
{
  const Stage torus = run_stage(Synthetic_shapes::quarter_torus().mesh, 300);
  const double torus_error = median_axis_error(torus, [](double t) {
    return Point_3(0.5 * std::cos(t * pi / 2), 0.5 * std::sin(t * pi / 2), 0);
  });
  const Stage helix = run_stage(Synthetic_shapes::helix_tube().mesh, 300);
  const double helix_error = median_axis_error(helix, [](double t) {
    const double angle = 2 * pi * 1.5 * t;
    return Point_3(0.3 * std::cos(angle), 0.3 * std::sin(angle), 0.4 * 1.5 * t);
  });
  std::cout << "quarter torus: " << torus.cylinders.size() << " local cylinders, median axis error " << torus_error
            << " degrees\nhelix: " << helix.cylinders.size() << " local cylinders, median axis error " << helix_error
            << " degrees\n";
  EXPECT_GT(torus.cylinders.size(), 150u);
  EXPECT_GT(helix.cylinders.size(), 150u);
  EXPECT_LT(torus_error, 2.);
  EXPECT_LT(helix_error, 2.);
}

TEST(Local_cylinders, FlatPartKeepsBothInPlaneDirections)
{
  const Mesh mesh = Synthetic_shapes::flat_box().mesh;  // 1 x 0.6 x 0.05
  const Stage stage = run_stage(mesh, 200);
  // The sample nearest the middle of the top face.
  std::size_t middle = 0;
  for (std::size_t i = 1; i < stage.samples.size(); ++i)
    if (GI::norm(GI::sub(stage.samples[i].point, {0, 0, 0.05})) <
        GI::norm(GI::sub(stage.samples[middle].point, {0, 0, 0.05})))
      middle = i;
  bool along_x = false, along_y = false;
  for (const Cylinder* cylinder : cylinders_of(stage, middle)) {
    along_x = along_x || angle_degrees(cylinder->direction, {1, 0, 0}) < 5.;
    along_y = along_y || angle_degrees(cylinder->direction, {0, 1, 0}) < 5.;
  }
  EXPECT_TRUE(along_x);
  EXPECT_TRUE(along_y);
}

TEST(Local_cylinders, LowerThresholdNeverGivesMore)
{
  const Mesh mesh = Synthetic_shapes::t_junction().mesh;
  std::size_t previous = 0;
  for (double tau : {0.12, 0.15, 0.25}) {
    GI::Local_cylinder_parameters parameters;
    parameters.cylindricity_threshold = tau;
    const std::size_t count = run_stage(mesh, 200, 1, parameters).cylinders.size();
    std::cout << "tau " << tau << ": " << count << " local cylinders\n";
    EXPECT_GE(count, previous);
    previous = count;
  }
}

TEST(Local_cylinders, JunctionCentresHaveFewLocalCylinders)
{
  for (const Synthetic_shapes::Labeled_shape& shape : {Synthetic_shapes::t_junction(), Synthetic_shapes::x_junction()}) {
    const Stage stage = run_stage(shape.mesh, 500);
    std::size_t near_centre = 0, without = 0;
    for (std::size_t i = 0; i < stage.samples.size(); ++i) {
      if (GI::norm(stage.samples[i].point) > 0.13) continue;
      ++near_centre;
      without += cylinders_of(stage, i).empty();
    }
    std::cout << shape.name << ": " << without << " of the " << near_centre
              << " samples around the centre have no local cylinder\n";
    ASSERT_GT(near_centre, 5u);
    EXPECT_GT(double(without), 0.5 * double(near_centre)) << shape.name;
  }
}

#ifdef CGAL_LINKED_WITH_TBB
TEST(Local_cylinders, SameResultWithOneThreadAndTwo)
{
  const Mesh mesh = Synthetic_shapes::four_legged_animal().mesh;
  const auto run_with = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    return run_stage<CGAL::Parallel_tag>(mesh, 300);
  };
  const Stage one = run_with(1), two = run_with(2);
  ASSERT_EQ(one.cylinders.size(), two.cylinders.size());
  for (std::size_t i = 0; i < one.cylinders.size(); ++i) {
    EXPECT_EQ(one.cylinders[i].sample, two.cylinders[i].sample);
    EXPECT_EQ(one.cylinders[i].direction, two.cylinders[i].direction);
    EXPECT_EQ(one.cylinders[i].evaluation.cylindricity, two.cylinders[i].evaluation.cylindricity);
    EXPECT_EQ(one.cylinders[i].faces, two.cylinders[i].faces);
  }
}
#endif

}  // namespace

// A local cylinder covers the sheet between its consecutive profiles, not what the same
// planes cross beside it: two unit circles 0.3 apart along z, and points on the sheet,
// on a handle sticking out of it, and past the last plane.
TEST(Local_cylinders, CoverIsTheSheetBetweenProfilesNotATube)
{
  using Profile = Slicer::Profile;
  std::vector<Profile> profiles(2);
  for (std::size_t j = 0; j < 2; ++j)
    for (int k = 0; k < 64; ++k) {
      const double angle = 2. * 3.14159265358979323846 * k / 64.;
      profiles[j].points.push_back(Point_3(std::cos(angle), std::sin(angle), 0.3 * double(j)));
    }
  const std::vector<GI::Vec3> axis_points{{0., 0., 0.}, {0., 0., 0.3}};
  const GI::Cover_region<Profile> sheet(profiles, axis_points, 1.5, true, 1.);
  const GI::Cover_region<Profile> tube(profiles, axis_points, 1.5, false, 1.);
  const GI::Vec3 on_sheet{0., 1., 0.15}, on_handle{0., 1.45, 0.15}, past_the_end{0., 1., 0.35};
  EXPECT_TRUE(sheet.contains(on_sheet));
  EXPECT_FALSE(sheet.contains(on_handle));
  EXPECT_FALSE(sheet.contains(past_the_end));
  EXPECT_TRUE(tube.contains(on_sheet));
  EXPECT_TRUE(tube.contains(on_handle)) << "the tube cover takes in what lies beside the cylinder";
  EXPECT_FALSE(tube.contains(past_the_end));
}

// The sheet test passes over runs of profile points whose bounding box is out of reach;
// it must answer as a test of every point does. Two wobbly profiles of 150 points (ten
// runs), and points scattered around them, some exactly at the reach of a profile point.
TEST(Local_cylinders, SheetTestAnswersAsEveryPointTested)
{
  using Profile = Slicer::Profile;
  std::vector<Profile> profiles(2);
  std::vector<std::vector<GI::Vec3>> points(2);
  for (std::size_t j = 0; j < 2; ++j)
    for (int k = 0; k < 150; ++k) {
      const double angle = 2. * pi * k / 150.;
      const double radius = 1. + 0.3 * std::sin(5. * angle + double(j));
      const GI::Vec3 p{radius * std::cos(angle), radius * std::sin(angle), 0.5 * double(j) + 0.05 * std::cos(3. * angle)};
      profiles[j].points.push_back(Point_3(p[0], p[1], p[2]));
      points[j].push_back(p);
    }
  const std::vector<GI::Vec3> axis_points{{0., 0., 0.}, {0., 0., 0.5}};
  // lengths of exact binary fractions, so that the region's reach is this one to the bit
  const double sheet_distance = 0.25, reach = sheet_distance * 0.5;
  const GI::Cover_region<Profile> sheet(profiles, axis_points, 1.5, true, sheet_distance);
  const auto every_point = [&](const GI::Vec3& c) {
    if (!(c[2] >= 0. && c[2] <= 0.5)) return false;
    for (const auto& profile : points)
      for (const GI::Vec3& p : profile) {
        const GI::Vec3 d = GI::sub(c, p);
        if (GI::dot(d, d) <= reach * reach) return true;
      }
    return false;
  };
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5), height(0., 0.5);
  std::vector<GI::Vec3> probes;
  for (int i = 0; i < 4000; ++i) probes.push_back({coordinate(random), coordinate(random), height(random)});
  for (std::size_t k = 0; k < 150; k += 7) {
    const GI::Vec3& p = points[0][k];
    probes.push_back({p[0] + reach, p[1], std::max(p[2], 0.)});
    probes.push_back({p[0], p[1] - reach, std::max(p[2], 0.)});
  }
  std::size_t inside = 0;
  for (const GI::Vec3& c : probes) {
    const bool expected = every_point(c);
    ASSERT_EQ(sheet.contains(c), expected) << c[0] << " " << c[1] << " " << c[2];
    inside += expected;
  }
  EXPECT_GT(inside, 100u) << "the probes must find the sheet often for the test to say something";
  EXPECT_LT(inside, probes.size() - 100u);
}
