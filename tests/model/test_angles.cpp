#include "acda/model/angles.hpp"

#include "../../lib/src/model/angles_kernel.hpp"
#include "acda/uq/batch_math.hpp"

#include <cmath>
#include <limits>
#include <vector>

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

// The batch wrap against wrap_angle bit for bit: within a turn of the range (its exact one-turn pass),
// the boundaries +-pi and +-3 pi, and beyond a turn, NaN and infinity (wrap_angle itself).
TEST(WrapAngles, IsWrapAngleBitForBit) {
  std::vector<double> within, beyond;
  for (int i = -3000; i <= 3000; ++i)
    within.push_back(i * (2.999 * kPi / 3000.0));
  for (const double edge : {kPi, -kPi, 2.0 * kPi, -2.0 * kPi}) {
    within.push_back(edge);
    within.push_back(std::nextafter(edge, 0.0));
    within.push_back(std::nextafter(edge, 2.0 * edge));
  }
  beyond = within;
  for (const double far : {3.0 * kPi, -3.0 * kPi, 1e6, -1e300, std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity()})
    beyond.push_back(far);
  // wrap_angles, and its one-turn pass in both of its builds (the portable loop, the one compiled for AVX2,
  // which wrap_angles runs where the CPU has it); the pass leaves a batch with an angle beyond a turn as it
  // is.
  const auto portable = [](double* a, std::ptrdiff_t n) {
    if (!detail::wrap_within_a_turn(a, n))
      for (std::ptrdiff_t i = 0; i < n; ++i)
        a[i] = wrap_angle(a[i]);
  };
  const auto wide = [](double* a, std::ptrdiff_t n) {
    if (!detail::wrap_within_a_turn_avx2(a, n))
      for (std::ptrdiff_t i = 0; i < n; ++i)
        a[i] = wrap_angle(a[i]);
  };
  const bool avx2 = uq::batch_math_supported(uq::BatchMathKernel::kAvx2);
  std::vector<double> untouched = beyond;
  EXPECT_FALSE(detail::wrap_within_a_turn(untouched.data(), static_cast<std::ptrdiff_t>(untouched.size())));
  for (std::size_t i = 0; i < beyond.size(); ++i)
    EXPECT_TRUE(untouched[i] == beyond[i] || std::isnan(beyond[i])) << i;
  for (std::vector<double>* angles : {&within, &beyond})
    for (int build = 0; build < (avx2 ? 3 : 2); ++build) {
      std::vector<double> wrapped = *angles;
      const auto n = static_cast<std::ptrdiff_t>(wrapped.size());
      if (build == 0)
        wrap_angles(wrapped.data(), n);
      else if (build == 1)
        portable(wrapped.data(), n);
      else
        wide(wrapped.data(), n);
      for (std::size_t i = 0; i < wrapped.size(); ++i) {
        const double expected = wrap_angle((*angles)[i]);
        if (std::isnan(expected))
          EXPECT_TRUE(std::isnan(wrapped[i])) << (*angles)[i];
        else
          EXPECT_EQ(wrapped[i], expected) << (*angles)[i] << " build " << build;
      }
    }
}

}  // namespace
}  // namespace acda::model
