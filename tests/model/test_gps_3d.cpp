// GPS in 3-D: the horizontal fix is measure_gps's on the same stream; the altitude's error has its own
// standard deviation (a statistic over 10^5 fixes, bounds of 5 standard errors); a denied window gives
// nothing but draws as many normals; bad noise refused.
#include "acda/model/gps_3d.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <boost/random/normal_distribution.hpp>

#include "acda/error.hpp"

namespace acda::model {
namespace {

TEST(Gps3d, TheHorizontalFixIsMeasureGpsOnTheSameStream) {
  GpsModel3d gps;
  gps.horizontal.noise_std_m = 1.5;
  Rng rng = make_stream(3, 0), flat = make_stream(3, 0);
  boost::random::normal_distribution<double> vertical(0.0, gps.vertical_noise_std_m);
  const UavState3d state(10.0, -4.0, 0.3, 150.0);
  for (int k = 0; k < 50; ++k) {
    const auto fix = measure_gps_3d(state, gps, k, rng);
    const auto plane = measure_gps(state.head<3>(), gps.horizontal, k, flat);
    const double altitude = 150.0 + vertical(flat);
    ASSERT_TRUE(fix && plane);
    EXPECT_EQ(fix->head<2>(), *plane);
    EXPECT_EQ((*fix)[2], altitude);
  }
}

TEST(Gps3d, TheAltitudeErrorHasItsOwnStandardDeviation) {
  GpsModel3d gps;
  gps.vertical_noise_std_m = 3.0;
  Rng rng = make_stream(7, 0);
  constexpr int kFixes = 100000;
  double sum = 0.0, squares = 0.0, horizontal_squares = 0.0;
  for (int k = 0; k < kFixes; ++k) {
    const auto fix = measure_gps_3d(UavState3d(0.0, 0.0, 0.0, 100.0), gps, k, rng);
    const double error = (*fix)[2] - 100.0;
    sum += error;
    squares += error * error;
    horizontal_squares += (*fix)[0] * (*fix)[0];
  }
  EXPECT_NEAR(sum / kFixes, 0.0, 5.0 * 3.0 / std::sqrt(kFixes));
  EXPECT_NEAR(squares / kFixes, 9.0, 5.0 * 9.0 * std::sqrt(2.0 / kFixes));
  EXPECT_NEAR(horizontal_squares / kFixes, 1.0, 5.0 * std::sqrt(2.0 / kFixes));
  EXPECT_EQ(gps.covariance(), Eigen::Vector3d(1.0, 1.0, 9.0).asDiagonal().toDenseMatrix());
}

TEST(Gps3d, ADeniedWindowGivesNothingButDrawsAsManyNormals) {
  GpsModel3d gps;
  gps.horizontal.denied_windows = {{5.0, 10.0}};
  Rng denied = make_stream(11, 0), open = make_stream(11, 0);
  const UavState3d state(1.0, 2.0, 0.0, 50.0);
  EXPECT_FALSE(measure_gps_3d(state, gps, 7.0, denied));
  ASSERT_TRUE(measure_gps_3d(state, gps, 2.0, open));
  EXPECT_EQ(*measure_gps_3d(state, gps, 12.0, denied), *measure_gps_3d(state, gps, 12.0, open));
}

TEST(Gps3d, RefusesBadNoise) {
  GpsModel3d gps;
  EXPECT_NO_THROW(gps.validate("uav1.gps."));
  gps.vertical_noise_std_m = 0.0;
  EXPECT_THROW(gps.validate("uav1.gps."), InvalidArgument);
  gps.vertical_noise_std_m = 2.0;
  gps.horizontal.noise_std_m = -1.0;
  EXPECT_THROW(gps.validate("uav1.gps."), InvalidArgument);
}

}  // namespace
}  // namespace acda::model
