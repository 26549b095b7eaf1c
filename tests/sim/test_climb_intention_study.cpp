// The vertical half of Table III in 3-D: the study's means against the scenario's truth over 40 flights
// (tolerances from the estimates' own spread), the same table whatever the threads, and its refusals.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "acda/error.hpp"
#include "acda/sim/climb_intention_study.hpp"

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

TEST(ClimbIntentionStudy, TheTableIsTheSameWhateverTheThreads) {
  const ClimbIntentionStudyResult one = run_climb_intention_study(far_from_the_limits(), forty_flights(1));
  const ClimbIntentionStudyResult two = run_climb_intention_study(far_from_the_limits(), forty_flights(2));
  for (std::size_t i = 0; i < one.rows.size(); ++i) {
    EXPECT_EQ(one.rows[i].estimated.mean, two.rows[i].estimated.mean) << one.rows[i].quantity;
    EXPECT_EQ(one.rows[i].estimated.standard_error, two.rows[i].estimated.standard_error);
  }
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
