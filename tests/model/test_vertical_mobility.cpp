// 3-D flight: level flight is the 2-D flight to the bit at a fixed altitude; the altitude stays within its
// limits; the climb-rate schedule switches at the rate of eq. (1) and draws the pdf's moments (statistics
// over many steps, bounds of 5 standard errors); the 3-D maneuver pdf has three inputs; bad values refused;
// the horizontal schedule unchanged by the shared switching code (its draws against a loop written here).
#include "acda/model/vertical_mobility.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <boost/random/exponential_distribution.hpp>

#include "acda/error.hpp"
#include "acda/uq/distributions.hpp"

namespace acda::model {
namespace {

TEST(VerticalMobility, LevelFlightIsTheTwoDimensionalFlightAtItsAltitude) {
  const MobilityModel horizontal;
  const VerticalMobility vertical;  // the defaults: level
  ASSERT_TRUE(vertical.level());
  Rng rng = make_stream(5, 0);
  const ManeuverSchedule maneuvers = sample_maneuver_schedule(horizontal, 200, 1.0, rng);
  const ClimbSchedule climbs = sample_climb_schedule(vertical, 200, 1.0, rng);
  UavState flat(40.0, -3.0, 2.5);
  UavState3d flight(40.0, -3.0, 2.5, 120.0);
  for (int k = 0; k < 200; ++k) {
    const auto step = static_cast<std::size_t>(k);
    EXPECT_EQ(climbs.climb_rates_mps[step], 0.0);
    flat = step_smooth_turn(flat, maneuvers.maneuvers[step], 1.0);
    flight = step_flight_3d(flight, maneuvers.maneuvers[step], climbs.climb_rates_mps[step], vertical, 1.0);
    ASSERT_EQ(flight.head<3>(), flat) << k;
    ASSERT_EQ(flight[kStateAltitude], 120.0);
  }
}

TEST(VerticalMobility, TheAltitudeStaysWithinItsLimits) {
  VerticalMobility vertical;
  vertical.climb_rate_std_mps = 8.0;
  vertical.switch_rate_per_s = 0.05;
  Rng rng = make_stream(9, 0);
  const ClimbSchedule climbs = sample_climb_schedule(vertical, 5000, 1.0, rng);
  UavState3d state(0.0, 0.0, 0.0, 200.0);
  int at_ceiling = 0, at_floor = 0;
  for (const double climb : climbs.climb_rates_mps) {
    state = step_flight_3d(state, {12.0, 0.0}, climb, vertical, 1.0);
    ASSERT_GE(state[kStateAltitude], vertical.altitude_min_m);
    ASSERT_LE(state[kStateAltitude], vertical.altitude_max_m);
    at_ceiling += state[kStateAltitude] == vertical.altitude_max_m ? 1 : 0;
    at_floor += state[kStateAltitude] == vertical.altitude_min_m ? 1 : 0;
  }
  EXPECT_GT(at_ceiling, 0);  // 8 m/s for 20 s on average: both limits are reached
  EXPECT_GT(at_floor, 0);
}

// A step switches with probability 1 - exp(-lambda delta); each switch draws N(mean, std^2).
TEST(VerticalMobility, TheClimbScheduleSwitchesAtItsRateAndDrawsItsPdf) {
  VerticalMobility vertical;
  vertical.climb_rate_mean_mps = 0.5;
  vertical.climb_rate_std_mps = 2.0;
  vertical.switch_rate_per_s = 0.3;
  constexpr int kSteps = 200000;
  Rng rng = make_stream(13, 0);
  const ClimbSchedule climbs = sample_climb_schedule(vertical, kSteps, 1.0, rng);
  long switches = 0;
  double sum = 0.0, squares = 0.0;
  long drawn = 0;
  for (int k = 1; k < kSteps; ++k) {
    if (climbs.switched[static_cast<std::size_t>(k)] == 0)
      continue;
    ++switches;
    const double climb = climbs.climb_rates_mps[static_cast<std::size_t>(k)];
    sum += climb;
    squares += climb * climb;
    ++drawn;
  }
  EXPECT_EQ(climbs.switched[0], 0);
  const double p = -std::expm1(-0.3);
  const double expected = p * (kSteps - 1);
  EXPECT_NEAR(static_cast<double>(switches), expected, 5.0 * std::sqrt(expected * (1.0 - p)));
  // The value in force after a switch is the last of that step's draws: still N(0.5, 4).
  const double mean = sum / static_cast<double>(drawn);
  const double variance = squares / static_cast<double>(drawn) - mean * mean;
  EXPECT_NEAR(mean, 0.5, 5.0 * 2.0 / std::sqrt(static_cast<double>(drawn)));
  EXPECT_NEAR(variance, 4.0, 5.0 * 4.0 * std::sqrt(2.0 / static_cast<double>(drawn)));
}

// The shared switching code draws as sample_maneuver_schedule always did: the first maneuver, then each
// duration after the maneuver it ends (a loop written here with the same engine).
TEST(VerticalMobility, TheHorizontalScheduleDrawsInItsOrder) {
  const MobilityModel horizontal;
  Rng rng = make_stream(17, 0), mirror = make_stream(17, 0);
  const ManeuverSchedule schedule = sample_maneuver_schedule(horizontal, 60, 1.0, rng);
  boost::random::exponential_distribution<double> duration(horizontal.switch_rate_per_s);
  Maneuver current = draw_maneuver(horizontal, mirror);
  double next = duration(mirror);
  for (int k = 0; k < 60; ++k) {
    while (next <= k) {
      current = draw_maneuver(horizontal, mirror);
      next += duration(mirror);
    }
    EXPECT_EQ(schedule.maneuvers[static_cast<std::size_t>(k)].speed_mps, current.speed_mps) << k;
    EXPECT_EQ(schedule.maneuvers[static_cast<std::size_t>(k)].curvature_per_m, current.curvature_per_m) << k;
  }
}

TEST(VerticalMobility, TheThreeDimensionalManeuverPdfHasThreeInputs) {
  const MobilityModel horizontal;
  VerticalMobility vertical;
  EXPECT_THROW(maneuver_distribution_3d(horizontal, vertical), InvalidArgument);  // level: no climb pdf
  vertical.climb_rate_mean_mps = -1.0;
  vertical.climb_rate_std_mps = 1.5;
  const uq::JointDistribution joint = maneuver_distribution_3d(horizontal, vertical);
  ASSERT_EQ(joint.dimension(), 3);
  EXPECT_EQ(joint.name(2), "climb_rate_mps");
  EXPECT_DOUBLE_EQ(joint.mean()[0], 12.5);
  EXPECT_DOUBLE_EQ(joint.mean()[2], -1.0);
  EXPECT_DOUBLE_EQ(joint.covariance()(2, 2), 2.25);
  vertical.climb_rate_pdf = std::make_shared<uq::Uniform>(-2.0, 4.0);
  EXPECT_DOUBLE_EQ(maneuver_distribution_3d(horizontal, vertical).mean()[2], 1.0);
}

TEST(VerticalMobility, RefusesValuesOutOfRange) {
  const VerticalMobility good;
  EXPECT_NO_THROW(good.validate("uav1.vertical."));
  VerticalMobility bad = good;
  bad.altitude_max_m = bad.altitude_min_m;
  EXPECT_THROW(bad.validate("uav1.vertical."), InvalidArgument);
  bad = good;
  bad.climb_rate_std_mps = -1.0;
  EXPECT_THROW(bad.validate("uav1.vertical."), InvalidArgument);
  bad = good;
  bad.climb_rate_mean_mps = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(bad.validate("uav1.vertical."), InvalidArgument);
  bad = good;
  bad.switch_rate_per_s = -0.1;
  EXPECT_THROW(bad.validate("uav1.vertical."), InvalidArgument);
  bad = good;
  bad.climb_rate_pdf = std::make_shared<uq::Uniform>(100.0, 200.0);
  EXPECT_THROW(bad.validate("uav1.vertical."), InvalidArgument);
}

}  // namespace
}  // namespace acda::model
