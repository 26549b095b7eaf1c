// Pointing in 3-D: the 2-D link is its horizontal cut; the gain against the angle between unit vectors formed
// directly; the best axis gives G_max, also with an elevation shift and over the zenith; the motors' limits
// (rates, the pan across +-pi, the tilt's travel, NaN commands); bad limits and shifts refused.
#include "acda/model/pan_tilt.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "acda/error.hpp"
#include "acda/model/angles.hpp"

namespace acda::model {
namespace {

Eigen::Vector3d unit_vector(const Pointing& p) {
  return {std::cos(p.elevation_rad) * std::cos(p.azimuth_rad),
          std::cos(p.elevation_rad) * std::sin(p.azimuth_rad), std::sin(p.elevation_rad)};
}

/// Motors slower than the defaults, the tilt's travel from -0.3 to 1 rad.
PanTiltLimits test_limits() {
  PanTiltLimits limits;
  limits.max_pan_rate_radps = 0.5;
  limits.max_tilt_rate_radps = 0.2;
  limits.tilt_min_rad = -0.3;
  limits.tilt_max_rad = 1.0;
  return limits;
}

// Both UAVs at one altitude, tilt 0, no elevation shift: the 2-D model's RSSI of the same geometry.
TEST(PanTilt, TheTwoDimensionalLinkIsItsHorizontalCut) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> coordinate(-300.0, 300.0), angle(-kPi, kPi), shift(-0.5, 0.5);
  const LinkBudget link;
  for (int trial = 0; trial < 500; ++trial) {
    const double altitude = 100.0 + coordinate(rng) / 10.0;
    const Eigen::Vector2d a(coordinate(rng), coordinate(rng)), b(coordinate(rng), coordinate(rng));
    const double heading_a = angle(rng), heading_b = angle(rng);
    AntennaInEnvironment flat_a{AntennaPattern{}, shift(rng)}, flat_b{AntennaPattern{}, shift(rng)};
    flat_b.pattern.element_count = 4 + trial % 6;
    PanTiltAntenna tilted_a, tilted_b;
    tilted_a.pattern = flat_a.pattern;
    tilted_a.azimuth_shift_rad = flat_a.environment_shift_rad;
    tilted_b.pattern = flat_b.pattern;
    tilted_b.azimuth_shift_rad = flat_b.environment_shift_rad;
    const double flat = rssi_dbm(link, {a, heading_a, &flat_a}, {b, heading_b, &flat_b});
    const double cut = rssi_dbm(link, {Eigen::Vector3d(a.x(), a.y(), altitude), {heading_a, 0.0}, &tilted_a},
                                {Eigen::Vector3d(b.x(), b.y(), altitude), {heading_b, 0.0}, &tilted_b});
    EXPECT_NEAR(cut, flat, 1e-9) << trial;
  }
}

// The gain at the angle off the axis, formed here from unit vectors and acos, fed to the 2-D pattern.
TEST(PanTilt, GainIsThePatternAtTheAngleBetweenUnitVectors) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> coordinate(-200.0, 200.0), angle(-kPi, kPi), tilt(-1.5, 1.5),
      shift(-0.6, 0.6);
  for (int trial = 0; trial < 500; ++trial) {
    PanTiltAntenna antenna;
    antenna.azimuth_shift_rad = shift(rng);
    antenna.elevation_shift_rad = shift(rng);
    const Pointing axis{angle(rng), tilt(rng)};
    const Eigen::Vector3d own(coordinate(rng), coordinate(rng), coordinate(rng));
    const Eigen::Vector3d other(coordinate(rng), coordinate(rng), coordinate(rng));
    const Eigen::Vector3d d = other - own;
    const Pointing sight{std::atan2(d.y(), d.x()) + antenna.azimuth_shift_rad,
                         std::asin(d.z() / d.norm()) + antenna.elevation_shift_rad};
    const double off_axis = std::acos(std::clamp(unit_vector(axis).dot(unit_vector(sight)), -1.0, 1.0));
    EXPECT_NEAR(pan_tilt_gain_dbi(antenna, axis, own, other), antenna.pattern.gain_dbi(off_axis), 1e-9)
        << trial;
  }
}

TEST(PanTilt, TheOptimalPointingGivesTheMaximumGain) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> coordinate(-100.0, 100.0), small(-0.05, 0.05);
  PanTiltAntenna antenna;
  antenna.azimuth_shift_rad = 0.3;
  antenna.elevation_shift_rad = -0.2;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d own(coordinate(rng), coordinate(rng), coordinate(rng));
    const Eigen::Vector3d other(coordinate(rng), coordinate(rng), coordinate(rng));
    const Pointing best = optimal_pointing(own, other, antenna);
    EXPECT_GT(best.azimuth_rad, -kPi);
    EXPECT_LE(best.azimuth_rad, kPi);
    EXPECT_LE(std::abs(best.elevation_rad), kPi / 2.0);
    EXPECT_NEAR(pan_tilt_gain_dbi(antenna, best, own, other), antenna.pattern.gain_max_dbi, 1e-9);
    const Pointing nearby{best.azimuth_rad + small(rng), best.elevation_rad + small(rng)};
    EXPECT_LT(pan_tilt_gain_dbi(antenna, nearby, own, other), antenna.pattern.gain_max_dbi);
  }
  // The remote straight above, the shift tipping the best axis over the zenith: azimuth turned by pi.
  antenna.azimuth_shift_rad = 0.0;
  antenna.elevation_shift_rad = 0.3;
  const Eigen::Vector3d below(0.0, 0.0, 0.0), above(1.0, 0.0, 50.0);
  const Pointing over = optimal_pointing(below, above, antenna);
  EXPECT_NEAR(std::abs(over.azimuth_rad), kPi, 1e-12);
  EXPECT_NEAR(over.elevation_rad, kPi - (std::atan2(50.0, 1.0) + 0.3), 1e-12);
  EXPECT_NEAR(pan_tilt_gain_dbi(antenna, over, below, above), antenna.pattern.gain_max_dbi, 1e-9);
}

