#include "acda/sim/paired_verdict.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "acda/error.hpp"

namespace acda::sim {
namespace {

// Two-sided 95 % Student-t quantiles t_{0.975, nu} from the published table (e.g. NIST/SEMATECH e-Handbook,
// 1.3.6.7.2).
constexpr double kT975Df4 = 2.776445, kT975Df8 = 2.306004, kT975Df9 = 2.262157;

/// second[r] = 0, so that first holds the differences.
PairedVerdict judge_differences(const std::vector<double>& differences, ClaimDirection direction) {
  const std::vector<double> zeros(differences.size(), 0.0);
  return judge_paired(differences, zeros, direction);
}

TEST(PairedVerdict, AClearWinHoldsWithTheStudentInterval) {
  // first is below second by 1 +- 0.2 on every realisation: mean -1, sd sqrt(0.025).
  const std::vector<double> second = {5.0, 6.0, 7.0, 8.0, 9.0};
  const std::vector<double> first = {3.8, 4.9, 6.0, 7.1, 8.2};
  const PairedVerdict v = judge_paired(first, second, ClaimDirection::kFirstSmaller);
  const double half_width = kT975Df4 * std::sqrt(0.025) / std::sqrt(5.0);
  EXPECT_EQ(v.verdict, Verdict::kHolds);
  EXPECT_EQ(v.realizations, 5);
  EXPECT_NEAR(v.mean_difference, -1.0, 1e-12);
  EXPECT_NEAR(v.standard_deviation, std::sqrt(0.025), 1e-12);
  EXPECT_NEAR(v.interval_low, -1.0 - half_width, 1e-6);
  EXPECT_NEAR(v.interval_high, -1.0 + half_width, 1e-6);
  EXPECT_LE(v.realizations_to_resolve, 5);
}

TEST(PairedVerdict, AClearLossIsReversedWhicheverWayTheClaimIsWritten) {
  const std::vector<double> differences = {0.8, 0.9, 1.0, 1.1, 1.2};
  EXPECT_EQ(judge_differences(differences, ClaimDirection::kFirstSmaller).verdict, Verdict::kReversed);
  EXPECT_EQ(judge_differences(differences, ClaimDirection::kFirstLarger).verdict, Verdict::kHolds);
  const std::vector<double> negated = {-0.8, -0.9, -1.0, -1.1, -1.2};
  EXPECT_EQ(judge_differences(negated, ClaimDirection::kFirstLarger).verdict, Verdict::kReversed);
}

TEST(PairedVerdict, ATieIsNotResolvedAndNoCountResolvesIt) {
  const PairedVerdict v = judge_differences({-1.0, 1.0, -1.0, 1.0, -0.5, 0.5}, ClaimDirection::kFirstSmaller);
  EXPECT_EQ(v.verdict, Verdict::kNotResolved);
  EXPECT_EQ(v.mean_difference, 0.0);
  EXPECT_LT(v.interval_low, 0.0);
  EXPECT_GT(v.interval_high, 0.0);
  EXPECT_EQ(v.realizations_to_resolve, 0);
}

TEST(PairedVerdict, TheResolvingCountIsTheFirstWhereTheTableQuantileFits) {
  // Mean 0.74, sd 1 (two values 0.74 -+ 1/sqrt 2): t_{0.975,8} / 3 = 0.769 > 0.74 but
  // t_{0.975,9} / sqrt(10) = 0.715 < 0.74, so 10 realisations resolve it and 9 do not.
  ASSERT_GT(kT975Df8 / 3.0, 0.74);
  ASSERT_LT(kT975Df9 / std::sqrt(10.0), 0.74);
  const double a = 1.0 / std::sqrt(2.0);
  const PairedVerdict v = judge_differences({0.74 - a, 0.74 + a}, ClaimDirection::kFirstLarger);
  EXPECT_NEAR(v.standard_deviation, 1.0, 1e-12);
  EXPECT_EQ(v.verdict, Verdict::kNotResolved);
  EXPECT_EQ(v.realizations_to_resolve, 10);
}

TEST(PairedVerdict, TheResolvingCountGrowsAsTheInverseSquareOfTheEffect) {
  // For a small effect the t quantile is the normal's 1.959964: n ~ (1.96 s / d)^2.
  const double d = 0.01, a = 1.0 / std::sqrt(2.0);
  const PairedVerdict v = judge_differences({d - a, d + a}, ClaimDirection::kFirstLarger);
  const double normal = std::pow(1.959964 / d, 2);
  EXPECT_GT(static_cast<double>(v.realizations_to_resolve), normal);
  EXPECT_LT(static_cast<double>(v.realizations_to_resolve), normal + 10.0);
}

TEST(PairedVerdict, NoSpreadResolvesAtTwoRealisations) {
  const PairedVerdict v = judge_differences({0.5, 0.5, 0.5}, ClaimDirection::kFirstLarger);
  EXPECT_EQ(v.verdict, Verdict::kHolds);
  EXPECT_EQ(v.interval_low, 0.5);
  EXPECT_EQ(v.realizations_to_resolve, 2);
}

TEST(PairedVerdict, OneRealisationResolvesNothing) {
  const PairedVerdict v = judge_differences({-3.0}, ClaimDirection::kFirstSmaller);
  EXPECT_EQ(v.verdict, Verdict::kNotResolved);
  EXPECT_EQ(v.interval_low, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(v.interval_high, std::numeric_limits<double>::infinity());
  EXPECT_EQ(v.realizations_to_resolve, 0);
}

TEST(PairedVerdict, TheIntervalCoversAZeroEffectAtItsConfidence) {
  // 4000 samples of 10 N(0, 1) differences: "not resolved" on a fraction 0.95, within 4 standard errors
  // of a binomial proportion (sqrt(0.95 * 0.05 / 4000) = 0.0034).
  std::mt19937_64 engine(20261220);
  std::normal_distribution<double> normal;
  constexpr int kTrials = 4000;
  int covered = 0;
  std::vector<double> differences(10);
  for (int t = 0; t < kTrials; ++t) {
    for (double& d : differences)
      d = normal(engine);
    covered += judge_differences(differences, ClaimDirection::kFirstSmaller).verdict == Verdict::kNotResolved;
  }
  EXPECT_NEAR(covered / static_cast<double>(kTrials), 0.95, 4.0 * std::sqrt(0.95 * 0.05 / kTrials));
}

TEST(PairedVerdict, BadSamplesAreRefused) {
  const std::vector<double> two = {1.0, 2.0}, three = {1.0, 2.0, 3.0}, none;
  const std::vector<double> with_nan = {1.0, std::nan("")};
  EXPECT_THROW(judge_paired(two, three, ClaimDirection::kFirstSmaller), InvalidArgument);
  EXPECT_THROW(judge_paired(none, none, ClaimDirection::kFirstSmaller), InvalidArgument);
  EXPECT_THROW(judge_paired(with_nan, two, ClaimDirection::kFirstSmaller), InvalidArgument);
  EXPECT_THROW(judge_paired(two, two, ClaimDirection::kFirstSmaller, 1.0), InvalidArgument);
  EXPECT_THROW(judge_paired(two, two, ClaimDirection::kFirstSmaller, std::nan("")), InvalidArgument);
}

TEST(PairedVerdict, NamesItsOutcomes) {
  EXPECT_STREQ(to_string(Verdict::kHolds), "holds");
  EXPECT_STREQ(to_string(Verdict::kReversed), "reversed");
  EXPECT_STREQ(to_string(Verdict::kNotResolved), "not resolved");
}

}  // namespace
}  // namespace acda::sim
