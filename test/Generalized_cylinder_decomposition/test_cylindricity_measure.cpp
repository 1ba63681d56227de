// Tests of the default cylindricity measure on shapes whose answer is known.

#include "Synthetic_shapes.h"

#include <CGAL/Generalized_cylinder_decomposition/Cylindricity_measure.h>
#include <CGAL/Generalized_cylinder_decomposition/Profile_slicer.h>

#include <CGAL/Polygon_mesh_processing/transform.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

namespace {

namespace GCD = CGAL::Generalized_cylinder_decomposition;
using Synthetic_shapes::Kernel;
using Synthetic_shapes::Mesh;
using Point_3 = Kernel::Point_3;
using Vector_3 = Kernel::Vector_3;
using Slicer = GCD::Profile_slicer<Mesh>;
using Measure = GCD::Cylindricity_measure<Kernel>;
using Evaluation = Measure::Evaluation;

constexpr double pi = 3.14159265358979323846;

std::vector<Point_3> straight_axis(double length = 1.)
{
  return {Point_3(0, 0, 0), Point_3(0, 0, length)};
}

// The axis of Synthetic_shapes::bent_tube(angle): an arc of length 1 from the origin,
// leaving it along +z and bending towards +x.
std::vector<Point_3> arc_axis(double angle, std::size_t points = 201)
{
  std::vector<Point_3> axis;
  for (std::size_t i = 0; i < points; ++i) {
    const double t = double(i) / double(points - 1);
    if (angle < 1e-9) {
      axis.emplace_back(0, 0, t);
      continue;
    }
    const double radius = 1. / angle, theta = angle * t;
    axis.emplace_back(radius - radius * std::cos(theta), 0, radius * std::sin(theta));
  }
  return axis;
}

Evaluation measure_shape(const Mesh& mesh, const std::vector<Point_3>& axis, const Measure& measure = Measure())
{
  const Slicer slicer(mesh);
  return measure(slicer, axis, 1.);
}

double relative_difference(double a, double b)
{
  return std::abs(a - b) / std::max(std::abs(a), std::abs(b));
}

TEST(Cylindricity_measure, StraightCylinderIsTheCheapestShape)
{
  const Evaluation e = measure_shape(Synthetic_shapes::straight_tube(64).mesh, straight_axis());
  ASSERT_TRUE(e.is_valid);
  std::cout << "straight cylinder: Es " << e.straightness << ", Ev " << e.profile_variation << "\n";
  EXPECT_EQ(e.straightness, 0.1) << "Es must be exactly C";
  EXPECT_LT(e.profile_variation, 1e-3);
  EXPECT_EQ(e.control_profile_indices, (std::vector<std::size_t>{0, e.sections.size() - 1}));
  EXPECT_EQ(e.axis_control_points, (std::vector<std::size_t>{0, 1}));
  EXPECT_GE(e.sections.size(), 90u) << "dense profiles every 0.01 along a unit axis";
  EXPECT_DOUBLE_EQ(e.cylindricity, e.straightness + e.profile_variation);
}

TEST(Cylindricity_measure, ConeNeedsNoInsertedProfile)
{
  const Evaluation e = measure_shape(Synthetic_shapes::cone().mesh, straight_axis());
  ASSERT_TRUE(e.is_valid);
  std::cout << "cone: Es " << e.straightness << ", Ev " << e.profile_variation << ", control profiles "
            << e.control_profile_indices.size() << "\n";
  ASSERT_EQ(e.control_profile_indices.size(), 2u) << "linear interpolation of the end profiles is exact";
  // Ev is the distance of the end profiles alone: radii 0.15 and 0.05.
  GCD::internal::Rectified_curve start{{}, true}, end{{}, true};
  for (const auto& q : e.rectified_control_profiles.front()) start.samples.push_back({q[0], q[1]});
  for (const auto& q : e.rectified_control_profiles.back()) end.samples.push_back({q[0], q[1]});
  EXPECT_DOUBLE_EQ(e.profile_variation, GCD::internal::hausdorff_distance(start, end));
  EXPECT_NEAR(e.profile_variation, 0.1, 1e-3);
  EXPECT_EQ(e.straightness, 0.1);
}

TEST(Cylindricity_measure, VaseNeedsControlProfiles)
{
  const Evaluation e = measure_shape(Synthetic_shapes::vase().mesh, straight_axis());
  ASSERT_TRUE(e.is_valid);
  EXPECT_GT(e.control_profile_indices.size(), 2u);
  EXPECT_EQ(e.rectified_control_profiles.size(), e.control_profile_indices.size());
  EXPECT_GT(e.profile_variation, 0.05);
}

TEST(Cylindricity_measure, StraightnessGrowsWithTheBend)
{
  double previous = 0.;
  std::cout << "bend angle, Es, Ev\n";
  for (double angle : {0., 0.5, 1., 1.5, 2., 2.5}) {
    const Evaluation e = measure_shape(Synthetic_shapes::bent_tube(angle).mesh, arc_axis(angle));
    ASSERT_TRUE(e.is_valid) << angle;
    std::cout << angle << ", " << e.straightness << ", " << e.profile_variation << "\n";
    if (angle == 0.) {
      EXPECT_EQ(e.straightness, 0.1);
    } else {
      EXPECT_GT(e.straightness, previous) << "angle " << angle;
    }
    // Bending does not change the profiles: the rectification undoes it.
    EXPECT_LT(e.profile_variation, 0.01) << "angle " << angle;
    previous = e.straightness;
  }
}

TEST(Cylindricity_measure, NonConvexStarExtrusionHasNoProfileVariation)
{
  const Evaluation e = measure_shape(Synthetic_shapes::star_extrusion().mesh, straight_axis());
  ASSERT_TRUE(e.is_valid);
  std::cout << "star extrusion: Es " << e.straightness << ", Ev " << e.profile_variation << "\n";
  EXPECT_LT(e.profile_variation, 1e-3);
  EXPECT_EQ(e.control_profile_indices.size(), 2u);
}

TEST(Cylindricity_measure, TwistCostsProfileVariation)
{
  // Linear interpolation between matched end profiles cannot follow a twist: a star
  // twisted by one tip spacing has end profiles that coincide, yet it needs control
  // profiles between them.
  Synthetic_shapes::Sweep_options options;
  options.vertices_around = 60;
  options.twist = 2. * pi / 5.;
  const Mesh twisted = Synthetic_shapes::sweep(Synthetic_shapes::star(5, 0.06, 0.15),
                                               Synthetic_shapes::straight_axis(Point_3(0, 0, 0), Point_3(0, 0, 1)),
                                               options);
  const Evaluation e = measure_shape(twisted, straight_axis());
  const Evaluation straight = measure_shape(Synthetic_shapes::star_extrusion().mesh, straight_axis());
  ASSERT_TRUE(e.is_valid && straight.is_valid);
  EXPECT_GT(e.control_profile_indices.size(), 2u);
  EXPECT_GT(e.profile_variation, straight.profile_variation + 0.05);
}

TEST(Cylindricity_measure, BestCyclicOffsetAlignsShiftedSamples)
{
  GCD::internal::Rectified_curve a{{}, true}, b{{}, true};
  for (int k = 0; k < 40; ++k) {
    const double angle = 2 * pi * k / 40;
    a.samples.push_back({(0.1 + 0.03 * std::cos(3 * angle)) * std::cos(angle),
                         (0.1 + 0.03 * std::cos(3 * angle)) * std::sin(angle)});
  }
  for (int k = 0; k < 40; ++k) b.samples.push_back(a.samples[(k + 40 - 7) % 40]);
  EXPECT_EQ(GCD::internal::best_cyclic_offset(a, b), 7u);
  EXPECT_NEAR(GCD::internal::hausdorff_distance(a, b), 0., 1e-15) << "the same curve, sampled from elsewhere";
  const GCD::internal::Rectified_curve halfway = GCD::internal::interpolate(a, b, 7, 0.5);
  EXPECT_NEAR(GCD::internal::hausdorff_distance(a, halfway), 0., 1e-15);
}

// The test of samples of the same index, which lets the profile variation skip a
// Hausdorff distance, must never pass where the distance is above its bound: star-shaped
// curves against rotated, scaled and shifted copies, open and closed, and bounds from
// far below to far above the distance.
TEST(Cylindricity_measure, SamplewiseTestBoundsTheHausdorffDistance)
{
  namespace GI = GCD::internal;
  const auto curve = [](double scale, double turn, double shift, bool closed) {
    GI::Rectified_curve c{{}, closed};
    for (int k = 0; k < 64; ++k) {
      const double angle = 2 * pi * k / 64 + turn;
      const double r = scale * (0.1 + 0.04 * std::cos(5 * angle));
      c.samples.push_back({r * std::cos(angle) + shift, r * std::sin(angle)});
    }
    return c;
  };
  std::size_t passed = 0, failed = 0;
  for (const bool closed : {true, false})
    for (int i = 0; i < 40; ++i) {
      const GI::Rectified_curve a = curve(1., 0., 0., closed);
      const GI::Rectified_curve b = curve(1. + 0.01 * i, 0.004 * i, 0.001 * (i % 7), closed);
      const double distance = GI::hausdorff_distance(a, b);
      for (const double factor : {0.5, 0.99, 1., 1.01, 2., 10.}) {
        const bool within = GI::samplewise_within(a, b, factor * distance);
        if (within) {
          EXPECT_LE(distance, factor * distance) << "curve " << i << " factor " << factor;
        }
        (within ? passed : failed) += 1;
      }
    }
  EXPECT_GT(passed, 40u);  // the test is used, not only refused
  EXPECT_GT(failed, 40u);
  EXPECT_FALSE(GI::samplewise_within(curve(1., 0., 0., true), GI::Rectified_curve{{{0., 0.}}, true}, 1.));
}

Mesh moved(const Mesh& mesh, const Synthetic_shapes::Transformation& motion)
{
  Mesh copy = mesh;
  CGAL::Polygon_mesh_processing::transform(motion, copy);
  return copy;
}

TEST(Cylindricity_measure, RigidMotionsDoNotChangeTheValue)
{
  // A rotation about (1, 2, 3) by 0.7 radians, then a translation.
  const auto motion = Synthetic_shapes::rigid_motion(Vector_3(1, 2, 3), 0.7, Vector_3(0.3, -1.2, 2.5));
  struct Case
  {
    Synthetic_shapes::Labeled_shape shape;
    std::vector<Point_3> axis;
  };
  std::vector<Case> cases;
  cases.push_back({Synthetic_shapes::bent_tube(1.5), arc_axis(1.5)});
  cases.push_back({Synthetic_shapes::vase(), straight_axis()});
  cases.push_back({Synthetic_shapes::star_extrusion(), straight_axis()});
  for (const Case& test : cases) {
    const Evaluation original = measure_shape(test.shape.mesh, test.axis);
    std::vector<Point_3> moved_axis;
    for (const Point_3& p : test.axis) moved_axis.push_back(motion.transform(p));
    const Evaluation after = measure_shape(moved(test.shape.mesh, motion), moved_axis);
    ASSERT_TRUE(original.is_valid && after.is_valid);
    std::cout << test.shape.name << ": cylindricity " << original.cylindricity << ", after a rigid motion "
              << after.cylindricity << ", relative difference "
              << relative_difference(original.cylindricity, after.cylindricity) << "\n";
    EXPECT_LT(relative_difference(original.cylindricity, after.cylindricity), 1e-6) << test.shape.name;
    EXPECT_EQ(original.control_profile_indices, after.control_profile_indices) << test.shape.name;
  }
}

TEST(Cylindricity_measure, RefiningTheMeshChangesLittle)
{
  struct Case
  {
    Synthetic_shapes::Labeled_shape coarse, fine;
    std::vector<Point_3> axis;
  };
  Synthetic_shapes::Sweep_options coarse_options, fine_options;
  coarse_options.vertices_around = 48;
  fine_options.vertices_around = 96;
  const auto vase_radius = [](double t) { return 0.14 + 0.06 * std::sin(1.5 * pi * t); };
  const auto vase_mesh = [&](const Synthetic_shapes::Sweep_options& options) {
    return Synthetic_shapes::sweep(Synthetic_shapes::circle_with_radius(vase_radius),
                                   Synthetic_shapes::straight_axis(Point_3(0, 0, 0), Point_3(0, 0, 1)), options);
  };
  std::vector<Case> cases;
  cases.push_back({Synthetic_shapes::bent_tube(1.5, 48), Synthetic_shapes::bent_tube(1.5, 96), arc_axis(1.5)});
  cases.push_back({Synthetic_shapes::single_part("vase", vase_mesh(coarse_options)),
                   Synthetic_shapes::single_part("vase", vase_mesh(fine_options)), straight_axis()});
  for (const Case& test : cases) {
    ASSERT_GT(test.fine.mesh.number_of_faces(), 3 * test.coarse.mesh.number_of_faces());
    const Evaluation coarse = measure_shape(test.coarse.mesh, test.axis);
    const Evaluation fine = measure_shape(test.fine.mesh, test.axis);
    ASSERT_TRUE(coarse.is_valid && fine.is_valid);
    std::cout << test.coarse.name << ": cylindricity " << coarse.cylindricity << " on " << test.coarse.mesh.number_of_faces()
              << " faces, " << fine.cylindricity << " on " << test.fine.mesh.number_of_faces()
              << ", relative difference " << relative_difference(coarse.cylindricity, fine.cylindricity) << "\n";
    EXPECT_LT(relative_difference(coarse.cylindricity, fine.cylindricity), 0.05) << test.coarse.name;
  }
}

TEST(Cylindricity_measure, FromProfilesAlreadyComputed)
{
  // Exact circles of a cone, given directly as sections.
  std::vector<GCD::Cross_section<Kernel>> sections;
  for (int i = 0; i <= 50; ++i) {
    const double z = i / 50., radius = 0.15 - 0.1 * z;
    GCD::Cross_section<Kernel> section{Point_3(0, 0, z), Vector_3(0, 0, 1), {}, true};
    for (int k = 0; k < 200; ++k)
      section.points.emplace_back(radius * std::cos(2 * pi * k / 200), radius * std::sin(2 * pi * k / 200), z);
    sections.push_back(section);
  }
  const Measure measure;
  const Evaluation e = measure(sections);
  ASSERT_TRUE(e.is_valid);
  EXPECT_EQ(e.control_profile_indices.size(), 2u);
  EXPECT_NEAR(e.profile_variation, 0.1, 1e-3);
  EXPECT_EQ(e.straightness, 0.1);

  // The sections a mesh evaluation cut give the same Ev when passed back.
  const Evaluation from_mesh = measure_shape(Synthetic_shapes::vase().mesh, straight_axis());
  const Evaluation again = measure(from_mesh.sections);
  EXPECT_DOUBLE_EQ(again.profile_variation, from_mesh.profile_variation);
  EXPECT_EQ(again.control_profile_indices, from_mesh.control_profile_indices);
}

// Within a bound, the measure is the same to the last bit or not valid, and it is not
// valid exactly where the cylindricity is at least the bound: on the vase, whose
// profiles need control profiles inserted, a bound between Es and the value stops the
// insertion part way.
TEST(Cylindricity_measure, WithinABoundTheSameOrNotValid)
{
  const Measure measure;
  const Evaluation full = measure_shape(Synthetic_shapes::vase().mesh, straight_axis());
  ASSERT_TRUE(full.is_valid);
  ASSERT_GT(full.control_profile_indices.size(), 2u);
  const double value = full.cylindricity;
  for (double bound : {std::nextafter(value, 2. * value), 2. * value}) {
    const Evaluation e = measure(full.sections, 1., bound);
    ASSERT_TRUE(e.is_valid) << bound;
    EXPECT_EQ(e.cylindricity, value);
    EXPECT_EQ(e.profile_variation, full.profile_variation);
    EXPECT_EQ(e.control_profile_indices, full.control_profile_indices);
    EXPECT_EQ(e.rectified_control_profiles, full.rectified_control_profiles);
    ASSERT_EQ(e.sections.size(), full.sections.size());
    for (std::size_t i = 0; i < e.sections.size(); ++i) EXPECT_EQ(e.sections[i].points, full.sections[i].points);
  }
  for (double bound : {value, 0.5 * (full.straightness + value), full.straightness, 0.}) {
    const Evaluation e = measure(full.sections, 1., bound);
    EXPECT_FALSE(e.is_valid) << bound;
    EXPECT_EQ(e.cylindricity, std::numeric_limits<double>::infinity()) << bound;
    EXPECT_TRUE(e.sections.empty()) << "a stopped measure keeps no copy of the sections";
  }
}

TEST(Cylindricity_measure, StraightnessCountsInsertedDistances)
{
  const Measure measure(0.1, 1., 0.005);
  const std::vector<Point_3> bump = {Point_3(0, 0, 0), Point_3(0.5, 0.1, 0), Point_3(1, 0, 0)};
  EXPECT_NEAR(measure.straightness(bump), 0.1 + 0.1, 1e-15);
  EXPECT_NEAR(measure.straightness(bump, 2.), 0.1 + 0.05, 1e-15) << "distances are normalized";
  const Measure long_axes(0.4, 1., 0.005);
  EXPECT_NEAR(long_axes.straightness(bump), 0.4 + 0.1, 1e-15);
  const Measure tolerant(0.1, 1., 0.2);
  EXPECT_EQ(tolerant.straightness(bump), 0.1) << "a bump under the tolerance costs nothing";
}

TEST(Cylindricity_measure, AxisOutsideTheShapeIsNotValid)
{
  const Evaluation e = measure_shape(Synthetic_shapes::straight_tube().mesh,
                                     {Point_3(1, 1, 0), Point_3(1, 1, 1)});
  EXPECT_FALSE(e.is_valid);
  EXPECT_TRUE(std::isinf(e.cylindricity));
}

TEST(Cylindricity_measure, RejectsBadParameters)
{
  EXPECT_THROW(Measure(0.1, 1., 0.), GCD::Invalid_input);
  EXPECT_THROW(Measure(-1.), GCD::Invalid_input);
  EXPECT_THROW(Measure().straightness(straight_axis(), 0.), GCD::Invalid_input);
}

}  // namespace
