#pragma once
// One observation a fitter learns from: what a UAV knows at step k when its RSSI is measured.
#include <optional>

#include <Eigen/Core>

namespace acda::learning {

/// Positions are the UAV's estimates (GPS-available learning phase, Section III-A); headings wrapped or not.
struct RssiSample {
  Eigen::Vector2d own_position_m = Eigen::Vector2d::Zero();     ///< this UAV (the fitter's antenna).
  Eigen::Vector2d remote_position_m = Eigen::Vector2d::Zero();  ///< the other UAV.
  double own_antenna_heading_rad = 0.0;                         ///< theta of the own antenna.
  /// theta of the remote antenna, when known. Empty: the remote antenna is assumed at its optimum gamma
  /// (the decentralised assumption u_2 = u_2^* of eq. 25), so its array factor is 1.
  std::optional<double> remote_antenna_heading_rad;
  double rssi_dbm = 0.0;  ///< measured z_R of eq. (10).

  /// Every number finite; a fitter rejects (and counts) any other sample.
  bool is_finite() const;
};

}  // namespace acda::learning
