// The Princeton Segmentation Benchmark's metrics on cases computed by hand, including the
// degenerate ones the definitions name.

#include "../../benchmark/metrics/Segmentation_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace SM = Segmentation_metrics;

TEST(Rand_index, HandComputedCases)
{
  // N = 4, C(N,2) = 6: sum C(a_i,2) = 1 + 1, sum C(b_j,2) = 6, sum C(n_ij,2) = 1 + 1
  EXPECT_DOUBLE_EQ(SM::rand_index_error({0, 0, 1, 1}, {0, 0, 0, 0}), (2. + 6. - 4.) / 6.);
  EXPECT_DOUBLE_EQ(SM::rand_index_error({0, 0, 1, 1}, {7, 7, 3, 3}), 0.);  // relabelled
  EXPECT_DOUBLE_EQ(SM::rand_index_error({0, 1, 2, 3}, {0, 0, 0, 0}), 1.);  // no pair agrees
  EXPECT_DOUBLE_EQ(SM::rand_index_error({5}, {2}), 0.);                    // N < 2
  EXPECT_THROW(SM::rand_index_error({0, 1}, {0}), std::invalid_argument);
}

TEST(Hamming_distance, HandComputedCases)
{
  // I(0,0) = 2, I(1,0) = 2, A = 4: Rm = (4 - 2) / 4, Rf = (4 - (2 + 2)) / 4
  SM::Hamming h = SM::hamming_distance({0, 0, 1, 1}, {0, 0, 0, 0}, {1, 1, 1, 1});
  EXPECT_DOUBLE_EQ(h.missing_rate, 0.5);
  EXPECT_DOUBLE_EQ(h.false_alarm_rate, 0.);
  EXPECT_DOUBLE_EQ(h.distance, 0.25);
  // by area: I(0,0) = 2, I(1,0) = 4, A = 6
  h = SM::hamming_distance({0, 0, 1, 1}, {0, 0, 0, 0}, {1, 1, 1, 3});
  EXPECT_DOUBLE_EQ(h.missing_rate, 2. / 6.);
  EXPECT_DOUBLE_EQ(h.false_alarm_rate, 0.);
  // the other way round, the roles swap
  h = SM::hamming_distance({0, 0, 0, 0}, {0, 0, 1, 1}, {1, 1, 1, 1});
  EXPECT_DOUBLE_EQ(h.missing_rate, 0.);
  EXPECT_DOUBLE_EQ(h.false_alarm_rate, 0.5);
  h = SM::hamming_distance({0, 1}, {1, 0}, {0, 0});  // no area
  EXPECT_DOUBLE_EQ(h.distance, 0.);
}

TEST(Consistency_errors, HandComputedCases)
{
  // a sizes 2, 2; b sizes 3, 1. E12 = 0, 0, 1/2, 1/2; E21 = 1/3, 1/3, 2/3, 0
  const SM::Consistency c = SM::consistency_errors({0, 0, 1, 1}, {0, 0, 0, 1});
  EXPECT_DOUBLE_EQ(c.global, std::min(1., 4. / 3.) / 4.);
  EXPECT_DOUBLE_EQ(c.local, (0. + 0. + 0.5 + 0.) / 4.);
  // refinement: every a segment inside a b segment, so sum E12 = 0
  const SM::Consistency r = SM::consistency_errors({0, 0, 1, 1, 2, 2}, {0, 0, 0, 0, 1, 1});
  EXPECT_DOUBLE_EQ(r.global, 0.);
  EXPECT_DOUBLE_EQ(r.local, 0.);
}

TEST(Consistency_errors, DegenerateSegmentationsGiveZero)
{
  const SM::Consistency single = SM::consistency_errors({0, 0, 1, 1}, {4, 4, 4, 4});
  EXPECT_EQ(single.global, 0.);
  EXPECT_EQ(single.local, 0.);
  const SM::Consistency per_face = SM::consistency_errors({0, 1, 2, 3}, {0, 0, 1, 1});
  EXPECT_EQ(per_face.global, 0.);
  EXPECT_EQ(per_face.local, 0.);
}

namespace {

// A strip of three unit squares along x in the plane z = 0, two triangles each: faces
// 2k and 2k + 1 make square k. Vertices 0..3 along y = 0, 4..7 along y = 1.
SM::Indexed_mesh strip()
{
  SM::Indexed_mesh mesh;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) mesh.points.push_back({double(x), double(y), 0.});
  for (std::size_t k = 0; k < 3; ++k) {
    mesh.faces.push_back({k, k + 1, k + 5});
    mesh.faces.push_back({k, k + 5, k + 4});
  }
  return mesh;
}

}  // namespace

TEST(Cut_discrepancy, HandComputedStrip)
{
  const SM::Indexed_mesh mesh = strip();
  // cuts at x = 1 (vertices 1, 5) and at x = 2 (vertices 2, 6): each cut vertex is one
  // unit edge away from the other cut
  const SM::Labels a{0, 0, 1, 1, 1, 1}, b{0, 0, 0, 0, 1, 1};
  EXPECT_EQ(SM::cut_vertices(mesh, a), (std::vector<std::size_t>{1, 5}));
  EXPECT_EQ(SM::cut_vertices(mesh, b), (std::vector<std::size_t>{2, 6}));
  // face centroids (k + 2/3, 1/3) and (k + 1/3, 2/3), all of area 1/2, about (1.5, 0.5)
  const double radius = (std::sqrt(26.) + std::sqrt(50.) + std::sqrt(2.)) / 18.;
  EXPECT_NEAR(SM::average_radius(mesh), radius, 1e-15);
  const auto cd = SM::cut_discrepancy(mesh, a, b);
  ASSERT_TRUE(cd.has_value());
  EXPECT_DOUBLE_EQ(cd->mean_distance, 1.);
  EXPECT_NEAR(cd->value, 1. / radius, 1e-14);
  // the same cut: no discrepancy
  EXPECT_DOUBLE_EQ(SM::cut_discrepancy(mesh, a, {3, 3, 8, 8, 8, 8})->value, 0.);
}

TEST(Cut_discrepancy, BorderEdgesAreNotCuts)
{
  const SM::Indexed_mesh mesh = strip();
  // b sets square 2's lower triangle (2, 3, 7) apart: of its edges only the diagonal 2-7
  // is shared with a face of another label; 2-3 and 3-7 are on the border
  const SM::Labels a{0, 0, 1, 1, 1, 1}, b{0, 0, 0, 0, 1, 0};
  EXPECT_EQ(SM::cut_vertices(mesh, b), (std::vector<std::size_t>{2, 7}));
  const auto cd = SM::cut_discrepancy(mesh, a, b);
  ASSERT_TRUE(cd.has_value());
  // from a's cut {1, 5}: 1-2 is 1, 5-6-7 (or 5-1-2) is 2; from b's cut {2, 7}: 2-1 is 1,
  // 7-6-5 is 2 (7-6-1 along square 1's diagonal is 1 + sqrt(2))
  EXPECT_NEAR(cd->mean_distance, (1. + 2. + 1. + 2.) / 4., 1e-15);
}

TEST(Cut_discrepancy, NoCutGivesNoValue)
{
  const SM::Indexed_mesh mesh = strip();
  EXPECT_FALSE(SM::cut_discrepancy(mesh, {0, 0, 0, 0, 0, 0}, {0, 0, 1, 1, 1, 1}).has_value());
  EXPECT_FALSE(SM::cut_discrepancy(mesh, {0, 0, 1, 1, 1, 1}, {2, 2, 2, 2, 2, 2}).has_value());
}
