#pragma once
// What one RSSI reading tells about the remote UAV's position: the gradient of the noise-free RSSI of
// eqs. (10)-(13) with respect to the remote position, and the Fisher information of one reading under
// Gaussian RSSI noise, I = g^T g / sigma^2 (rank 1, along g). The gradient has a range part (the path loss,
// -20 / (d ln 10) dB/m along the line of sight) and a bearing part (the slopes of both antennas' gains at
// their current aims, times 1/d across the line of sight).
#include <Eigen/Core>

#include "acda/estimation/measurement_models.hpp"

namespace acda::estimation {

/// d RSSI / d (x, y) of the remote position (dB/m) at `remote_position_m`, for the local UAV and both
/// antennas' headings of `geometry`. Where the distance is below the link's min_distance_m (the clamp of
/// eq. 10) the range part is 0; where the UAVs coincide the bearing is undefined and the gradient is 0.
Eigen::RowVector2d rssi_position_gradient(const RssiModel& rssi, const LinkGeometry& geometry,
                                          const Eigen::Vector2d& remote_position_m);

/// The Fisher information of one RSSI reading about the remote position (1/m^2): g^T g / noise_std_db^2.
Eigen::Matrix2d rssi_position_information(const RssiModel& rssi, const LinkGeometry& geometry,
                                          const Eigen::Vector2d& remote_position_m);

}  // namespace acda::estimation
