// Performance profiles against a hand-counted example: the fraction cheapest at tau = 1, the steps at each
// ratio, monotone in tau and ending at the fraction solved; unsolved problems and bad costs. Data profiles
// against a hand-counted example in simplex gradients (cost / (variables + 1)).
#include "acda/studies/performance_profile.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "acda/error.hpp"

namespace acda::studies {
namespace {

constexpr double kNotSolved = std::numeric_limits<double>::infinity();

TEST(PerformanceProfile, StepsAtEachRatioAndEndsAtTheFractionSolved) {
  // Problems 0..3; solver A costs 10, 20, 30, not solved; B 20, 10, 30, 40. Best: 10, 10, 30, 40.
  // Ratios A: 1, 2, 1, inf; B: 2, 1, 1, 1.
  const PerformanceProfile p = performance_profile({{10, 20, 30, kNotSolved}, {20, 10, 30, 40}});
  ASSERT_EQ(p.tau, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(p.fraction[0], (std::vector<double>{0.5, 0.75}));  // A: cheapest on 0 and 2; solves 3 of 4
  EXPECT_EQ(p.fraction[1], (std::vector<double>{0.75, 1.0}));  // B: cheapest on 1, 2, 3; solves all
}

TEST(PerformanceProfile, IsMonotoneAndAProblemNobodySolvesCountsAgainstEveryone) {
  const PerformanceProfile p =
      performance_profile({{1, 4, kNotSolved, 7}, {2, 2, kNotSolved, 1}, {3, 1, kNotSolved, kNotSolved}});
  for (const std::vector<double>& f : p.fraction) {
    for (std::size_t i = 1; i < f.size(); ++i)
      EXPECT_GE(f[i], f[i - 1]);
    EXPECT_LE(f.back(), 0.75);  // problem 2 unsolved by all
  }
  EXPECT_EQ(p.fraction[0].back(), 0.75);
  EXPECT_EQ(p.fraction[2].back(), 0.5);
  EXPECT_EQ(p.tau.front(), 1.0);
  const PerformanceProfile none = performance_profile({{kNotSolved}, {kNotSolved}});
  EXPECT_EQ(none.tau, (std::vector<double>{1.0}));
  EXPECT_EQ(none.fraction[0].front(), 0.0);
}

TEST(PerformanceProfile, BadCostsAreRefused) {
  EXPECT_THROW(performance_profile({}), InvalidArgument);
  EXPECT_THROW(performance_profile({{}}), InvalidArgument);
  EXPECT_THROW(performance_profile({{1, 2}, {1}}), InvalidArgument);
  EXPECT_THROW(performance_profile({{1, 0}}), InvalidArgument);
  EXPECT_THROW(performance_profile({{1, std::nan("")}}), InvalidArgument);
}

TEST(DataProfile, CountsTheProblemsSolvedWithinEachBudgetOfSimplexGradients) {
  // Problems of 1, 1, 3 variables (a gradient: 2, 2, 4 evaluations). A costs 4, 10, 8; B 2, not solved, 40.
  // In gradients: A 2, 5, 2; B 1, inf, 10.
  const DataProfile d = data_profile({{4, 10, 8}, {2, kNotSolved, 40}}, {1, 1, 3});
  ASSERT_EQ(d.budget, (std::vector<double>{1.0, 2.0, 5.0, 10.0}));
  EXPECT_EQ(d.fraction[0], (std::vector<double>{0.0, 2.0 / 3.0, 1.0, 1.0}));
  EXPECT_EQ(d.fraction[1], (std::vector<double>{1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0, 2.0 / 3.0}));
  const DataProfile none = data_profile({{kNotSolved}}, {2});
  EXPECT_TRUE(none.budget.empty());
}

TEST(DataProfile, BadVariablesAreRefused) {
  EXPECT_THROW(data_profile({{1, 2}}, {1}), InvalidArgument);
  EXPECT_THROW(data_profile({{1, 2}}, {1, 0}), InvalidArgument);
  EXPECT_THROW(data_profile({{1, -2}}, {1, 1}), InvalidArgument);
}

}  // namespace
}  // namespace acda::studies
