// The paper's mappings of the remote UAV's maneuver: eq. (18), the N-step prediction, eq. (26).
#include <cmath>

#include <gtest/gtest.h>

#include "acda/error.hpp"
#include "acda/model/paper_mappings.hpp"

namespace acda::model {
namespace {

TEST(PaperMappings, OneStepAfterASwitchIsEquationFour) {
  const UavState state(3.0, -2.0, 0.4);
  const double v = 12.0, kappa = 0.01, delta = 1.0;
  const UavState next = predict_after_switch(state, v, kappa, delta);
  EXPECT_NEAR(next[kStateX], 3.0 + v * delta * std::cos(0.4), 1e-12);
  EXPECT_NEAR(next[kStateY], -2.0 + v * delta * std::sin(0.4), 1e-12);
  EXPECT_NEAR(next[kStateHeading], 0.4 + v * kappa * delta, 1e-12);
  const Eigen::Vector2d maneuver(v, kappa);
  EXPECT_EQ((OneStepPrediction{state, delta}(maneuver)), next);
}

TEST(PaperMappings, StepsOfTheExactArcStayOnTheTurningCircle) {
  const UavState start(0.0, 0.0, 0.2);
  const double v = 11.0, kappa = 0.02, delta = 0.5;
  const int steps = 7;
  const UavState end = predict_steps(start, v, kappa, delta, steps, MotionIntegrator::kExactArc);
  const double turned = 0.2 + v * kappa * delta * steps;  // circle of radius 1 / kappa
  EXPECT_NEAR(end[kStateX], (std::sin(turned) - std::sin(0.2)) / kappa, 1e-9);
  EXPECT_NEAR(end[kStateY], -(std::cos(turned) - std::cos(0.2)) / kappa, 1e-9);
  EXPECT_NEAR(end[kStateHeading], turned, 1e-12);
  EXPECT_EQ(predict_steps(start, v, kappa, delta, 0), start);
  EXPECT_EQ(
      (MultiStepPrediction{start, delta, steps, MotionIntegrator::kExactArc}(Eigen::Vector2d(v, kappa))),
      end);
}

// Both antennas on the line of sight along x, no environment shift: each gains G_max, so
// z_R[l] = P_t + 20 log10(lambda / (4 pi d_l)) + 2 G_max with the remote UAV flying straight away.
TEST(PaperMappings, DiscountedRssiSumsTheFreeSpaceLinkOverTheWindow) {
  LinkLookAhead setting;
  setting.remote_state = UavState(40.0, 0.0, 0.0);
  setting.local_antenna_heading_rad = 0.0;
  setting.remote_antenna_heading_rad = M_PI;
  setting.window.steps = 5;
  setting.window.discount = 0.9;
  const double v = 12.0, lambda = 299792458.0 / setting.link.carrier_frequency_hz;
  double expected = 0.0;
  for (int l = 0; l <= 5; ++l) {
    const double d = 40.0 + v * l;
    expected += std::pow(0.9, l) * (setting.link.tx_power_dbm + 20.0 * std::log10(lambda / (4.0 * M_PI * d)) +
                                    2.0 * setting.local_antenna.pattern.gain_max_dbi);
  }
  EXPECT_NEAR(discounted_rssi_sum(setting, v, 0.0), expected, 1e-9);
  EXPECT_NEAR(DiscountedRssi(setting)(Eigen::Vector2d(v, 0.0)), expected, 1e-9);
}

TEST(PaperMappings, DiscountedRssiOfAStillLinkIsAGeometricSeries) {
  LinkLookAhead setting;
  setting.remote_state = UavState(30.0, 10.0, 1.0);
  setting.local_antenna_heading_rad = 0.3;
  setting.window.steps = 4;
  setting.window.discount = 0.8;
  LinkLookAhead now = setting;
  now.window.steps = 0;
  const double single = discounted_rssi_sum(now, 0.0, 0.01);
  EXPECT_NEAR(discounted_rssi_sum(setting, 0.0, 0.01), single * (1.0 - std::pow(0.8, 5)) / (1.0 - 0.8), 1e-9);
}

TEST(PaperMappings, DiscountedRssiRejectsABadWindow) {
  LinkLookAhead setting;
  setting.window.discount = 0.0;
  EXPECT_THROW(DiscountedRssi{setting}, InvalidArgument);
  setting.window.discount = 0.9;
  setting.window.steps = -1;
  EXPECT_THROW(DiscountedRssi{setting}, InvalidArgument);
}

}  // namespace
}  // namespace acda::model
