#include "acda/estimation/rssi_information.hpp"

#include <cmath>

#include "acda/model/antenna.hpp"
#include "acda/model/link.hpp"

namespace acda::estimation {

namespace {

/// d gain / d offset (dBi/rad) of `antenna` at `offset_rad` from its beam axis (eq. 11).
double gain_slope(const model::AntennaInEnvironment& antenna, double offset_rad) {
  const model::AntennaPattern& p = antenna.pattern;
  return (p.gain_max_dbi - p.gain_min_dbi) * model::array_factor_derivative(p, offset_rad);
}

}  // namespace

Eigen::RowVector2d rssi_position_gradient(const RssiModel& rssi, const LinkGeometry& geometry,
                                          const Eigen::Vector2d& remote_position_m) {
  const Eigen::Vector2d towards = remote_position_m - geometry.local_position_m;
  const double distance = towards.norm();
  if (!(distance > 0.0))
    return Eigen::RowVector2d::Zero();
  const Eigen::Vector2d along = towards / distance;
  const Eigen::Vector2d across(-along.y(), along.x());
  // Both optimal headings (eqs. 12-13) turn with the bearing: d bearing / d p = across / d. The gain of
  // eq. (11) is taken at gamma - theta, so both gains move by their slope times that.
  const double gamma_local = model::optimal_antenna_heading(geometry.local_position_m, remote_position_m,
                                                            rssi.local_antenna.environment_shift_rad);
  const double gamma_remote = model::optimal_antenna_heading(remote_position_m, geometry.local_position_m,
                                                             rssi.remote_antenna.environment_shift_rad);
  const double bearing_slope =
      gain_slope(rssi.local_antenna, gamma_local - geometry.local_antenna_heading_rad) +
      gain_slope(rssi.remote_antenna, gamma_remote - geometry.remote_antenna_heading_rad);
  Eigen::Vector2d gradient = bearing_slope / distance * across;
  if (distance >= rssi.link.min_distance_m)
    gradient -= 20.0 / (distance * std::log(10.0)) * along;  // d/dd of -20 log10(d), eq. (10)
  return gradient.transpose();
}

Eigen::Matrix2d rssi_position_information(const RssiModel& rssi, const LinkGeometry& geometry,
                                          const Eigen::Vector2d& remote_position_m) {
  const Eigen::RowVector2d g = rssi_position_gradient(rssi, geometry, remote_position_m);
  return g.transpose() * g / (rssi.noise_std_db * rssi.noise_std_db);
}

}  // namespace acda::estimation