TEST(PanTilt, CoincidentEndsAndNanPositions) {
  const LinkBudget link;
  const PanTiltAntenna antenna;
  const Eigen::Vector3d p(3.0, 4.0, 5.0);
  // The distance clamped; each end's line of sight is the direction (0, 0), as atan2(0, 0).
  const double coincident = rssi_dbm(link, {p, {0.0, 0.0}, &antenna}, {p, {kPi, 0.0}, &antenna});
  EXPECT_NEAR(coincident,
              link.tx_power_dbm + link.free_space_gain_db(0.0) + antenna.pattern.gain_dbi(0.0) +
                  antenna.pattern.gain_dbi(kPi),
              1e-9);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(
      rssi_dbm(link, {p, {0.0, 0.0}, &antenna}, {Eigen::Vector3d(nan, 0.0, 0.0), {0.0, 0.0}, &antenna})));
}

TEST(PanTilt, StepHonoursTheMotorLimits) {
  const PanTiltLimits limits = test_limits();
  // Rates beyond the limits are clamped; the UAV's turn adds to the pan (eq. 8); the pan wraps across pi.
  Pointing axis = step_pan_tilt({3.0, 0.0}, {5.0, 5.0}, 0.1, limits, 1.0);
  EXPECT_NEAR(axis.azimuth_rad, wrap_angle(3.0 + 0.5 + 0.1), 1e-15);
  EXPECT_LT(axis.azimuth_rad, 0.0);
  EXPECT_DOUBLE_EQ(axis.elevation_rad, 0.2);
  // The tilt stops at its travel's ends.
  axis = step_pan_tilt({0.0, 0.9}, {0.0, 0.2}, 0.0, limits, 1.0);
  EXPECT_DOUBLE_EQ(axis.elevation_rad, 1.0);
  axis = step_pan_tilt({0.0, -0.2}, {0.0, -0.2}, 0.0, limits, 1.0);
  EXPECT_DOUBLE_EQ(axis.elevation_rad, -0.3);
  // NaN rates hold the motors: the pan turns with the UAV alone.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  axis = step_pan_tilt({1.0, 0.5}, {nan, nan}, 0.25, limits, 2.0);
  EXPECT_DOUBLE_EQ(axis.azimuth_rad, 1.5);
  EXPECT_DOUBLE_EQ(axis.elevation_rad, 0.5);
}

TEST(PanTilt, RatesTowardATargetReachItWithinTheLimitsAndTheShortWay) {
  const PanTiltLimits limits = test_limits();
  // Within reach in one step: reached, the UAV's turn made up for.
  const Pointing near_target{0.3, 0.1};
  PanTiltRates rates = rates_toward({0.0, 0.0}, near_target, 0.2, limits, 1.0);
  Pointing axis = step_pan_tilt({0.0, 0.0}, rates, 0.2, limits, 1.0);
  EXPECT_NEAR(axis.azimuth_rad, 0.3, 1e-15);
  EXPECT_NEAR(axis.elevation_rad, 0.1, 1e-15);
  // Across +-pi the short way (3.0 to -3.0 is +0.28 rad), at the limit.
  rates = rates_toward({3.0, 0.0}, {-3.0, 0.0}, 0.0, limits, 0.1);
  EXPECT_DOUBLE_EQ(rates.pan_radps, 0.5);
  // A tilt beyond the travel: aimed at its end.
  rates = rates_toward({0.0, 0.95}, {0.0, 1.4}, 0.0, limits, 1.0);
  EXPECT_NEAR(rates.tilt_radps, 0.05, 1e-15);
  // A lost target (NaN): the world-frame pan held against the UAV's turn, the tilt still.
  rates = rates_toward({1.0, 0.5}, {std::numeric_limits<double>::quiet_NaN(), 0.0}, 0.25, limits, 1.0);
  EXPECT_DOUBLE_EQ(rates.pan_radps, -0.25);
  EXPECT_DOUBLE_EQ(rates.tilt_radps, 0.0);
}

TEST(PanTilt, RefusesBadLimitsAndShifts) {
  PanTiltAntenna antenna;
  EXPECT_NO_THROW(antenna.validate("uav1.antenna."));
  PanTiltAntenna bad = antenna;
  bad.limits.max_tilt_rate_radps = 0.0;
  EXPECT_THROW(bad.validate("uav1.antenna."), InvalidArgument);
  bad = antenna;
  bad.limits.tilt_min_rad = 0.5;
  bad.limits.tilt_max_rad = 0.4;
  EXPECT_THROW(bad.validate("uav1.antenna."), InvalidArgument);
  bad = antenna;
  bad.limits.tilt_max_rad = 2.0;
  EXPECT_THROW(bad.validate("uav1.antenna."), InvalidArgument);
  bad = antenna;
  bad.elevation_shift_rad = kPi / 2.0;
  EXPECT_THROW(bad.validate("uav1.antenna."), InvalidArgument);
  bad = antenna;
  bad.azimuth_shift_rad = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(bad.validate("uav1.antenna."), InvalidArgument);
}

}  // namespace
}  // namespace acda::model
