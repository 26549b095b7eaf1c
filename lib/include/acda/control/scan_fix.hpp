#pragma once
// Where a finished scan of the search (remote_search.hpp) puts the remote's estimate.
#include <Eigen/Core>

#include "acda/estimation/measurement_models.hpp"
#include "acda/model/mobility.hpp"

namespace acda::control {

/// The remote's estimate after a finished scan (scan_fix).
struct ScanFix {
  /// On the strongest heading's line at the range the RSSI implies, with the previous heading.
  model::UavState state = model::UavState::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  ///< of position and heading (m^2, rad^2).
  double range_m = 0.0;                                      ///< the range the strongest RSSI implies (m).
};

/// The remote put on the line of the scan's strongest antenna heading `antenna_heading_rad` less the
/// environment shift `environment_shift_rad`, from `own_m`, at the range the strongest RSSI `rssi_dbm`
/// implies with both antennas on their optimum under `rssi` (range_from_rssi_m against its value at 100 m),
/// with the heading of `previous`. Spread: half the range along the line (the remote antenna need not have
/// been on its optimum), the scan's heading spacing across it (uniform over +-pi/scan_steps), heading
/// variance 1 rad^2 (unknown). `scan_steps` >= 2.
ScanFix scan_fix(const Eigen::Vector2d& own_m, double antenna_heading_rad, double rssi_dbm,
                 double environment_shift_rad, const estimation::RssiModel& rssi, int scan_steps,
                 const model::UavState& previous);

}  // namespace acda::control
