// The 3-D maneuver's mappings: on the level special case each is its 2-D twin (paper_mappings.hpp); the
// altitude's closed form and its limits; the mean altitude through a Gauss rule of the 3-input pdf, against
// its closed form; bad settings refused by their fields.
#include <cmath>

#include <gtest/gtest.h>

#include "../support/rejected_field.hpp"
#include "acda/model/flight_mappings_3d.hpp"
#include "acda/uq/expectation.hpp"
#include "acda/uq/mpcm.hpp"

namespace acda::model {
namespace {

using testing_support::rejected_field;

/// Table II's 2-D look-ahead with both antennas turning and the local UAV turning, and its level 3-D twin.
struct TwinSettings {
  LinkLookAhead flat;
  LinkLookAhead3d level;
};

TwinSettings twins() {
  TwinSettings t;
  t.flat.local_maneuver = {12.5, 0.004};
  t.flat.local_antenna.environment_shift_rad = 0.3;
  t.flat.remote_antenna.environment_shift_rad = -0.2;
  t.flat.remote_state = UavState(40.0, 5.0, 0.5);
  t.flat.local_antenna_heading_rad = 0.1;
  t.flat.remote_antenna_heading_rad = 2.9;
  t.flat.local_antenna_rate_radps = 0.2;
  t.flat.remote_antenna_rate_radps = -0.3;
  t.level.link = t.flat.link;
  t.level.window = t.flat.window;
  t.level.local_state = UavState3d(0.0, 0.0, 0.0, 100.0);
  t.level.local_maneuver = t.flat.local_maneuver;
  t.level.local_axis = {0.1, 0.0};
  t.level.local_rates = {0.2, 0.0};
  t.level.local_antenna.pattern = t.flat.local_antenna.pattern;
  t.level.local_antenna.azimuth_shift_rad = 0.3;
  t.level.remote_state = UavState3d(40.0, 5.0, 0.5, 100.0);
  t.level.remote_axis = {2.9, 0.0};
  t.level.remote_rates = {-0.3, 0.0};
  t.level.remote_antenna.pattern = t.flat.remote_antenna.pattern;
  t.level.remote_antenna.azimuth_shift_rad = -0.2;
  return t;
}

TEST(FlightMappings3d, LevelFlightIsTheTwoDimensionalLookAhead) {
  const TwinSettings t = twins();
  const DiscountedRssi flat(t.flat);
  const DiscountedRssi3d level(t.level);
  for (const double speed : {10.0, 12.5, 15.0})
    for (const double curvature : {-0.02, 0.0, 0.013}) {
      const Eigen::Vector2d m2(speed, curvature);
      const Eigen::Vector3d m3(speed, curvature, 0.0);
      // The gains by the angle off the axis (acos of a cosine) against the angle difference: 1e-9 dB.
      EXPECT_NEAR(level(m3), flat(m2), 1e-9) << speed << " " << curvature;
    }
}

TEST(FlightMappings3d, AClimbingRemoteOffTheAxisLosesGain) {
  // The local antenna held on the remote's line of sight, no shifts: the remote climbing away from the
  // axis has less RSSI than it has level, at any speed.
  LinkLookAhead3d setting;
  setting.window.steps = 3;
  setting.remote_axis = {M_PI, 0.0};
  const DiscountedRssi3d rssi(setting);
  for (const double speed : {10.0, 15.0})
    EXPECT_LT(rssi(Eigen::Vector3d(speed, 0.0, 4.0)), rssi(Eigen::Vector3d(speed, 0.0, 0.0)));
}

TEST(FlightMappings3d, TheAltitudeIsTheClimbTimesTheTimeWithinItsLimits) {
  MultiStepPrediction3d prediction;
  prediction.state = UavState3d(3.0, -2.0, 0.7, 100.0);
  prediction.steps = 7;
  prediction.step_s = 0.5;
  const Eigen::Vector3d climbing = prediction(Eigen::Vector3d(12.0, 0.01, 2.5));
  EXPECT_NEAR(climbing[2], 100.0 + 2.5 * 7 * 0.5, 1e-12);
  // The horizontal position is the 2-D prediction's, to the bit.
  const UavState flat = predict_steps(prediction.state.head<3>(), 12.0, 0.01, 0.5, 7);
  EXPECT_EQ(climbing.head<2>(), flat.head<2>());
  // Held at the limits.
  EXPECT_EQ(prediction(Eigen::Vector3d(12.0, 0.0, 500.0))[2], prediction.vertical.altitude_max_m);
  EXPECT_EQ(prediction(Eigen::Vector3d(12.0, 0.0, -500.0))[2], prediction.vertical.altitude_min_m);
}

TEST(FlightMappings3d, TheMeanAltitudeThroughTheThreeInputPdf) {
  // E[altitude] = z0 + N delta E[c] (the climb limits out of reach of the rule's nodes), for the 3-input pdf
  // of maneuver_distribution_3d on any Gauss rule; and the mean position's x, y as the 2-D one's on the
  // same speed and curvature rule (the horizontal does not depend on c).
  MobilityModel horizontal;
  VerticalMobility vertical;
  vertical.climb_rate_mean_mps = 0.4;
  vertical.climb_rate_std_mps = 1.0;
  const uq::JointDistribution joint = maneuver_distribution_3d(horizontal, vertical);
  MultiStepPrediction3d prediction;
  prediction.vertical = vertical;
  const Eigen::VectorXd mean = uq::expectation(prediction, uq::MpcmBackend({{5, 5, 4}}).generate(joint)).mean;
  EXPECT_NEAR(mean[2], 100.0 + 5 * 1.0 * 0.4, 1e-9);
  const uq::JointDistribution flat = horizontal.maneuver_distribution();
  const MultiStepPrediction two_d{prediction.state.head<3>(), 1.0, 5};
  const Eigen::VectorXd flat_mean = uq::expectation(two_d, uq::MpcmBackend({{5, 5}}).generate(flat)).mean;
  EXPECT_NEAR(mean[0], flat_mean[0], 1e-9);
  EXPECT_NEAR(mean[1], flat_mean[1], 1e-9);
}

TEST(FlightMappings3d, BadSettingsAreRefusedByTheirFields) {
  LinkLookAhead3d setting;
  setting.remote_state[3] = NAN;
  EXPECT_EQ(rejected_field([&] { DiscountedRssi3d{setting}; }), "look_ahead.remote_state");
  setting = {};
  setting.local_axis.elevation_rad = INFINITY;
  EXPECT_EQ(rejected_field([&] { DiscountedRssi3d{setting}; }), "look_ahead.local_axis.elevation_rad");
  setting = {};
  setting.remote_rates.tilt_radps = NAN;
  EXPECT_EQ(rejected_field([&] { DiscountedRssi3d{setting}; }), "look_ahead.remote_rates.tilt_radps");
  setting = {};
  setting.window.discount = 0.0;
  EXPECT_EQ(rejected_field([&] { DiscountedRssi3d{setting}; }), "look_ahead.window.discount");
  setting = {};
  setting.vertical.altitude_max_m = 0.0;
  EXPECT_EQ(rejected_field([&] { DiscountedRssi3d{setting}; }), "look_ahead.vertical.altitude_max_m");
}

}  // namespace
}  // namespace acda::model
