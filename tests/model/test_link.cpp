#include "acda/model/link.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "acda/model/angles.hpp"

namespace acda::model {
namespace {

TEST(LinkBudget, FreeSpaceLossMatchesTheTabulatedFormula) {
  // FSPL(dB) = 20 log10(d/km) + 20 log10(f/MHz) + 32.4478 (the usual engineering form).
  LinkBudget link;
  for (double d : {1.0, 40.0, 1000.0}) {
    const double fspl = 20.0 * std::log10(d / 1000.0) + 20.0 * std::log10(5800.0) + 32.4478;
    EXPECT_NEAR(-link.free_space_gain_db(d), fspl, 1e-3) << d;
  }
  EXPECT_NEAR(link.wavelength_m(), 0.0517, 1e-4);
}

TEST(LinkBudget, DistanceIsClampedInTheNearField) {
  LinkBudget link;
  EXPECT_DOUBLE_EQ(link.free_space_gain_db(0.0), link.free_space_gain_db(1.0));
  EXPECT_TRUE(std::isfinite(link.free_space_gain_db(0.0)));
}

class RssiTest : public ::testing::Test {
 protected:
  LinkBudget link;
  AntennaInEnvironment antenna_a{AntennaPattern{}, 0.3};
  AntennaInEnvironment antenna_b{AntennaPattern{}, -0.2};
};

TEST_F(RssiTest, FallsSixDecibelsPerDoublingOfDistance) {
  const Eigen::Vector2d a(0.0, 0.0);
  for (double d : {10.0, 40.0, 200.0}) {
    const Eigen::Vector2d b(d, 0.0), b2(2.0 * d, 0.0);
    // Antennas on their optimal headings at both distances (gamma does not change along the x axis).
    const double near = rssi_dbm(link, {a, 0.3, &antenna_a}, {b, kPi - 0.2, &antenna_b});
    const double far = rssi_dbm(link, {a, 0.3, &antenna_a}, {b2, kPi - 0.2, &antenna_b});
    EXPECT_NEAR(near - far, 20.0 * std::log10(2.0), 1e-12);
    EXPECT_NEAR(near - far, 6.0206, 1e-4);
  }
}

TEST_F(RssiTest, PeaksWhereTheAntennaPointsAtGammaPlusItsShift) {
  const Eigen::Vector2d a(3.0, -4.0), b(30.0, 25.0);
  const double line_of_sight = std::atan2(25.0 + 4.0, 30.0 - 3.0);
  double best_heading = 0.0, best_rssi = -1e9;
  for (int i = 0; i < 200000; ++i) {
    const double heading = -kPi + 2.0 * kPi * i / 200000.0;
    const double r = rssi_dbm(link, {a, heading, &antenna_a}, {b, 0.0, &antenna_b});
    if (r > best_rssi)
      best_rssi = r, best_heading = heading;
  }
  EXPECT_NEAR(best_heading, line_of_sight + 0.3, 2.0 * kPi / 200000.0);
  EXPECT_NEAR(optimal_antenna_heading(a, b, 0.3), line_of_sight + 0.3, 1e-15);
}

TEST_F(RssiTest, AlignedLinkAddsBothMaximumGains) {
  const Eigen::Vector2d a(0.0, 0.0), b(40.0, 0.0);
  const double r = rssi_dbm(link, {a, 0.3, &antenna_a}, {b, kPi - 0.2, &antenna_b});
  EXPECT_NEAR(r, 20.0 + link.free_space_gain_db(40.0) + 26.0, 1e-12);
  const double reciprocal = rssi_dbm(link, {b, kPi - 0.2, &antenna_b}, {a, 0.3, &antenna_a});
  EXPECT_DOUBLE_EQ(r, reciprocal);
}

TEST(OptimalHeading, UsesAtan2InAllFourQuadrantsAndWraps) {
  const Eigen::Vector2d o(0.0, 0.0);
  EXPECT_NEAR(optimal_antenna_heading(o, {-1.0, -1.0}, 0.0), -0.75 * kPi, 1e-15);
  EXPECT_NEAR(optimal_antenna_heading(o, {-1.0, 1.0}, 0.0), 0.75 * kPi, 1e-15);
  EXPECT_NEAR(optimal_antenna_heading(o, {-1.0, 1e-9}, 0.3), -kPi + 0.3 - 1e-9, 1e-12);
}

}  // namespace
}  // namespace acda::model
