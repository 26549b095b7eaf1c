#include "acda/model/gps.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "../support/rejected_field.hpp"
#include "acda/error.hpp"

namespace acda::model {
namespace {

TEST(Gps, MeanDistanceErrorIsSigmaTimesSqrtPiOverTwo) {
  GpsModel gps;  // 1 m per axis
  Rng rng = make_stream(11, 3);
  const UavState truth(5.0, 7.0, 0.1);
  const int n = 40000;
  double sum = 0.0, sum_squares = 0.0;
  for (int i = 0; i < n; ++i) {
    const double error = (*measure_gps(truth, gps, 0.0, rng) - truth.head<2>()).norm();
    sum += error;
    sum_squares += error * error;
  }
  // Rayleigh(sigma): mean sigma sqrt(pi/2) = 1.2533 sigma (Table I's raw GPS 1.25 m), variance (4-pi)/2
  // sigma^2.
  const double se = std::sqrt((4.0 - M_PI) / 2.0 / n);
  EXPECT_NEAR(sum / n, std::sqrt(M_PI / 2.0), 4.0 * se);
  EXPECT_NEAR(sum_squares / n, 2.0, 4.0 * 2.0 / std::sqrt(n));  // E|e|^2 = 2 sigma^2, sd 2 sigma^2
}

TEST(Gps, DeniedWindowsAreHalfOpenAndDoNotShiftLaterNoise) {
  GpsModel gps;
  gps.denied_windows = {{10.0, 20.0}};
  EXPECT_TRUE(gps.available(9.999));
  EXPECT_FALSE(gps.available(10.0));
  EXPECT_FALSE(gps.available(19.999));
  EXPECT_TRUE(gps.available(20.0));

  GpsModel always;
  Rng with_gap = make_stream(12, 3), without_gap = make_stream(12, 3);
  const UavState truth = UavState::Zero();
  for (int k = 0; k < 30; ++k) {
    const auto gapped = measure_gps(truth, gps, k, with_gap);
    const auto full = measure_gps(truth, always, k, without_gap);
    EXPECT_EQ(gapped.has_value(), k < 10 || k >= 20);
    if (gapped) {
      EXPECT_EQ(*gapped, *full);
    }
  }
}

TEST(Gps, RejectsNonPositiveNoiseAndInvertedWindows) {
  GpsModel gps;
  gps.noise_std_m = 0.0;
  EXPECT_THROW(gps.validate("uav1.gps."), InvalidArgument);
  gps = GpsModel{};
  gps.denied_windows = {{5.0, 2.0}};
  EXPECT_EQ(testing_support::rejected_field([&] { gps.validate("uav1.gps."); }),
            "uav1.gps.denied_windows[0]");
}

}  // namespace
}  // namespace acda::model
