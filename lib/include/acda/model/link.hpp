#pragma once
// The RSSI of the UAV-to-UAV link: Friis free space (eq. 10) with both antennas' gains (eq. 11) and the
// environment's shifts of each antenna's best direction (eqs. 12-13, atan2 form).
#include <string>

#include <Eigen/Core>

#include "acda/model/antenna.hpp"

namespace acda::model {

/// Radio parameters shared by both ends of the link.
struct LinkBudget {
  double tx_power_dbm = 20.0;           ///< P_t.
  double carrier_frequency_hz = 5.8e9;  ///< 5 GHz radio: lambda = 0.0517 m.
  double min_distance_m = 1.0;  ///< distances below this are clamped (Friis holds in the far field only).

  /// c / carrier frequency (m).
  double wavelength_m() const;
  /// 20 log10(lambda) - 20 log10(4 pi) - 20 log10(d): the free-space term of eq. (10), d clamped.
  double free_space_gain_db(double distance_m) const;
  /// Throws acda::InvalidArgument naming `prefix` + the field when a value is out of its physical range.
  void validate(const std::string& prefix) const;
};

/// One antenna in its environment: its pattern (G_max, G_min are environment-specific, Section II-B2) and
/// theta_env, the shift of its best direction away from the line of sight.
struct AntennaInEnvironment {
  AntennaPattern pattern;              ///< the antenna's pattern.
  double environment_shift_rad = 0.0;  ///< theta_env (rad).
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix) const;
};

/// gamma of eqs. (12)-(13): the antenna heading at `own_position` that maximises the gain towards
/// `other_position`: atan2(dy, dx) + shift, wrapped to (-pi, pi].
double optimal_antenna_heading(const Eigen::Vector2d& own_position, const Eigen::Vector2d& other_position,
                               double environment_shift_rad);

/// The end of the link at one UAV: where it is, where its antenna points, and the antenna.
struct LinkEnd {
  Eigen::Vector2d position_m;           ///< the UAV's position (m).
  double antenna_heading_rad;           ///< its antenna's heading in the world frame (rad).
  const AntennaInEnvironment* antenna;  ///< the antenna; must not be null.
};

/// Noise-free RSSI of eq. (10) in dBm; the link is reciprocal, so the value is the same at both ends.
double rssi_dbm(const LinkBudget& link, const LinkEnd& a, const LinkEnd& b);

/// The same, with both ends' optimal headings gamma (eqs. 12-13) already known, saving their atan2.
double rssi_dbm(const LinkBudget& link, const LinkEnd& a, const LinkEnd& b, double gamma_a_rad,
                double gamma_b_rad);

}  // namespace acda::model
