#include "acda/model/antenna.hpp"

#include <cmath>
#include <complex>

#include <gtest/gtest.h>

#include "acda/error.hpp"
#include "acda/model/angles.hpp"

namespace acda::model {
namespace {

// Independent evaluation: the array factor as the phasor sum of n elements with progressive phase psi,
// referred to the array centre (which makes it real), instead of the closed-form ratio of sines.
double phasor_sum_array_factor(const AntennaPattern& pattern, double offset_rad) {
  const int n = pattern.element_count;
  const double psi = 2.0 * kPi * pattern.element_spacing_wavelengths * (std::cos(offset_rad) - 1.0) - kPi / n;
  std::complex<double> sum = 0.0;
  for (int m = 0; m < n; ++m)
    sum += std::polar(1.0, (m - (n - 1) / 2.0) * psi);
  EXPECT_NEAR(sum.imag(), 0.0, 1e-12);
  return std::sin(kPi / (2.0 * n)) * sum.real();
}

TEST(AntennaPattern, GainIsGainMaxOnTheBeamAxis) {
  AntennaPattern pattern;
  EXPECT_NEAR(pattern.array_factor(0.0), 1.0, 1e-15);
  EXPECT_NEAR(pattern.gain_dbi(0.0), 13.0, 1e-13);
}

TEST(AntennaPattern, ArrayFactorDerivativeMatchesCentralDifferences) {
  for (const int elements : {1, 2, 5, 8, 13}) {
    AntennaPattern shape;
    shape.element_count = elements;
    for (const double spacing : {0.1, 0.3}) {
      shape.element_spacing_wavelengths = spacing;
      for (double offset = -3.1; offset <= 3.1; offset += 0.173) {
        const double h = 1e-6;
        const double difference = (shape.array_factor(offset + h) - shape.array_factor(offset - h)) / (2 * h);
        double derivative;
        EXPECT_NEAR(array_factor_with_derivative(shape, offset, derivative), shape.array_factor(offset),
                    1e-13);
        EXPECT_NEAR(derivative, difference, 1e-7)
            << "n " << elements << ", d " << spacing << ", offset " << offset;
      }
    }
  }
}

TEST(AntennaPattern, IsSymmetricAndPeriodic) {
  AntennaPattern pattern;
  for (double a = 0.05; a < kPi; a += 0.1) {
    EXPECT_DOUBLE_EQ(pattern.gain_dbi(a), pattern.gain_dbi(-a));
    EXPECT_NEAR(pattern.gain_dbi(a), pattern.gain_dbi(a + 2.0 * kPi), 1e-12);
    EXPECT_LT(pattern.gain_dbi(a), 13.0);
  }
}

TEST(AntennaPattern, MinusThreeDecibelBeamwidthIsAbout45Degrees) {
  AntennaPattern pattern;
  // Bisection for the -3 dB point on (0, 60 deg), where the main lobe falls monotonically.
  double lo = 0.0, hi = 60.0 * kPi / 180.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (pattern.gain_dbi(mid) > 10.0 ? lo : hi) = mid;
  }
  const double beamwidth_deg = 2.0 * lo * 180.0 / kPi;
  EXPECT_GT(beamwidth_deg, 40.0);
  EXPECT_LT(beamwidth_deg, 50.0);
}

TEST(AntennaPattern, MatchesThePhasorSumAtSeveralAngles) {
  AntennaPattern pattern;
  for (double degrees : {0.0, 5.0, 20.0, 45.0, 68.0, 100.0, 151.0, 180.0}) {
    const double a = degrees * kPi / 180.0;
    EXPECT_NEAR(pattern.array_factor(a), phasor_sum_array_factor(pattern, a), 1e-13) << degrees;
  }
  AntennaPattern other;
  other.element_count = 5;
  other.element_spacing_wavelengths = 0.25;
  for (double a : {0.1, 0.7, 2.0})
    EXPECT_NEAR(other.array_factor(a), phasor_sum_array_factor(other, a), 1e-13);
}

TEST(AntennaPattern, DipsBelowGainMinInTheSideRegionAsDocumented) {
  AntennaPattern pattern;
  EXPECT_LT(pattern.array_factor(100.0 * kPi / 180.0), -0.3);
  EXPECT_LT(pattern.gain_dbi(100.0 * kPi / 180.0), pattern.gain_min_dbi);
  EXPECT_GT(pattern.array_factor(60.0 * kPi / 180.0), 0.0);
}

TEST(AntennaPattern, SingularPhaseUsesTheLimit) {
  // psi = 0 at the axis when the element phase pi/n is cancelled: n = 1 element gives AF = sin(pi/2) * 1.
  AntennaPattern single;
  single.element_count = 1;
  EXPECT_NEAR(single.array_factor(0.3), 1.0, 1e-15);
  EXPECT_TRUE(std::isfinite(single.gain_dbi(0.0)));
}

TEST(AntennaPattern, RejectsBadParameters) {
  AntennaPattern pattern;
  pattern.gain_min_dbi = 20.0;
  EXPECT_THROW(pattern.validate("a."), InvalidArgument);
  pattern = AntennaPattern{};
  pattern.element_count = 0;
  EXPECT_THROW(pattern.validate("a."), InvalidArgument);
  pattern = AntennaPattern{};
  pattern.element_spacing_wavelengths = -0.1;
  EXPECT_THROW(pattern.validate("a."), InvalidArgument);
}

TEST(AntennaHeading, FollowsEquationEightAndWraps) {
  EXPECT_NEAR(step_antenna_heading(0.5, 0.2, 0.1, 1.0), 0.8, 1e-15);
  EXPECT_NEAR(step_antenna_heading(kPi - 0.05, 0.1, 0.0, 1.0), -kPi + 0.05, 1e-12);
}

TEST(AntennaHeading, MotorLimitClampsAndNanHolds) {
  EXPECT_DOUBLE_EQ(clamp_control_rate(3.0, kPi / 2), kPi / 2);
  EXPECT_DOUBLE_EQ(clamp_control_rate(-3.0, kPi / 2), -kPi / 2);
  EXPECT_DOUBLE_EQ(clamp_control_rate(0.4, kPi / 2), 0.4);
  EXPECT_DOUBLE_EQ(clamp_control_rate(std::nan(""), kPi / 2), 0.0);
}

}  // namespace
}  // namespace acda::model
