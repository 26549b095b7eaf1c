#include "acda/sim/intention_study.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "acda/error.hpp"

namespace acda::sim {
namespace {

TEST(IntentionStudy, RowsCarryTheScenarioTruth) {
  const auto rows = intention_rows(model::MobilityModel{});  // v ~ U[10, 15], kappa ~ N(0, 0.01^2), 0.5/s
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_DOUBLE_EQ(rows[0].true_value, 12.5);
  EXPECT_DOUBLE_EQ(rows[1].true_value, 25.0 / 12.0);
  EXPECT_DOUBLE_EQ(rows[2].true_value, 0.0);
  EXPECT_DOUBLE_EQ(rows[3].true_value, 1e-4);
  EXPECT_DOUBLE_EQ(rows[4].true_value, 0.5);
  EXPECT_DOUBLE_EQ(rows[6].true_value, 2.0);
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
  const IntentionRow& speed = result.rows[0];
  EXPECT_NEAR(speed.estimated.mean, 12.5, 4.0 * speed.estimated.standard_error + 0.05);
  EXPECT_NEAR(result.rows[2].estimated.mean, 0.0, 4.0 * result.rows[2].estimated.standard_error);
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
  const IntentionRow& variance = result.rows[1];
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
  result.rows[1].estimated.mean = std::nan("");  // an undefined speed variance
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
