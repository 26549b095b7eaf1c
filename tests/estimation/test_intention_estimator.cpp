#include "acda/estimation/intention_estimator.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "acda/error.hpp"
#include "acda/model/gps.hpp"

namespace acda::estimation {
namespace {

struct Flight {
  model::ManeuverSchedule schedule;
  std::vector<model::UavState> states;
};

Flight fly(const model::MobilityModel& mobility, int steps, std::uint64_t seed) {
  Flight flight;
  Rng rng = make_stream(seed, 2);
  flight.schedule = model::sample_maneuver_schedule(mobility, steps, 1.0, rng);
  model::UavState state = model::UavState::Zero();
  for (int k = 0; k < steps; ++k) {
    flight.states.push_back(state);
    state = model::step_smooth_turn(state, flight.schedule.maneuvers[k], 1.0);
  }
  return flight;
}

// Two-pass sample mean and unbiased variance.
std::pair<double, double> sample_moments(const std::vector<double>& values) {
  double mean = 0.0;
  for (double v : values)
    mean += v;
  mean /= values.size();
  double squares = 0.0;
  for (double v : values)
    squares += (v - mean) * (v - mean);
  return {mean, squares / (values.size() - 1)};
}

TEST(IntentionEstimator, OnNoiseFreeStatesRecoversEveryManeuverExactly) {
  const model::MobilityModel mobility;
  const int steps = 600;  // Table III: T = 10 min
  const Flight flight = fly(mobility, steps, 4);
  IntentionOptions options;
  options.turn_rate_threshold_radps = 1e-9;
  IntentionEstimator estimator(1.0, options);
  for (const model::UavState& s : flight.states)
    estimator.add_state(s);

  std::vector<double> speeds, curvatures;
  std::vector<int> switches;
  for (int k = 0; k + 1 < steps; ++k) {
    speeds.push_back(flight.schedule.maneuvers[k].speed_mps);
    curvatures.push_back(flight.schedule.maneuvers[k].curvature_per_m);
    if (k > 0 && flight.schedule.switched[k])
      switches.push_back(k);
  }
  EXPECT_EQ(estimator.detected_switch_steps(), switches);
  const IntentionEstimate e = estimator.estimate();
  const auto [speed_mean, speed_variance] = sample_moments(speeds);
  const auto [curvature_mean, curvature_variance] = sample_moments(curvatures);
  EXPECT_NEAR(e.speed_mean_mps, speed_mean, 1e-9);
  EXPECT_NEAR(e.speed_variance, speed_variance, 1e-9);
  EXPECT_NEAR(e.curvature_mean_per_m, curvature_mean, 1e-12);
  EXPECT_NEAR(e.curvature_variance, curvature_variance, 1e-12);
  EXPECT_EQ(e.completed_maneuvers, static_cast<std::int64_t>(switches.size()) - 1);
  EXPECT_NEAR(e.speed_min_mps, e.speed_mean_mps - std::sqrt(3.0 * e.speed_variance), 1e-12);
}

TEST(IntentionEstimator, RecoversThePdfParametersWithinTheirSamplingError) {
  // Per-step samples repeat within a maneuver, so the sampling error of the mean rests on the maneuvers:
  // SE = sigma sqrt(sum d_i^2) / sum d_i over the maneuvers' durations d_i (in steps).
  const model::MobilityModel mobility;
  for (std::uint64_t seed = 10; seed < 30; ++seed) {
    const int steps = 600;
    const Flight flight = fly(mobility, steps, seed);
    IntentionOptions options;
    options.turn_rate_threshold_radps = 1e-9;
    IntentionEstimator estimator(1.0, options);
    for (const model::UavState& s : flight.states)
      estimator.add_state(s);
    double run = 1.0, sum_squares = 0.0, total = 0.0;
    for (int k = 1; k + 1 < steps; ++k) {
      if (flight.schedule.switched[k]) {
        sum_squares += run * run;
        total += run;
        run = 0.0;
      }
      run += 1.0;
    }
    sum_squares += run * run;
    total += run;
    const double cluster_factor = std::sqrt(sum_squares) / total;
    const IntentionEstimate e = estimator.estimate();
    EXPECT_NEAR(e.speed_mean_mps, 12.5, 4.0 * std::sqrt(25.0 / 12.0) * cluster_factor) << seed;
    EXPECT_NEAR(e.curvature_mean_per_m, 0.0, 4.0 * 0.01 * cluster_factor) << seed;
  }
}

TEST(IntentionEstimator, GridCorrectedRateRecoversTheContinuousSwitchRate) {
  const model::MobilityModel mobility;  // lambda = 0.5 /s
  const int steps = 20000;
  const Flight flight = fly(mobility, steps, 77);
  IntentionOptions options;
  options.turn_rate_threshold_radps = 1e-9;
  IntentionEstimator estimator(1.0, options);
  for (const model::UavState& s : flight.states)
    estimator.add_state(s);
  const IntentionEstimate e = estimator.estimate();
  // On the grid a gap is geometric with p = 1 - exp(-lambda delta): eq. (34) gives p, not lambda.
  const double p = 1.0 - std::exp(-0.5);
  const double maneuvers = static_cast<double>(e.completed_maneuvers);
  const double gap_relative_se = std::sqrt(1.0 - p) / std::sqrt(maneuvers);  // geometric: sd/mean = sqrt(1-p)
  EXPECT_NEAR(e.switch_rate_per_s, p, 4.0 * gap_relative_se * p);
  ASSERT_TRUE(e.grid_corrected_switch_rate_per_s.has_value());
  const double sensitivity = p / ((1.0 - p) * 0.5);  // d ln(lambda) / d ln(gap) at the truth
  EXPECT_NEAR(*e.grid_corrected_switch_rate_per_s, 0.5, 4.0 * gap_relative_se * sensitivity * 0.5);
}

TEST(IntentionEstimator, PositionsOnlyDeriveHeadingsAndMatchTheStatePath) {
  const model::MobilityModel mobility;
  const Flight flight = fly(mobility, 300, 5);
  IntentionOptions options;
  options.turn_rate_threshold_radps = 1e-9;
  IntentionEstimator from_states(1.0, options), from_positions(1.0, options);
  for (const model::UavState& s : flight.states) {
    from_states.add_state(s);
    from_positions.add_position(s.head<2>());
  }
  const IntentionEstimate a = from_states.estimate(), b = from_positions.estimate();
  EXPECT_NEAR(a.speed_mean_mps, b.speed_mean_mps, 1e-12);  // same displacements
  // The positions path loses the last step's turn rate, and pairs the rest exactly.
  EXPECT_EQ(b.curvature_samples, a.curvature_samples - 1);
  EXPECT_NEAR(a.curvature_mean_per_m, b.curvature_mean_per_m, 0.01 / std::sqrt(30.0));
}

TEST(IntentionEstimator, ALargerThresholdDetectsFewerSwitchesOnNoisyGps) {
  const model::MobilityModel mobility;
  const std::vector<double> thresholds = {0.02, 0.05, 0.1, 0.2, 0.4};
  std::vector<double> mean_rate(thresholds.size(), 0.0);
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const Flight flight = fly(mobility, 600, 100 + seed);
    model::GpsModel gps;
    for (std::size_t t = 0; t < thresholds.size(); ++t) {
      Rng noise = make_stream(seed, 3);  // the same GPS noise for every threshold
      IntentionOptions options;
      options.smoothing_window = 3;
      options.turn_rate_threshold_radps = thresholds[t];
      IntentionEstimator estimator(1.0, options);
      for (std::size_t k = 0; k < flight.states.size(); ++k)
        estimator.add_position(*model::measure_gps(flight.states[k], gps, static_cast<double>(k), noise));
      mean_rate[t] += estimator.estimate().switch_rate_per_s / 20.0;
    }
  }
  for (std::size_t t = 1; t < thresholds.size(); ++t)
    EXPECT_LT(mean_rate[t], mean_rate[t - 1]) << thresholds[t];
}

TEST(IntentionEstimator, RejectsNonFiniteInputAndRefusesAModelFromTooLittleData) {
  IntentionEstimator estimator(1.0);
  estimator.add_position({0.0, 0.0});
  estimator.add_position({std::nan(""), 1.0});
  estimator.add_state(model::UavState(1.0, INFINITY, 0.0));
  const IntentionEstimate e = estimator.estimate();
  EXPECT_EQ(e.rejected_samples, 2);
  EXPECT_EQ(e.speed_samples, 0);  // each rejected step is a gap: no displacement spans it
  EXPECT_THROW(e.to_mobility_model(), InvalidArgument);
  IntentionOptions bad;
  bad.smoothing_window = 0;
  EXPECT_THROW(IntentionEstimator(1.0, bad), InvalidArgument);
  EXPECT_THROW(IntentionEstimator(0.0), InvalidArgument);
}

TEST(IntentionEstimator, AGapSpansNoDisplacementAndEndsNoManeuver) {
  // Straight flight at 12 m/s with GPS lost for steps 100..159: a displacement across the gap would read
  // as a 732 m/s speed.
  IntentionOptions options;
  options.smoothing_window = 3;
  IntentionEstimator estimator(1.0, options);
  for (int k = 0; k < 300; ++k) {
    if (k >= 100 && k < 160)
      estimator.add_missing();
    else
      estimator.add_position({12.0 * k, 5.0});
  }
  const IntentionEstimate e = estimator.estimate();
  EXPECT_EQ(e.missing_steps, 60);
  EXPECT_NEAR(e.speed_mean_mps, 12.0, 1e-9);
  EXPECT_NEAR(e.speed_variance, 0.0, 1e-9);
  EXPECT_EQ(e.completed_maneuvers, 0);  // one maneuver, interrupted, then resumed: no switch observed
  EXPECT_TRUE(estimator.detected_switch_steps().empty());
  ASSERT_TRUE(estimator.smoothed_position().has_value());
  EXPECT_NEAR(estimator.smoothed_position()->x(), 12.0 * 298, 1e-9);  // mean of steps 297..299
}

TEST(IntentionEstimator, GpsJumpsAreDroppedAsGapsAndCounted) {
  // Straight flight at 12 m/s; three fixes 5 km off. Each is dropped like a missing step: the speed stays
  // the flight's, no maneuver is split.
  IntentionEstimator estimator(1.0);
  for (int k = 0; k < 100; ++k)
    estimator.add_position(k == 20 || k == 40 || k == 60 ? Eigen::Vector2d(12.0 * k + 5000.0, 5.0)
                                                         : Eigen::Vector2d(12.0 * k, 5.0));
  const IntentionEstimate e = estimator.estimate();
  EXPECT_EQ(e.implausible_samples, 3);
  EXPECT_NEAR(e.speed_mean_mps, 12.0, 1e-9);
  EXPECT_NEAR(e.speed_variance, 0.0, 1e-9);
  EXPECT_TRUE(estimator.detected_switch_steps().empty());
}

}  // namespace
}  // namespace acda::estimation
