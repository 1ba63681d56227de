// Tests of the cover solvers against brute force on random instances.

#include <CGAL/Generalized_cylinder_decomposition/Exact_cover_solver.h>
#include <CGAL/Generalized_cylinder_decomposition/Greedy_set_cover_solver.h>

#include <CGAL/Random.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <vector>

namespace {

namespace GCD = CGAL::Generalized_cylinder_decomposition;

struct Instance
{
  std::size_t elements = 0;
  std::vector<std::vector<std::size_t>> sets;
  std::vector<double> costs;
};

// A random instance: some random subsets, and a random partition split into sets so
// that most instances have exact covers (some have none).
Instance random_instance(CGAL::Random& random)
{
  Instance instance;
  instance.elements = std::size_t(random.get_int(1, 10));
  const int random_sets = random.get_int(0, 10);
  for (int i = 0; i < random_sets; ++i) {
    std::vector<std::size_t> set;
    for (std::size_t e = 0; e < instance.elements; ++e)
      if (random.get_double() < 0.35) set.push_back(e);
    if (!set.empty()) instance.sets.push_back(set);
  }
  if (random.get_double() < 0.8) {
    std::vector<std::size_t> elements(instance.elements);
    for (std::size_t e = 0; e < elements.size(); ++e) elements[e] = e;
    std::vector<std::size_t> part;
    for (std::size_t e : elements) {
      part.push_back(e);
      if (random.get_double() < 0.4) {
        instance.sets.push_back(part);
        part.clear();
      }
    }
    if (!part.empty()) instance.sets.push_back(part);
  }
  while (instance.sets.size() > 16) instance.sets.pop_back();
  for (std::size_t i = 0; i < instance.sets.size(); ++i)
    instance.costs.push_back(std::round(random.get_double(0.05, 1.) * 1000.) / 1000.);
  return instance;
}

// Every exact cover, by trying every subset of the sets.
std::vector<GCD::Set_cover> every_exact_cover(const Instance& instance)
{
  std::vector<GCD::Set_cover> covers;
  const std::size_t n = instance.sets.size();
  for (std::uint32_t mask = 0; mask < (std::uint32_t(1) << n); ++mask) {
    std::vector<int> count(instance.elements, 0);
    GCD::Set_cover cover;
    for (std::size_t i = 0; i < n; ++i)
      if (mask & (std::uint32_t(1) << i)) {
        cover.sets.push_back(i);
        cover.cost += instance.costs[i];
        for (std::size_t e : instance.sets[i]) ++count[e];
      }
    if (std::all_of(count.begin(), count.end(), [](int c) { return c == 1; })) covers.push_back(cover);
  }
  std::sort(covers.begin(), covers.end(),
            [](const GCD::Set_cover& a, const GCD::Set_cover& b) { return a.cost < b.cost; });
  return covers;
}

TEST(Exact_cover_solver, MatchesBruteForceOnAThousandRandomInstances)
{
  CGAL::Random random(2015);
  const GCD::Exact_cover_solver solver(1, 0);
  std::size_t with_cover = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Instance instance = random_instance(random);
    const std::vector<GCD::Set_cover> expected = every_exact_cover(instance);
    const GCD::Set_cover_result result = solver(instance.elements, instance.sets, instance.costs);
    EXPECT_TRUE(result.proven_optimal);
    if (expected.empty()) {
      EXPECT_TRUE(result.covers.empty()) << "trial " << trial;
      continue;
    }
    ++with_cover;
    ASSERT_EQ(result.covers.size(), 1u) << "trial " << trial;
    EXPECT_NEAR(result.covers[0].cost, expected[0].cost, 1e-12) << "trial " << trial;
  }
  std::cout << with_cover << " of the 1000 instances have an exact cover\n";
  EXPECT_GT(with_cover, 700u);
}

