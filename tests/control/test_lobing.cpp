// Sequential lobing's codes: the properties the two UAVs rely on (each code without a constant part, the two
// orthogonal over four steps, so that neither UAV reads the other's lobing); the lobes' scaling to the
// bearing's uncertainty, and that uncertainty against its closed form; the range checks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "../support/rejected_field.hpp"
#include "acda/control/lobing.hpp"

namespace acda::control {
namespace {

TEST(SequentialLobing, CodesAreTheDocumentedSignPatterns) {
  const SequentialLobing alternate{.amplitude_rad = 0.2, .code = LobeCode::kAlternate},
      pairs{.amplitude_rad = 0.2, .code = LobeCode::kPairs};
  const double expected_alternate[] = {0.2, -0.2, 0.2, -0.2, 0.2, -0.2, 0.2, -0.2};
  const double expected_pairs[] = {0.2, 0.2, -0.2, -0.2, 0.2, 0.2, -0.2, -0.2};
  for (long i = 0; i < 8; ++i) {
    EXPECT_EQ(alternate.offset_rad(i, 1.0), expected_alternate[i]) << i;
    EXPECT_EQ(pairs.offset_rad(i, 1.0), expected_pairs[i]) << i;
  }
}

TEST(SequentialLobing, CodesHaveNoConstantPartAndAreOrthogonalOverFourSteps) {
  const SequentialLobing alternate{.amplitude_rad = 1.0, .code = LobeCode::kAlternate},
      pairs{.amplitude_rad = 1.0, .code = LobeCode::kPairs};
  for (long start = 0; start < 8; start += 4) {
    double sum_alternate = 0.0, sum_pairs = 0.0, cross = 0.0;
    for (long i = start; i < start + 4; ++i) {
      sum_alternate += alternate.offset_rad(i, 0.0);
      sum_pairs += pairs.offset_rad(i, 0.0);
      cross += alternate.offset_rad(i, 0.0) * pairs.offset_rad(i, 0.0);
    }
    EXPECT_EQ(sum_alternate, 0.0);
    EXPECT_EQ(sum_pairs, 0.0);
    EXPECT_EQ(cross, 0.0);
  }
}

TEST(SequentialLobing, ShrinksToTheBearingUncertaintyUpToTheAmplitude) {
  const SequentialLobing scaled{.amplitude_rad = 0.2, .bearing_sigmas = 3.0, .code = LobeCode::kAlternate};
  EXPECT_DOUBLE_EQ(scaled.offset_rad(0, 0.01), 0.03);
  EXPECT_DOUBLE_EQ(scaled.offset_rad(1, 0.01), -0.03);
  EXPECT_DOUBLE_EQ(scaled.offset_rad(0, 1.0), 0.2);
  EXPECT_DOUBLE_EQ(scaled.offset_rad(0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(scaled.offset_rad(0, std::nan("")), 0.2);  // unknown: the full lobe
  EXPECT_DOUBLE_EQ(scaled.offset_rad(0, std::numeric_limits<double>::infinity()), 0.2);
}

// To first order the bearing's spread is the position's spread across the line of sight over the range:
// along x it is sigma_y / r, along y sigma_x / r, and a rotation of the whole picture changes nothing.
TEST(BearingStandardDeviation, IsTheCrossRangeSpreadOverTheRange) {
  const Eigen::Matrix2d covariance = Eigen::Vector2d(9.0, 4.0).asDiagonal();  // sigma_x 3 m, sigma_y 2 m
  EXPECT_NEAR(bearing_standard_deviation_rad({0.0, 0.0}, {100.0, 0.0}, covariance), 0.02, 1e-15);
  EXPECT_NEAR(bearing_standard_deviation_rad({5.0, 5.0}, {5.0, -45.0}, covariance), 0.06, 1e-15);
  const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(0.7).toRotationMatrix();
  EXPECT_NEAR(bearing_standard_deviation_rad({0.0, 0.0}, rotation * Eigen::Vector2d(100.0, 0.0),
                                             rotation * covariance * rotation.transpose()),
              0.02, 1e-15);
  EXPECT_TRUE(std::isinf(bearing_standard_deviation_rad({1.0, 2.0}, {1.0, 2.0}, covariance)));
  EXPECT_TRUE(std::isinf(bearing_standard_deviation_rad({std::nan(""), 2.0}, {1.0, 2.0}, covariance)));
}

TEST(SequentialLobing, OutOfRangeOptionsAreRejectedNamingTheField) {
  const auto field = [](double amplitude, double sigmas) {
    return testing_support::rejected_field(
        [&] { SequentialLobing{.amplitude_rad = amplitude, .bearing_sigmas = sigmas}.validate("lobing."); });
  };
  EXPECT_EQ(field(0.0, 0.0), "");
  EXPECT_EQ(field(0.3, 3.0), "");
  EXPECT_EQ(field(-0.1, 0.0), "lobing.amplitude_rad");
  EXPECT_EQ(field(0.5 * M_PI, 0.0), "lobing.amplitude_rad");
  EXPECT_EQ(field(std::nan(""), 0.0), "lobing.amplitude_rad");
  EXPECT_EQ(field(0.2, -1.0), "lobing.bearing_sigmas");
  EXPECT_EQ(field(0.2, std::nan("")), "lobing.bearing_sigmas");
}

}  // namespace
}  // namespace acda::control
