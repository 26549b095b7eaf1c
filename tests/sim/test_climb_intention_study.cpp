// Table III in 3-D: the vertical half's means against the scenario's truth over 40 flights (tolerances from
// the estimates' own spread), the horizontal half's unbiased means and its independence of the vertical
// process, the pdfs the loop of Fig. 3 takes from the table, the 2-D Table III that its horizontal half is
// (within sampling error), the same table whatever the threads, and its refusals.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "acda/error.hpp"
#include "acda/sim/climb_intention_study.hpp"
#include "acda/sim/intention_study.hpp"

namespace acda::sim {
namespace {

/// The swarm's default vertical process, from 5 km between 0 and 100 km: the altitude never rides a limit.
NetworkScenario far_from_the_limits() {
  NetworkScenario scenario;
  scenario.initial_altitude_m = 5000.0;
  scenario.vertical.altitude_min_m = 0.0;
  scenario.vertical.altitude_max_m = 1e5;
  return scenario;
}

ClimbIntentionStudyOptions forty_flights(int jobs = 1) {
  ClimbIntentionStudyOptions options;
  options.realizations = 40;
  options.jobs = jobs;
  return options;
}

void print(const ClimbIntentionStudyResult& result) {
  for (const IntentionRow& row : result.rows)
    std::printf("%-24s %-10s true %8.4f  estimated %8.4f +- %.4f %s\n", row.quantity.c_str(),
                row.symbol.c_str(), row.true_value, row.estimated.mean, row.estimated.standard_error,
                row.unit.c_str());
}

TEST(ClimbIntentionStudy, RecoversTheSwarmsVerticalProcessAwayFromItsLimits) {
  const ClimbIntentionStudyResult result = run_climb_intention_study(far_from_the_limits(), forty_flights());
  print(result);
  ASSERT_EQ(result.estimates.size(), 40u);
  EXPECT_EQ(result.without_switch_rate, 0);
  for (const IntentionRow& row : result.rows)
    EXPECT_NEAR(row.estimated.mean, row.true_value, 4.0 * row.estimated.standard_error) << row.quantity;
}

TEST(ClimbIntentionStudy, TheHorizontalHalfRecoversTheManeuverPdfsMeans) {
  // The GPS noise biases the variances up (Table III's own finding); the means of speed and curvature
  // stay unbiased.
  const ClimbIntentionStudyResult result = run_climb_intention_study(NetworkScenario{}, forty_flights(2));
  ASSERT_EQ(result.horizontal_estimates.size(), 40u);
  ASSERT_EQ(result.horizontal_rows.size(), kIntentionQuantities);
  for (IntentionQuantity quantity : {IntentionQuantity::kSpeedMean, IntentionQuantity::kCurvatureMean}) {
    const IntentionRow& row = result.row(quantity);
    EXPECT_GT(row.estimated.standard_error, 0.0) << row.quantity;
    EXPECT_NEAR(row.estimated.mean, row.true_value, 4.0 * row.estimated.standard_error) << row.quantity;
  }
  EXPECT_EQ(result.row(IntentionQuantity::kSpeedMean).true_value,
            NetworkScenario{}.mobility.mean_speed_mps());
}

TEST(ClimbIntentionStudy, TheHorizontalHalfDoesNotDependOnTheVerticalProcess) {
  // The climbs and the altitudes' noise come from their own draws: the horizontal fixes are the same.
  NetworkScenario steep;
  steep.vertical.climb_rate_std_mps = 3.0;
  steep.vertical.switch_rate_per_s = 0.7;
  ClimbIntentionStudyOptions options;
  options.realizations = 4;
  const ClimbIntentionStudyResult calm = run_climb_intention_study(NetworkScenario{}, options);
  const ClimbIntentionStudyResult other = run_climb_intention_study(steep, options);
  for (std::size_t r = 0; r < calm.seeds.size(); ++r) {
    EXPECT_EQ(calm.horizontal_estimates[r].speed_mean_mps, other.horizontal_estimates[r].speed_mean_mps);
    EXPECT_EQ(calm.horizontal_estimates[r].curvature_variance,
              other.horizontal_estimates[r].curvature_variance);
    EXPECT_EQ(calm.horizontal_estimates[r].switch_rate_per_s,
              other.horizontal_estimates[r].switch_rate_per_s);
    EXPECT_NE(calm.estimates[r]->climb_rate_variance, other.estimates[r]->climb_rate_variance);
  }
}

TEST(ClimbIntentionStudy, ItsHorizontalHalfIsTheTwoDimensionalTableThree) {
  // The 2-D special case of Table III through the 3-D code path: the 3-D flights' horizontal half (which
  // no vertical process touches, above) against the 2-D study's Table III (run_intention_study: the 2-D
  // simulator, its remote UAV), the same pdfs, GPS noise and estimator options, 100 flights each on
  // independent draws: every row's mean within 4 standard errors of the difference, and the same truth.
  const NetworkScenario swarm;
  Scenario flat;
  flat.uavs[1].mobility = swarm.mobility;
  flat.uavs[1].gps = swarm.gps.horizontal;
  IntentionStudyOptions flat_options;
  flat_options.realizations = 100;
  flat_options.jobs = 2;
  ClimbIntentionStudyOptions options = forty_flights(2);
  options.realizations = 100;
  options.horizontal = flat_options.intention;
  ASSERT_EQ(options.duration_s, flat_options.duration_s);
  const IntentionStudyResult table_three = run_intention_study(flat, flat_options);
  const ClimbIntentionStudyResult in_3d = run_climb_intention_study(swarm, options);
  ASSERT_EQ(table_three.rows.size(), in_3d.horizontal_rows.size());
  for (std::size_t i = 0; i < table_three.rows.size(); ++i) {
    const IntentionRow &flat_row = table_three.rows[i], &row = in_3d.horizontal_rows[i];
    ASSERT_EQ(row.quantity, flat_row.quantity);
    EXPECT_EQ(row.true_value, flat_row.true_value) << row.quantity;
    const double error = std::hypot(row.estimated.standard_error, flat_row.estimated.standard_error);
    std::printf("%-24s 2-D %9.5f +- %.5f   3-D %9.5f +- %.5f\n", row.quantity.c_str(),
                flat_row.estimated.mean, flat_row.estimated.standard_error, row.estimated.mean,
                row.estimated.standard_error);
    EXPECT_GT(error, 0.0) << row.quantity;
    EXPECT_NEAR(row.estimated.mean, flat_row.estimated.mean, 4.0 * error) << row.quantity;
  }
}

TEST(ClimbIntentionStudy, TheLoopTakesThePdfsOfTheTablesMeans) {
  ClimbIntentionStudyOptions options;
  options.realizations = 6;
  const NetworkScenario truth;
  const ClimbIntentionStudyResult result = run_climb_intention_study(truth, options);
  model::VerticalMobility limits;
  limits.altitude_min_m = 5.0;
  limits.altitude_max_m = 900.0;
  const model::VerticalMobility vertical = estimated_vertical_mobility(result, limits);
  EXPECT_EQ(vertical.climb_rate_mean_mps, result.row(ClimbQuantity::kClimbRateMean).estimated.mean);
  EXPECT_DOUBLE_EQ(vertical.climb_rate_std_mps * vertical.climb_rate_std_mps,
                   result.row(ClimbQuantity::kClimbRateVariance).estimated.mean);
  EXPECT_EQ(vertical.switch_rate_per_s, result.row(ClimbQuantity::kSwitchRate).estimated.mean);
  EXPECT_EQ(vertical.altitude_min_m, 5.0);
  EXPECT_EQ(vertical.altitude_max_m, 900.0);

  const NetworkScenario believed = with_estimated_pdfs(truth, result);
  ASSERT_TRUE(believed.believed_mobility && believed.believed_vertical);
  const double speed_mean = result.row(IntentionQuantity::kSpeedMean).estimated.mean;
  const double speed_variance = result.row(IntentionQuantity::kSpeedVariance).estimated.mean;
  EXPECT_NEAR(believed.believed_mobility->mean_speed_mps(), speed_mean, 1e-12);
  EXPECT_NEAR(believed.believed_mobility->speed_variance(), speed_variance, 1e-9);  // U[a, b]: (b-a)^2/12
  EXPECT_EQ(believed.believed_mobility->switch_rate_per_s,
            result.row(IntentionQuantity::kSwitchRate).estimated.mean);
  EXPECT_EQ(believed.believed_vertical->altitude_max_m, truth.vertical.altitude_max_m);
  // The truth flown is untouched.
  EXPECT_EQ(believed.mobility.speed_min_mps, truth.mobility.speed_min_mps);
  EXPECT_EQ(believed.vertical.climb_rate_std_mps, truth.vertical.climb_rate_std_mps);

  ClimbIntentionStudyResult none = result;
  none.without_switch_rate = static_cast<int>(none.seeds.size());
  EXPECT_THROW(estimated_vertical_mobility(none, limits), InvalidArgument);
}

TEST(ClimbIntentionStudy, TheTableIsTheSameWhateverTheThreads) {
  const ClimbIntentionStudyResult one = run_climb_intention_study(far_from_the_limits(), forty_flights(1));
  const ClimbIntentionStudyResult two = run_climb_intention_study(far_from_the_limits(), forty_flights(2));
  for (std::size_t i = 0; i < one.rows.size(); ++i) {
    EXPECT_EQ(one.rows[i].estimated.mean, two.rows[i].estimated.mean) << one.rows[i].quantity;
    EXPECT_EQ(one.rows[i].estimated.standard_error, two.rows[i].estimated.standard_error);
  }
  for (std::size_t i = 0; i < one.horizontal_rows.size(); ++i)
    EXPECT_EQ(one.horizontal_rows[i].estimated.mean, two.horizontal_rows[i].estimated.mean);
}

TEST(ClimbIntentionStudy, LevelFlightAndBadOptionsAreRefused) {
  NetworkScenario level;
  level.vertical.climb_rate_std_mps = 0.0;
  EXPECT_THROW(run_climb_intention_study(level, forty_flights()), InvalidArgument);
  ClimbIntentionStudyOptions none = forty_flights();
  none.realizations = 0;
  EXPECT_THROW(run_climb_intention_study(NetworkScenario{}, none), InvalidArgument);
}

}  // namespace
}  // namespace acda::sim
