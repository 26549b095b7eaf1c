// The climb filter: with the climb rate known its altitude is the least-squares estimate of the GPS
// altitudes, its variance the closed form 1 / (1 / P0 + n / sigma^2); under the switching climb rates its
// covariance is the mean squared error of its estimate (statistics over 4000 seeds, bounds of 5 standard
// errors from the sample's own spread); NaN altitudes and known rates handled; bad values refused.
#include "acda/estimation/climb_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <boost/random/normal_distribution.hpp>

#include "acda/error.hpp"
#include "acda/random.hpp"

namespace acda::estimation {
namespace {

model::VerticalMobility climbing() {
  model::VerticalMobility vertical;
  vertical.climb_rate_mean_mps = 0.5;
  vertical.climb_rate_std_mps = 1.5;
  vertical.switch_rate_per_s = 0.3;
  vertical.altitude_min_m = -1e5;  // limits the filter does not model, out of reach
  vertical.altitude_max_m = 1e5;
  return vertical;
}

TEST(ClimbFilter, WithTheClimbKnownItIsTheLeastSquaresAltitude) {
  const double sigma = 2.0, prior_variance = 9.0, step_s = 0.5;
  ClimbFilter filter(climbing(), step_s, sigma);
  filter.initialize(100.0, prior_variance);
  const std::vector<double> climbs = {1.0, -2.0, 0.5, 3.0, 0.0, -1.0};
  const std::vector<double> fixes = {101.0, 99.0, 100.5, 102.0, 104.0, 103.0};
  // Each fix z_i of the altitude a_n - (the known climbs after it) is a measurement of a_n.
  double offset = 0.0;  // the known climb from step 0 to the current step
  std::vector<double> offsets;
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    filter.predict(climbs[i]);
    offset += climbs[i] * step_s;
    offsets.push_back(offset);
    filter.update(fixes[i]);
  }
  double information = 1.0 / prior_variance, weighted = (100.0 + offset) / prior_variance;
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    information += 1.0 / (sigma * sigma);
    weighted += (fixes[i] + offset - offsets[i]) / (sigma * sigma);
  }
  EXPECT_NEAR(filter.covariance()(0, 0), 1.0 / information, 1e-12);
  EXPECT_NEAR(filter.mean()[0], weighted / information, 1e-10);
  EXPECT_EQ(filter.mean()[1], climbs.back());
  EXPECT_EQ(filter.covariance()(1, 1), 0.0);
}

TEST(ClimbFilter, ItsCovarianceIsTheMeanSquaredErrorUnderSwitchingClimbs) {
  const model::VerticalMobility vertical = climbing();
  const double step_s = 1.0, sigma = 2.0;
  const int seeds = 4000, steps = 30;
  std::vector<Eigen::Vector2d> errors;
  Eigen::Matrix2d filter_covariance;
  for (int seed = 0; seed < seeds; ++seed) {
    Rng rng = make_stream(static_cast<std::uint64_t>(seed), 77);
    const model::ClimbSchedule climbs = model::sample_climb_schedule(vertical, steps + 1, step_s, rng);
    boost::random::normal_distribution<double> noise(0.0, sigma);
    ClimbFilter filter(vertical, step_s, sigma);
    model::UavState3d truth(0.0, 0.0, 0.0, 150.0);
    filter.initialize(150.0, 0.0);
    filter.update(truth[3] + noise(rng));
    for (int k = 0; k < steps; ++k) {
      truth = model::step_flight_3d(truth, {}, climbs.climb_rates_mps[static_cast<std::size_t>(k)], vertical,
                                    step_s);
      filter.predict();
      filter.update(truth[3] + noise(rng));
    }
    errors.emplace_back(truth[3] - filter.mean()[0],
                        climbs.climb_rates_mps[static_cast<std::size_t>(steps)] - filter.mean()[1]);
    filter_covariance = filter.covariance();  // the same for every seed: the filter is linear
  }
  for (int i = 0; i < 2; ++i) {
    double sum = 0.0, sum_squares = 0.0, sum_fourth = 0.0;
    for (const Eigen::Vector2d& e : errors) {
      sum += e[i];
      sum_squares += e[i] * e[i];
      sum_fourth += std::pow(e[i], 4);
    }
    const double mean = sum / seeds, mean_square = sum_squares / seeds;
    const double square_spread = std::sqrt(sum_fourth / seeds - mean_square * mean_square);
    EXPECT_NEAR(mean, 0.0, 5.0 * std::sqrt(mean_square / seeds)) << i;
    EXPECT_NEAR(mean_square, filter_covariance(i, i), 5.0 * square_spread / std::sqrt(seeds)) << i;
  }
}

TEST(ClimbFilter, ANonFiniteAltitudeIsDroppedAndCounted) {
  ClimbFilter filter(climbing(), 1.0, 2.0);
  filter.initialize(80.0, 4.0);
  const Eigen::Vector2d mean = filter.mean();
  const Eigen::Matrix2d covariance = filter.covariance();
  filter.update(std::nan(""));
  filter.update(INFINITY);
  EXPECT_EQ(filter.rejected_measurements(), 2);
  EXPECT_EQ(filter.mean(), mean);
  EXPECT_EQ(filter.covariance(), covariance);
}

TEST(ClimbFilter, ANonFiniteKnownRateIsTakenAsUnknown) {
  ClimbFilter known(climbing(), 1.0, 2.0), unknown(climbing(), 1.0, 2.0);
  known.initialize(80.0, 4.0);
  unknown.initialize(80.0, 4.0);
  known.predict(std::nan(""));
  unknown.predict();
  EXPECT_EQ(known.mean(), unknown.mean());
  EXPECT_EQ(known.covariance(), unknown.covariance());
}

TEST(ClimbFilter, BadValuesAreRefused) {
  EXPECT_THROW(ClimbFilter(climbing(), 0.0, 2.0), InvalidArgument);
  EXPECT_THROW(ClimbFilter(climbing(), 1.0, 0.0), InvalidArgument);
  model::VerticalMobility bad = climbing();
  bad.altitude_max_m = bad.altitude_min_m;
  EXPECT_THROW(ClimbFilter(bad, 1.0, 2.0), InvalidArgument);
  ClimbFilter filter(climbing(), 1.0, 2.0);
  EXPECT_THROW(filter.initialize(std::nan(""), 1.0), InvalidArgument);
  EXPECT_THROW(filter.initialize(10.0, -1.0), InvalidArgument);
  EXPECT_THROW(filter.initialize(10.0, INFINITY), InvalidArgument);
}

}  // namespace
}  // namespace acda::estimation
