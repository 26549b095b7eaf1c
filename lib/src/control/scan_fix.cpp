#include "acda/control/scan_fix.hpp"

#include <cmath>

#include "acda/control/remote_search.hpp"
#include "acda/model/angles.hpp"
#include "acda/model/link.hpp"

namespace acda::control {

ScanFix scan_fix(const Eigen::Vector2d& own_m, double antenna_heading_rad, double rssi_dbm,
                 double environment_shift_rad, const estimation::RssiModel& rssi, int scan_steps,
                 const model::UavState& previous) {
  const double bearing = antenna_heading_rad - environment_shift_rad;
  const Eigen::Vector2d along(std::cos(bearing), std::sin(bearing));
  constexpr double kReference_m = 100.0;
  const Eigen::Vector2d reference = own_m + kReference_m * along;
  const double at_reference = estimation::predicted_rssi_dbm(
      rssi, {own_m, antenna_heading_rad, model::optimal_antenna_heading(reference, own_m, 0.0)}, reference);
  ScanFix fix;
  fix.range_m = range_from_rssi_m(rssi_dbm, at_reference, kReference_m);
  const double across = fix.range_m * model::kPi / scan_steps / std::sqrt(3.0);
  Eigen::Matrix2d rotation;
  rotation << along.x(), -along.y(), along.y(), along.x();
  fix.covariance.setZero();
  fix.covariance.topLeftCorner<2, 2>() =
      rotation * Eigen::Vector2d(0.25 * fix.range_m * fix.range_m, across * across).asDiagonal() *
      rotation.transpose();
  fix.covariance(2, 2) = 1.0;
  fix.state = previous;
  fix.state.head<2>() = own_m + fix.range_m * along;
  return fix;
}

}  // namespace acda::control