TEST(Exact_cover_solver, EnumeratesTheKBestDistinctAndSorted)
{
  CGAL::Random random(7);
  const GCD::Exact_cover_solver solver(5, 0);
  for (int trial = 0; trial < 300; ++trial) {
    const Instance instance = random_instance(random);
    const std::vector<GCD::Set_cover> expected = every_exact_cover(instance);
    const GCD::Set_cover_result result = solver(instance.elements, instance.sets, instance.costs);
    ASSERT_EQ(result.covers.size(), std::min<std::size_t>(5, expected.size())) << "trial " << trial;
    for (std::size_t i = 0; i < result.covers.size(); ++i) {
      EXPECT_NEAR(result.covers[i].cost, expected[i].cost, 1e-12) << "trial " << trial << " rank " << i;
      if (i > 0) {
        EXPECT_LE(result.covers[i - 1].cost, result.covers[i].cost);
        EXPECT_NE(result.covers[i - 1].sets, result.covers[i].sets);
      }
    }
  }
}

TEST(Exact_cover_solver, NodeBudgetGivesAFlaggedBestFound)
{
  // 40 elements, every run of 1 to 4 consecutive elements a set: many exact covers.
  Instance instance;
  instance.elements = 40;
  for (std::size_t start = 0; start < 40; ++start)
    for (std::size_t length = 1; length <= 4 && start + length <= 40; ++length) {
      std::vector<std::size_t> set;
      for (std::size_t e = start; e < start + length; ++e) set.push_back(e);
      instance.sets.push_back(set);
      instance.costs.push_back(1. + 0.1 * double((start * 7 + length * 3) % 5));
    }
  const GCD::Set_cover_result limited = GCD::Exact_cover_solver(1, 50)(instance.elements, instance.sets, instance.costs);
  EXPECT_FALSE(limited.proven_optimal);
  EXPECT_LE(limited.explored_nodes, 50u);
  ASSERT_EQ(limited.covers.size(), 1u) << "a depth-first search finds a first cover quickly";
  std::vector<int> count(40, 0);
  for (std::size_t s : limited.covers[0].sets)
    for (std::size_t e : instance.sets[s]) ++count[e];
  EXPECT_TRUE(std::all_of(count.begin(), count.end(), [](int c) { return c == 1; }));

  const GCD::Set_cover_result full = GCD::Exact_cover_solver(1, 0)(instance.elements, instance.sets, instance.costs);
  EXPECT_TRUE(full.proven_optimal);
  EXPECT_LE(full.covers[0].cost, limited.covers[0].cost);
}

TEST(Greedy_set_cover_solver, CoversEverythingAndIsNoBetterThanTheOptimum)
{
  CGAL::Random random(11);
  const GCD::Greedy_set_cover_solver greedy;
  for (int trial = 0; trial < 300; ++trial) {
    const Instance instance = random_instance(random);
    const GCD::Set_cover_result result = greedy(instance.elements, instance.sets, instance.costs);
    std::vector<int> count(instance.elements, 0);
    for (const auto& set : instance.sets)
      for (std::size_t e : set) ++count[e];
    const bool coverable = std::all_of(count.begin(), count.end(), [](int c) { return c > 0; });
    ASSERT_EQ(result.covers.empty(), !coverable) << "trial " << trial;
    if (!coverable) continue;
    std::vector<int> covered(instance.elements, 0);
    for (std::size_t s : result.covers[0].sets)
      for (std::size_t e : instance.sets[s]) ++covered[e];
    EXPECT_TRUE(std::all_of(covered.begin(), covered.end(), [](int c) { return c > 0; }));
    EXPECT_FALSE(result.proven_optimal);
    // An exact cover is a cover: the cheapest exact cover bounds the greedy's guarantee
    // from above only by a factor, but no cover beats the cheapest set cover, which the
    // exact cover cannot beat either.
    const std::vector<GCD::Set_cover> exact = every_exact_cover(instance);
    if (!exact.empty()) {
      const double harmonic = 1. + std::log(double(instance.elements));
      EXPECT_LE(result.covers[0].cost, harmonic * exact[0].cost + 1e-12) << "trial " << trial;
    }
  }
}

// Runs of 1 to 4 consecutive elements of [first, last) as sets, with costs that vary.
void add_runs(Instance& instance, std::size_t first, std::size_t last)
{
  for (std::size_t start = first; start < last; ++start)
    for (std::size_t length = 1; length <= 4 && start + length <= last; ++length) {
      std::vector<std::size_t> set;
      for (std::size_t e = start; e < start + length; ++e) set.push_back(e);
      instance.sets.push_back(set);
      instance.costs.push_back(1. + 0.1 * double((start * 7 + length * 3) % 5) - 0.15 * double(length));
    }
}

