#include "acda/sim/intention_study.hpp"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "acda/error.hpp"
#include "acda/uq/distributions.hpp"

namespace acda::sim {
namespace {

TEST(IntentionStudy, RowsCarryTheScenarioTruth) {
  IntentionStudyResult result;  // v ~ U[10, 15], kappa ~ N(0, 0.01^2), 0.5/s
  result.rows = intention_rows(model::MobilityModel{});
  ASSERT_EQ(result.rows.size(), kIntentionQuantities);
  EXPECT_DOUBLE_EQ(result.row(IntentionQuantity::kSpeedMean).true_value, 12.5);
  EXPECT_DOUBLE_EQ(result.row(IntentionQuantity::kSpeedVariance).true_value, 25.0 / 12.0);
  EXPECT_DOUBLE_EQ(result.row(IntentionQuantity::kCurvatureMean).true_value, 0.0);
  EXPECT_DOUBLE_EQ(result.row(IntentionQuantity::kCurvatureVariance).true_value, 1e-4);
  EXPECT_DOUBLE_EQ(result.row(IntentionQuantity::kSwitchRate).true_value, 0.5);
  EXPECT_DOUBLE_EQ(result.row(IntentionQuantity::kMeanDuration).true_value, 2.0);
  EXPECT_EQ(result.row(IntentionQuantity::kSpeedMean).quantity, "speed mean");
  EXPECT_EQ(result.row(IntentionQuantity::kMeanDuration).quantity, "mean maneuver duration");
}

TEST(IntentionStudy, RowsOfABetaSpeedCarryItsMoments) {
  model::MobilityModel beta;
  beta.speed_pdf = std::make_shared<uq::Beta>(2.0, 5.0, 10.0, 15.0);
  IntentionStudyResult result;
  result.rows = intention_rows(beta);
  EXPECT_DOUBLE_EQ(result.row(IntentionQuantity::kSpeedMean).true_value, 10.0 + 10.0 / 7.0);
  EXPECT_NEAR(result.row(IntentionQuantity::kSpeedVariance).true_value, 250.0 / 392.0, 1e-12);
}

TEST(IntentionStudy, IsTheSameBitForBitWhateverTheJobs) {
  IntentionStudyOptions options;
  options.realizations = 4;
  options.duration_s = 120;
  options.traced_realization = 2;
  const IntentionStudyResult serial = run_intention_study(Scenario{}, options);
  options.jobs = 3;
  int calls = 0;
  const IntentionStudyResult parallel = run_intention_study(Scenario{}, options, [&](int done, int total) {
    ++calls;
    EXPECT_EQ(total, 4);
    EXPECT_EQ(done, calls);
  });
  EXPECT_EQ(calls, 4);
  ASSERT_EQ(serial.rows.size(), parallel.rows.size());
  for (std::size_t i = 0; i < serial.rows.size(); ++i) {
    EXPECT_EQ(serial.rows[i].estimated.mean, parallel.rows[i].estimated.mean) << serial.rows[i].quantity;
    EXPECT_EQ(serial.rows[i].estimated.standard_error, parallel.rows[i].estimated.standard_error);
  }
  EXPECT_EQ(parallel.traced.seed, 3u);
  ASSERT_EQ(parallel.traced.truth.size(), 2u);
  EXPECT_EQ(parallel.traced.truth[1].size(), 120u);
  EXPECT_EQ(parallel.traced.smoothed[1].back(), serial.traced.smoothed[1].back());
}

// Over 10 flights of 10 min the means are recovered: each within 4 standard errors (over the flights) of
// the truth, plus for the speed the bias of a speed measured from noisy displacements, E|d + e| - |d| ~
// var(e) / (2 |d|) < 0.05 m/s here.
TEST(IntentionStudy, RecoversTheMeansFromGps) {
  IntentionStudyOptions options;
  options.jobs = 0;
  const IntentionStudyResult result = run_intention_study(Scenario{}, options);
  const IntentionRow& speed = result.row(IntentionQuantity::kSpeedMean);
  EXPECT_NEAR(speed.estimated.mean, 12.5, 4.0 * speed.estimated.standard_error + 0.05);
  EXPECT_NEAR(result.row(IntentionQuantity::kCurvatureMean).estimated.mean, 0.0,
              4.0 * result.row(IntentionQuantity::kCurvatureMean).estimated.standard_error);
  for (const auto& e : result.estimates)
    EXPECT_EQ(e.missing_steps, 0);
}

// Unsmoothed, the speed of step k is |p_k - p_k-1 + e| with e ~ N(0, 2 sigma^2 I) (two GPS fixes, sigma =
// 1 m): its radial part adds 2 sigma^2 to the speed variance, the tangential part a second-order
// (2 sigma^2)^2 / (2 v^2) < 0.02 (Table III's "variance biased up by GPS noise", in closed form).
TEST(IntentionStudy, UnsmoothedGpsBiasesTheSpeedVarianceUpByTwiceTheGpsVariance) {
  IntentionStudyOptions options;
  options.jobs = 0;
  options.intention.smoothing_window = 1;
  const IntentionStudyResult result = run_intention_study(Scenario{}, options);
  const IntentionRow& variance = result.row(IntentionQuantity::kSpeedVariance);
  EXPECT_NEAR(variance.estimated.mean, 25.0 / 12.0 + 2.0, 4.0 * variance.estimated.standard_error + 0.02);
}

// Eqs. (30)-(31) as corrected: U[a, b] has mean (a + b) / 2 and variance (b - a)^2 / 12, so the true
// moments give back the true bounds.
TEST(IntentionStudy, EstimatedMobilityOfTheTrueMomentsIsTheTrueModel) {
  const model::MobilityModel truth;
  IntentionStudyResult result;
  result.rows = intention_rows(truth);
  for (IntentionRow& row : result.rows)
    row.estimated.mean = row.true_value;
  const model::MobilityModel m = estimated_mobility(result);
  EXPECT_NEAR(m.speed_min_mps, 10.0, 1e-12);
  EXPECT_NEAR(m.speed_max_mps, 15.0, 1e-12);
  EXPECT_NEAR(m.curvature_std_per_m, 0.01, 1e-15);
  EXPECT_DOUBLE_EQ(m.switch_rate_per_s, 0.5);
  result.rows[static_cast<std::size_t>(IntentionQuantity::kSpeedVariance)].estimated.mean =
      std::nan("");  // an undefined speed variance
  EXPECT_THROW(estimated_mobility(result), InvalidArgument);
}

TEST(IntentionStudy, BadOptionsAreRejected) {
  IntentionStudyOptions options;
  options.realizations = 0;
  EXPECT_THROW(run_intention_study(Scenario{}, options), InvalidArgument);
  options = {};
  options.traced_realization = 10;
  EXPECT_THROW(run_intention_study(Scenario{}, options), InvalidArgument);
  options = {};
  options.jobs = -1;
  EXPECT_THROW(run_intention_study(Scenario{}, options), InvalidArgument);
}

}  // namespace
}  // namespace acda::sim
