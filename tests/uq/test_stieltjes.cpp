// The discretised Stieltjes path against closed forms on classical pdfs, and its failure modes.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "../support/rejected_field.hpp"
#include "acda/error.hpp"
#include "acda/uq/distributions.hpp"
#include "acda/uq/gauss_rule.hpp"
#include "acda/uq/stieltjes.hpp"

namespace acda::uq {
namespace {

void expect_same_recurrence(const RecurrenceCoefficients& computed, const RecurrenceCoefficients& closed,
                            double scale, double tolerance) {
  ASSERT_EQ(computed.size(), closed.size());
  for (Eigen::Index k = 0; k < closed.size(); ++k) {
    EXPECT_NEAR(computed.alpha[k], closed.alpha[k], tolerance * scale) << "alpha_" << k;
    EXPECT_NEAR(computed.beta[k], closed.beta[k], tolerance * closed.beta[k]) << "beta_" << k;
  }
}

TEST(DiscretisedStieltjes, ReproducesHermiteOnANormalPdfGivenAsAFunction) {
  // N(0, 1e-3^2) as an unnormalised function on [-1, 1]: the case OpenTURNS needs 1.1 s for at 32 points.
  const double sigma = 1e-3;
  auto pdf = [sigma](double x) { return std::exp(-0.5 * x * x / (sigma * sigma)); };
  StieltjesSummary summary;
  const RecurrenceCoefficients computed = discretised_stieltjes(pdf, -1.0, 1.0, 32, {}, &summary);
  EXPECT_TRUE(summary.converged) << summary.report();
  expect_same_recurrence(computed, affine_image(hermite_recurrence(32), 0.0, sigma), sigma, 1e-12);
}

TEST(DiscretisedStieltjes, ReproducesJacobiOnABetaPdfGivenAsAFunction) {
  const Beta beta(2.0, 3.5);
  const PdfOnInterval tabulated([](double t) { return t * std::pow(1.0 - t, 2.5); }, 0.0, 1.0, "beta-shaped");
  StieltjesSummary summary;
  expect_same_recurrence(tabulated.recurrence(12, summary), beta.recurrence(12), 1.0, 1e-12);
  EXPECT_TRUE(summary.converged) << summary.report();
  EXPECT_NEAR(tabulated.mean(), beta.mean(), 1e-14);
  EXPECT_NEAR(tabulated.variance(), beta.variance(), 1e-14);
  for (double p : {1e-6, 0.1, 0.5, 0.9, 0.999})
    EXPECT_NEAR(tabulated.quantile(p), beta.quantile(p), 1e-12) << p;
}

TEST(DiscretisedStieltjes, TruncatedNormalFarFromItsBoundsIsTheNormal) {
  const TruncatedNormal wide(12.5, 1.5, -100.0, 100.0);
  expect_same_recurrence(wide.recurrence(10), Normal(12.5, 1.5).recurrence(10), 12.5, 1e-12);
}

TEST(DiscretisedStieltjes, GaussRuleOfATruncatedNormalIntegratesItsMoments) {
  // Half-normal: E[X] = sqrt(2/pi), E[X^2] = 1, E[X^3] = 2 sqrt(2/pi).
  const TruncatedNormal half(0.0, 1.0, 0.0, std::numeric_limits<double>::infinity());
  const GaussRule rule = gauss_rule(half, 2);
  const double c = std::sqrt(2.0 / M_PI);
  EXPECT_NEAR(rule.weights.dot(rule.nodes), c, 1e-13);
  EXPECT_NEAR(rule.weights.dot(rule.nodes.array().square().matrix()), 1.0, 1e-13);
  EXPECT_NEAR(rule.weights.dot(rule.nodes.array().cube().matrix()), 2.0 * c, 1e-13);
}

TEST(DiscretisedStieltjes, TruncatedNormalFarFromZeroKeepsTheDigitsOfItsWidth) {
  // N(1e8, 3^2) on 1e8 +- 5: in x itself the nodes round to 1e-8 of 10, and the panels never resolve.
  // Symmetric: alpha_0 = the mean 1e8, beta_1 = the variance 9 (1 - 2 b phi(b) / (2 Phi(b) - 1)) at
  // b = 5/3, and every alpha_k = 1e8.
  const double b = 5.0 / 3.0, phi = std::exp(-0.5 * b * b) / std::sqrt(2.0 * M_PI);
  const double variance = 9.0 * (1.0 - 2.0 * b * phi / std::erf(b / std::sqrt(2.0)));
  const RecurrenceCoefficients r = TruncatedNormal(1e8, 3.0, 1e8 - 5.0, 1e8 + 5.0).recurrence(5);
  for (Eigen::Index k = 0; k < r.size(); ++k)
    EXPECT_DOUBLE_EQ(r.alpha[k], 1e8) << "alpha_" << k;
  EXPECT_NEAR(r.beta[1], variance, 1e-12 * variance);
}

TEST(DiscretisedStieltjes, TruncatedNormalOnANarrowIntervalFarFromTheMeanIsUniform) {
  // N(6, 1) on [0, 1e-15]: the density changes by 6e-15 across, so this is uniform: alpha_0 = 5e-16,
  // beta_1 = 1e-30 / 12. Standardised, the interval would be one rounding step of -6 wide.
  const RecurrenceCoefficients r = TruncatedNormal(6.0, 1.0, 0.0, 1e-15).recurrence(3);
  EXPECT_NEAR(r.alpha[0], 5e-16, 1e-13 * 5e-16);
  EXPECT_NEAR(r.beta[1], 1e-30 / 12.0, 1e-12 * 1e-30 / 12.0);
}

TEST(DiscretisedStieltjes, TruncatedNormalInItsFarTailIsTheInverseMillsRatio) {
  // X ~ N(0, 1) given X > 30: E[X] = phi(30) / Q(30), with Q(30) near 1e-198. The procedure stops when
  // the coefficients change by 1e-13 of (|alpha| + spread): 1e-12 of the mean allows for that.
  const TruncatedNormal tail(0.0, 1.0, 30.0, std::numeric_limits<double>::infinity());
  const GaussRule rule = gauss_rule(tail, 4);
  const double mills = std::exp(-450.0) / std::sqrt(2.0 * M_PI) / (0.5 * std::erfc(30.0 / std::sqrt(2.0)));
  EXPECT_NEAR(rule.weights.dot(rule.nodes), mills, 1e-12 * mills);
  EXPECT_GE(rule.nodes.minCoeff(), 30.0);
}

TEST(DiscretisedStieltjes, StopsRefiningAtTheNodeCapAndSaysSo) {
  // The same narrow normal given in x: its masses carry rounding noise of 1e-10, so adaptation fills
  // max_panels and every halving after would double the memory.
  auto pdf = [](double x) { return std::exp(-0.5 * (x - 1e8) * (x - 1e8) / 9.0); };
  StieltjesOptions options;
  options.max_panels = 1024;
  options.max_nodes = 1 << 14;
  StieltjesSummary summary;
  discretised_stieltjes(pdf, 1e8 - 5.0, 1e8 + 5.0, 5, options, &summary);
  EXPECT_TRUE(summary.capped) << summary.report();
  EXPECT_FALSE(summary.converged);
  EXPECT_EQ(summary.refinements, 0);
  EXPECT_EQ(summary.discretisation_nodes, 1024 * options.nodes_per_panel);
  EXPECT_NE(summary.report().find("node cap"), std::string::npos) << summary.report();
}

TEST(DiscretisedStieltjes, RejectsAPdfWithNoMass) {
  EXPECT_THROW(discretised_stieltjes([](double) { return 0.0; }, 0.0, 1.0, 3), InvalidArgument);
  // Mass so small it underflows: exp(-x^2 / 2) far out in the tail.
  EXPECT_THROW(PdfOnInterval([](double x) { return std::exp(-0.5 * x * x); }, 40.0, 41.0), InvalidArgument);
}

TEST(DiscretisedStieltjes, RejectsANegativeOrNonFinitePdf) {
  EXPECT_THROW(discretised_stieltjes([](double x) { return x - 0.5; }, 0.0, 1.0, 3), InvalidArgument);
  EXPECT_THROW(discretised_stieltjes([](double x) { return 1.0 / x; }, -1.0, 1.0, 3), InvalidArgument);
}

TEST(DiscretisedStieltjes, RejectsMorePointsThanADiscreteMeasureHas) {
  DiscreteMeasure three{Eigen::Vector3d(0.0, 1.0, 2.0), Eigen::Vector3d(1.0, 2.0, 1.0), {}};
  EXPECT_NO_THROW(stieltjes(three, 3));
  EXPECT_THROW(stieltjes(three, 4), InvalidArgument);
}

TEST(DiscretisedStieltjes, SaysWhenItDidNotConverge) {
  StieltjesOptions coarse;
  coarse.initial_panels = 1;
  coarse.nodes_per_panel = 2;
  coarse.max_panels = 1;
  coarse.max_refinements = 1;
  StieltjesSummary summary;
  discretised_stieltjes([](double x) { return std::exp(-50.0 * x * x); }, -1.0, 1.0, 8, coarse, &summary);
  EXPECT_FALSE(summary.converged);
  EXPECT_GT(summary.last_change, coarse.tolerance);
  EXPECT_NE(summary.report().find("NOT converged"), std::string::npos);
}

TEST(DiscretisedStieltjes, StopsAtTheRoundingFloorAndSaysSo) {
  // 128 points of N(0, 1e-3^2) on [-1, 1]: changes stall near 1e-12, above the 1e-13 tolerance.
  auto pdf = [](double x) { return std::exp(-0.5 * x * x / 1e-6); };
  StieltjesSummary summary;
  const RecurrenceCoefficients computed = discretised_stieltjes(pdf, -1.0, 1.0, 128, {}, &summary);
  EXPECT_FALSE(summary.converged);
  EXPECT_TRUE(summary.stagnated) << summary.report();
  EXPECT_LT(summary.refinements, StieltjesOptions{}.max_refinements);
  expect_same_recurrence(computed, affine_image(hermite_recurrence(128), 0.0, 1e-3), 1e-3, 1e-10);
}

TEST(DiscretisedStieltjes, OptionsAreValidatedNamingTheField) {
  StieltjesOptions bad;
  bad.nodes_per_panel = 1;
  EXPECT_EQ(testing_support::rejected_field([&] { bad.validate(); }), "stieltjes.nodes_per_panel");
  StieltjesOptions few_nodes;
  few_nodes.max_nodes = 1000;
  EXPECT_EQ(testing_support::rejected_field([&] { few_nodes.validate(); }), "stieltjes.max_nodes");
}

}  // namespace
}  // namespace acda::uq