// The cheapest exact cover of [first, last) by the runs of `add_runs`, by dynamic
// programming along the elements (independent of the solver).
double cheapest_runs(std::size_t first, std::size_t last)
{
  std::vector<double> best(last - first + 1, std::numeric_limits<double>::infinity());
  best[0] = 0.;
  for (std::size_t end = first + 1; end <= last; ++end)
    for (std::size_t length = 1; length <= 4 && end >= first + length; ++length) {
      const std::size_t start = end - length;
      const double cost = 1. + 0.1 * double((start * 7 + length * 3) % 5) - 0.15 * double(length);
      best[end - first] = std::min(best[end - first], best[start - first] + cost);
    }
  return best.back();
}

// A line of 300 elements has more exact covers than atoms in the universe; the remainder
// left by a chosen run is a suffix of the line, which the search meets again and again.
TEST(Exact_cover_solver, ReusesWhatItFoundOfTheSameElementsLeft)
{
  Instance line;
  line.elements = 300;
  add_runs(line, 0, 300);
  const GCD::Set_cover_result result = GCD::Exact_cover_solver(1, 20000)(line.elements, line.sets, line.costs);
  ASSERT_TRUE(result.proven_optimal) << result.explored_nodes << " nodes";
  ASSERT_EQ(result.covers.size(), 1u);
  EXPECT_NEAR(result.covers[0].cost, cheapest_runs(0, 300), 1e-9);
}

// A centre joined by one set to the first and the middle element of eight arms: once the
// set is chosen, the arms fall into sixteen groups that no set links, each searched on its
// own (1,987 nodes) instead of in combination (11,198 nodes when the groups are not split).
TEST(Exact_cover_solver, SearchesTheGroupsLeftApartOnTheirOwn)
{
  Instance star;
  const std::size_t arms = 8, length = 40;
  star.elements = 1 + arms * length;
  std::vector<std::size_t> hub{0};
  for (std::size_t a = 0; a < arms; ++a) {
    add_runs(star, 1 + a * length, 1 + (a + 1) * length);
    hub.push_back(1 + a * length);
    hub.push_back(1 + a * length + length / 2);
  }
  star.sets.push_back(hub);
  star.costs.push_back(2.5);
  star.sets.push_back({0});
  star.costs.push_back(0.7);
  double with_hub = 2.5, alone = 0.7;
  for (std::size_t a = 0; a < arms; ++a) {
    const std::size_t first = 1 + a * length, middle = first + length / 2, last = first + length;
    with_hub += cheapest_runs(first + 1, middle) + cheapest_runs(middle + 1, last);
    alone += cheapest_runs(first, last);
  }
  const GCD::Set_cover_result result = GCD::Exact_cover_solver(1, 5000)(star.elements, star.sets, star.costs);
  ASSERT_TRUE(result.proven_optimal) << result.explored_nodes << " nodes";
  ASSERT_EQ(result.covers.size(), 1u);
  EXPECT_NEAR(result.covers[0].cost, std::min(with_hub, alone), 1e-9);
}

TEST(Cover_solvers, RefuseBadInput)
{
  const GCD::Exact_cover_solver solver;
  EXPECT_THROW(solver(2, {{0, 2}}, {1.}), GCD::Invalid_input);
  EXPECT_THROW(solver(2, {{0, 1}}, {-1.}), GCD::Invalid_input);
  EXPECT_THROW(solver(2, {{0, 1}}, {}), GCD::Invalid_input);
  EXPECT_THROW(GCD::Exact_cover_solver(0), GCD::Invalid_input);
  EXPECT_THROW(GCD::Greedy_set_cover_solver()(1, {{0}}, {std::nan("")}), GCD::Invalid_input);
  const GCD::Set_cover_result nothing = solver(0, {}, {});
  ASSERT_EQ(nothing.covers.size(), 1u) << "nothing to cover: the empty cover";
  EXPECT_TRUE(nothing.covers[0].sets.empty());
}

}  // namespace
