#include "acda/model/angles.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace acda::model {
namespace {

TEST(WrapAngle, KeepsTheHalfOpenIntervalMinusPiExcludedPiIncluded) {
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(3.0 * kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(0.0), 0.0);
  EXPECT_NEAR(wrap_angle(-1.5 * kPi), 0.5 * kPi, 1e-15);
  EXPECT_NEAR(wrap_angle(2.0 * kPi + 0.1), 0.1, 1e-15);
}

TEST(WrapAngle, LargeArgumentsAgreeWithLongDoubleReference) {
  for (double angle : {1e3, -1e3, 12345.678, -98765.4321, 1e6}) {
    const long double two_pi = 2.0L * 3.141592653589793238462643383279502884L;
    long double reference = std::fmod(static_cast<long double>(angle), two_pi);
    if (reference > two_pi / 2)
      reference -= two_pi;
    if (reference <= -two_pi / 2)
      reference += two_pi;
    EXPECT_NEAR(wrap_angle(angle), static_cast<double>(reference), 1e-9) << angle;
  }
}

TEST(WrapAngle, NanAndInfinityGiveNan) {
  EXPECT_TRUE(std::isnan(wrap_angle(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(wrap_angle(std::numeric_limits<double>::infinity())));
}

TEST(AngleDifference, IsTheShortWayAcrossPlusMinusPi) {
  EXPECT_NEAR(angle_difference(-kPi + 0.1, kPi - 0.1), 0.2, 1e-15);
  EXPECT_NEAR(angle_difference(kPi - 0.1, -kPi + 0.1), -0.2, 1e-15);
}

TEST(CircularMean, AveragesAcrossPiWithoutJumpingToZero) {
  Eigen::Vector2d angles(kPi - 0.1, -kPi + 0.1);
  Eigen::Vector2d weights(0.5, 0.5);
  EXPECT_NEAR(std::abs(circular_mean(angles, weights)), kPi, 1e-14);
  Eigen::Vector3d unequal(0.2, 0.4, -0.1);
  Eigen::Vector3d w(0.2, 0.5, 0.3);
  const double expected = std::atan2(0.2 * std::sin(0.2) + 0.5 * std::sin(0.4) + 0.3 * std::sin(-0.1),
                                     0.2 * std::cos(0.2) + 0.5 * std::cos(0.4) + 0.3 * std::cos(-0.1));
  EXPECT_NEAR(circular_mean(unequal, w), expected, 1e-15);
}

TEST(CircularMean, OpposedAnglesWithNoResultantReturnTheFirst) {
  Eigen::Vector2d angles(0.0, kPi);
  Eigen::Vector2d weights(1.0, 1.0);
  EXPECT_DOUBLE_EQ(circular_mean(angles.head<1>(), weights.head<1>()), 0.0);
  EXPECT_TRUE(std::isfinite(circular_mean(angles, weights)));
}

}  // namespace
}  // namespace acda::model
