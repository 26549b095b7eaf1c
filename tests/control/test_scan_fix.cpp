// Where a finished scan puts the remote: on the strongest heading less the shift, at the range the free-space
// law (20 dB a decade) gives for the strongest RSSI, with the spread the header states.
#include <gtest/gtest.h>

#include <cmath>

#include "acda/control/scan_fix.hpp"
#include "acda/model/angles.hpp"
#include "acda/model/link.hpp"

namespace acda::control {
namespace {

TEST(ScanFix, PutsTheRemoteAtTheFreeSpaceRangeOnTheShiftedHeading) {
  const estimation::RssiModel rssi;
  const Eigen::Vector2d own(10.0, -20.0);
  const double heading = 0.9, shift = 0.2, bearing = heading - shift;
  const Eigen::Vector2d along(std::cos(bearing), std::sin(bearing));
  const model::UavState previous(0.0, 0.0, 1.3);
  for (double range : {60.0, 400.0, 2000.0}) {
    // The RSSI of a remote `range` along the line, both antennas on their optimum: only the path loss
    // differs from the scan's reference.
    const Eigen::Vector2d remote = own + range * along;
    const double measured = estimation::predicted_rssi_dbm(
        rssi, {own, heading, model::optimal_antenna_heading(remote, own, 0.0)}, remote);
    const ScanFix fix = scan_fix(own, heading, measured, shift, rssi, 4, previous);
    EXPECT_NEAR(fix.range_m, range, 1e-9 * range);
    EXPECT_NEAR((fix.state.head<2>() - remote).norm(), 0.0, 1e-9 * range);
    EXPECT_EQ(fix.state.z(), previous.z());
    // Along the line a quarter of range^2; across it (range pi / 4)^2 / 3; the heading unknown.
    EXPECT_NEAR(along.dot(fix.covariance.topLeftCorner<2, 2>() * along), 0.25 * range * range,
                1e-9 * range * range);
    const Eigen::Vector2d across(-along.y(), along.x());
    const double across_std = range * model::kPi / 4.0;
    EXPECT_NEAR(across.dot(fix.covariance.topLeftCorner<2, 2>() * across), across_std * across_std / 3.0,
                1e-9 * range * range);
    EXPECT_NEAR(along.dot(fix.covariance.topLeftCorner<2, 2>() * across), 0.0, 1e-9 * range * range);
    EXPECT_EQ(fix.covariance(2, 2), 1.0);
  }
}

TEST(ScanFix, ANonFiniteRssiFallsBackToTheReferenceRange) {
  const ScanFix fix = scan_fix(Eigen::Vector2d::Zero(), 0.0, NAN, 0.0, {}, 4, model::UavState::Zero());
  EXPECT_EQ(fix.range_m, 100.0);
  EXPECT_TRUE(fix.covariance.allFinite());
}

}  // namespace
}  // namespace acda::control
