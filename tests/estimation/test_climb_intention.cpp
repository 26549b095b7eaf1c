// The vertical intention estimator against the truth of simulated 3-D flights (statistics over seeds, with
// tolerances from the estimates' own spread), S_L(q) against its closed forms, and its failure modes.
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <boost/random/normal_distribution.hpp>

#include "../support/rejected_field.hpp"
#include "acda/error.hpp"
#include "acda/estimation/climb_intention.hpp"
#include "acda/estimation/running_moments.hpp"
#include "acda/random.hpp"

namespace acda::estimation {
namespace {

/// GPS altitudes (noise `noise_std_m`) of one flight of `steps` steps of `step_s` under `vertical`, from 200
/// m.
std::vector<double> measured_altitudes(const model::VerticalMobility& vertical, int steps, double noise_std_m,
                                       std::uint64_t seed, double step_s = 1.0) {
  Rng climbs = make_stream(seed, 1), noise = make_stream(seed, 2);
  const model::ClimbSchedule schedule = model::sample_climb_schedule(vertical, steps, step_s, climbs);
  boost::random::normal_distribution<double> gps(0.0, noise_std_m);
  std::vector<double> altitudes;
  double altitude = 200.0;
  for (int k = 0; k < steps; ++k) {
    altitudes.push_back(altitude + gps(noise));
    altitude = std::clamp(altitude + schedule.climb_rates_mps[static_cast<std::size_t>(k)] * step_s,
                          vertical.altitude_min_m, vertical.altitude_max_m);
  }
  return altitudes;
}

ClimbIntentionEstimate estimated(const std::vector<double>& altitudes, double step_s = 1.0) {
  ClimbIntentionEstimator estimator(step_s);
  for (const double altitude : altitudes)
    estimator.add_altitude(altitude);
  const std::optional<ClimbIntentionEstimate> estimate = estimator.estimate();
  EXPECT_TRUE(estimate.has_value());
  return estimate.value_or(ClimbIntentionEstimate{});
}

/// Limits far away: the altitude never rides them, as the estimator's model assumes.
model::VerticalMobility unlimited(double mean_mps, double std_mps, double rate_per_s) {
  model::VerticalMobility vertical;
  vertical.climb_rate_mean_mps = mean_mps;
  vertical.climb_rate_std_mps = std_mps;
  vertical.switch_rate_per_s = rate_per_s;
  vertical.altitude_min_m = -1e9;
  vertical.altitude_max_m = 1e9;
  return vertical;
}

TEST(ClimbIntention, IncrementVarianceFactorHasItsClosedForms) {
  // q = 0: independent rates, S_L = L; q = 1: one rate, S_L = L^2; else the double sum sum_j sum_k q^|j-k|.
  for (int lag : {1, 2, 7, 30}) {
    EXPECT_DOUBLE_EQ(climb_increment_variance_factor(lag, 0.0), lag);
    EXPECT_DOUBLE_EQ(climb_increment_variance_factor(lag, 1.0), lag * lag);
    double direct = 0.0;
    for (int j = 0; j < lag; ++j)
      for (int k = 0; k < lag; ++k)
        direct += std::pow(0.8, std::abs(j - k));
    EXPECT_NEAR(climb_increment_variance_factor(lag, 0.8), direct, 1e-12 * direct) << lag;
  }
  EXPECT_THROW(climb_increment_variance_factor(0, 0.5), InvalidArgument);
  EXPECT_THROW(climb_increment_variance_factor(3, std::numeric_limits<double>::quiet_NaN()), InvalidArgument);
}

/// Over `seeds` flights: each estimate's mean within 4 standard errors (from the estimates' own spread) of
/// the truth.
void expect_unbiased(const model::VerticalMobility& vertical, double noise_std_m, int seeds, int steps,
                     double step_s = 1.0) {
  RunningMoments mean, variance, rate, noise;
  for (int seed = 1; seed <= seeds; ++seed) {
    const ClimbIntentionEstimate estimate =
        estimated(measured_altitudes(vertical, steps, noise_std_m, seed, step_s), step_s);
    mean.add(estimate.climb_rate_mean_mps);
    variance.add(estimate.climb_rate_variance);
    noise.add(estimate.altitude_noise_variance_m2);
    ASSERT_TRUE(estimate.switch_rate_per_s.has_value()) << "seed " << seed;
    rate.add(*estimate.switch_rate_per_s);
  }
  auto within = [seeds](const RunningMoments& moments, double truth, const char* name) {
    const double standard_error = std::sqrt(moments.variance() / seeds);
    std::printf("%s: mean %.4f truth %.4f se %.4f sd %.4f\n", name, moments.mean(), truth, standard_error,
                std::sqrt(moments.variance()));
    EXPECT_NEAR(moments.mean(), truth, 4.0 * standard_error) << name << ": standard error " << standard_error;
  };
  within(mean, vertical.climb_rate_mean_mps, "mean");
  within(variance, vertical.climb_rate_std_mps * vertical.climb_rate_std_mps, "variance");
  within(rate, vertical.switch_rate_per_s, "switch rate");
  within(noise, noise_std_m * noise_std_m, "noise variance");
}

TEST(ClimbIntention, RecoversTheNetworksVerticalProcessThroughTwoMetreGpsNoise) {
  // The swarm's default: N(0, 1 m/s) switching at 0.2 /s, 2 m GPS altitudes; 40 flights of 10 min.
  expect_unbiased(unlimited(0.0, 1.0, 0.2), 2.0, 40, 600);
}

TEST(ClimbIntention, RecoversAClimbingSlowlySwitchingProcess) {
  expect_unbiased(unlimited(0.5, 2.0, 0.05), 2.0, 40, 1200);
}

TEST(ClimbIntention, RecoversTheProcessAtHalfSecondSteps) {
  // Half-second fixes: the lags reach 15 s, and every rate and variance is per second still.
  expect_unbiased(unlimited(0.0, 1.0, 0.2), 2.0, 40, 1200, 0.5);
}

TEST(ClimbIntention, MissingAndNonFiniteAltitudesSpanNoIncrement) {
  const model::VerticalMobility vertical = unlimited(0.0, 1.0, 0.2);
  std::vector<double> altitudes = measured_altitudes(vertical, 600, 2.0, 7);
  ClimbIntentionEstimator estimator(1.0);
  for (std::size_t k = 0; k < altitudes.size(); ++k) {
    if (k % 10 == 3)
      estimator.add_missing();
    else if (k % 10 == 6)
      estimator.add_altitude(std::numeric_limits<double>::quiet_NaN());
    else
      estimator.add_altitude(altitudes[k]);
  }
  const std::optional<ClimbIntentionEstimate> estimate = estimator.estimate();
  ASSERT_TRUE(estimate.has_value());
  EXPECT_EQ(estimate->missing_steps, 120);
  EXPECT_EQ(estimate->increments, 599 - 4 * 60);  // each gap takes the two increments beside it
  EXPECT_TRUE(std::isfinite(estimate->climb_rate_variance));
}

TEST(ClimbIntention, AGpsJumpOfAKilometreIsRefused) {
  const model::VerticalMobility vertical = unlimited(0.0, 1.0, 0.2);
  std::vector<double> altitudes = measured_altitudes(vertical, 600, 2.0, 3);
  const ClimbIntentionEstimate clean = estimated(altitudes);
  altitudes[300] += 1000.0;
  const ClimbIntentionEstimate jumped = estimated(altitudes);
  EXPECT_EQ(jumped.implausible_altitudes, 1);
  EXPECT_EQ(clean.implausible_altitudes, 0);
  // The jump alone would add about 2 x 30 x 1000^2 / 600 m^2 to every lag's variance.
  EXPECT_NEAR(jumped.climb_rate_variance, clean.climb_rate_variance, 0.2 * clean.climb_rate_variance);
}

TEST(ClimbIntention, LevelFlightHasNoClimbAndNoSwitchRate) {
  // Every climb rate 0: the fitted variance is near 0, the noise the GPS's; where the fit puts the variance
  // at 0 exactly (at the constraint), nothing switches that can be seen, so there is no switch rate.
  int at_zero = 0;
  for (int seed = 1; seed <= 20; ++seed) {
    const ClimbIntentionEstimate estimate =
        estimated(measured_altitudes(unlimited(0.0, 0.0, 0.2), 600, 2.0, seed));
    EXPECT_LT(estimate.climb_rate_variance, 0.02) << seed;
    EXPECT_NEAR(estimate.altitude_noise_variance_m2, 4.0, 4.0 * 0.2) << seed;  // 3.5 s.e. of 600 samples
    if (estimate.climb_rate_variance == 0.0) {
      ++at_zero;
      EXPECT_FALSE(estimate.switch_rate_per_s.has_value()) << seed;
    }
  }
  EXPECT_GT(at_zero, 0);  // the case is met
}

TEST(ClimbIntention, TooShortAFlightGivesNoEstimate) {
  ClimbIntentionEstimator estimator(1.0);
  for (int k = 0; k < 32; ++k)
    estimator.add_altitude(100.0 + k);
  EXPECT_FALSE(estimator.estimate().has_value());  // lag 30 has 2 increments
  estimator.add_altitude(132.0);
  EXPECT_TRUE(estimator.estimate().has_value());
}

TEST(ClimbIntention, TheEstimateMakesAVerticalMobilityWithinTheLimits) {
  const ClimbIntentionEstimate estimate =
      estimated(measured_altitudes(unlimited(0.0, 1.0, 0.2), 600, 2.0, 11));
  model::VerticalMobility limits;
  limits.altitude_min_m = 50.0;
  limits.altitude_max_m = 150.0;
  const model::VerticalMobility vertical = estimate.to_vertical_mobility(limits);
  EXPECT_EQ(vertical.altitude_min_m, 50.0);
  EXPECT_EQ(vertical.altitude_max_m, 150.0);
  EXPECT_DOUBLE_EQ(vertical.climb_rate_std_mps * vertical.climb_rate_std_mps, estimate.climb_rate_variance);
  EXPECT_EQ(vertical.switch_rate_per_s, *estimate.switch_rate_per_s);
  ClimbIntentionEstimate level;
  EXPECT_THROW(level.to_vertical_mobility(limits), InvalidArgument);
}

TEST(ClimbIntention, OptionsAreValidatedNamingTheField) {
  ClimbIntentionOptions options;
  options.max_lag_steps = 2;
  EXPECT_EQ(testing_support::rejected_field([&] { options.validate(); }), "climb_intention.max_lag_steps");
  options = {};
  options.max_switch_rate_per_s = options.min_switch_rate_per_s;
  EXPECT_EQ(testing_support::rejected_field([&] { options.validate(); }),
            "climb_intention.max_switch_rate_per_s");
  EXPECT_THROW(ClimbIntentionEstimator(0.0), InvalidArgument);
}

}  // namespace
}  // namespace acda::estimation
