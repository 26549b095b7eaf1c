#pragma once
// Pointing in 3-D (beyond the paper, its future work): a pan-tilt antenna's end-fire gain by the angle off
// its array axis, the environment's shift of the best direction in azimuth and in elevation, the 3-D link's
// RSSI, and the pan and tilt motors with their limits. Frame: x, y horizontal, z up (m); azimuth (pan) from
// +x towards +y, elevation (tilt) up from the horizontal (rad). The 2-D model of antenna.hpp and link.hpp is
// the horizontal cut: both UAVs at one altitude, tilt and elevation shift 0.
#include <string>

#include <Eigen/Core>

#include "acda/model/antenna.hpp"
#include "acda/model/link.hpp"

namespace acda::model {

/// A direction: azimuth in (-pi, pi], elevation in [-pi/2, pi/2] (rad); for an antenna, its array axis.
struct Pointing {
  double azimuth_rad = 0.0;    ///< from +x towards +y (rad)
  double elevation_rad = 0.0;  ///< up from the horizontal (rad)
};

/// The direction from `from` to `to` (m); (0, 0) where they coincide (as atan2(0, 0)).
Pointing direction_to(const Eigen::Vector3d& from, const Eigen::Vector3d& to);

/// The cosine of the angle between two directions: cos e1 cos e2 cos(a1 - a2) + sin e1 sin e2. Any
/// elevations (the formula holds beyond +-pi/2 too).
double cos_angle_between(const Pointing& a, const Pointing& b);

/// The same direction with its elevation brought into [-pi/2, pi/2] (over the zenith or nadir: the azimuth
/// turned by pi) and its azimuth wrapped. For elevations in (-3 pi/2, 3 pi/2).
Pointing normalized(const Pointing& direction);

/// The pan and tilt motors: their rates' limits (rad/s) and the tilt's travel (rad).
struct PanTiltLimits {
  double max_pan_rate_radps = 1.5707963267948966;   ///< |pan rate| limit, the 2-D gear motor's pi/2 rad/s
  double max_tilt_rate_radps = 1.5707963267948966;  ///< |tilt rate| limit
  double tilt_min_rad = -1.5707963267948966;        ///< lowest tilt, >= -pi/2
  double tilt_max_rad = 1.5707963267948966;         ///< highest tilt, <= pi/2, > tilt_min_rad
  /// Throws acda::InvalidArgument naming `prefix` + the field when a value is out of its range.
  void validate(const std::string& prefix) const;
};

/// One pan-tilt antenna in its environment: the pattern, theta_env in azimuth and in elevation (the best axis
/// is the line of sight turned by them), and its motors.
struct PanTiltAntenna {
  AntennaPattern pattern;            ///< the pattern of eq. (11), by the angle off the axis
  double azimuth_shift_rad = 0.0;    ///< theta_env in azimuth, in [-pi, pi]
  double elevation_shift_rad = 0.0;  ///< theta_env in elevation, in (-pi/2, pi/2)
  PanTiltLimits limits;              ///< its motors
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix) const;
};

/// The axis of best gain at `own_position` towards `other_position`: the direction turned by the antenna's
/// shifts, normalized (the 3-D gamma of eqs. 12-13).
Pointing optimal_pointing(const Eigen::Vector3d& own_position, const Eigen::Vector3d& other_position,
                          const PanTiltAntenna& antenna);

/// The antenna's gain (dBi) towards `other_position` with its axis at `axis`: the pattern at the angle
/// between the axis and the line of sight turned by the shifts (eq. 11 in 3-D).
double pan_tilt_gain_dbi(const PanTiltAntenna& antenna, const Pointing& axis,
                         const Eigen::Vector3d& own_position, const Eigen::Vector3d& other_position);

/// The end of a 3-D link at one UAV.
struct LinkEnd3d {
  Eigen::Vector3d position_m;     ///< the UAV's position (m)
  Pointing axis;                  ///< its antenna's axis in the world frame
  const PanTiltAntenna* antenna;  ///< must not be null
};

/// Noise-free RSSI (dBm) of eq. (10) in 3-D: P_t, the free-space term at the 3-D distance (clamped at the
/// link's minimum), both ends' gains. Reciprocal.
double rssi_dbm(const LinkBudget& link, const LinkEnd3d& a, const LinkEnd3d& b);

/// The motors' rates: the pan's in the UAV's frame (eq. 8's omega'), the tilt's.
struct PanTiltRates {
  double pan_radps = 0.0;   ///< rad/s
  double tilt_radps = 0.0;  ///< rad/s
};
/// The rates within their limits; a NaN rate gives 0 (the motor holds).
PanTiltRates clamp_rates(const PanTiltRates& rates, const PanTiltLimits& limits);

/// eq. (8) in 3-D: the pan turns by (its rate + the UAV's turn rate) step_s, wrapped; the tilt (relative to
/// the horizon, the UAV flying level) by its rate, held within its travel. The rates are clamped first.
Pointing step_pan_tilt(const Pointing& axis, const PanTiltRates& rates, double uav_turn_rate_radps,
                       const PanTiltLimits& limits, double step_s);

/// The rates that bring `axis` to `target` in one step where the limits allow (the pan the short way across
/// +-pi, the tilt to the target's within its travel), at the limits otherwise; a NaN target holds (rates 0
/// but the pan's compensation of the UAV's turn). step_s > 0.
PanTiltRates rates_toward(const Pointing& axis, const Pointing& target, double uav_turn_rate_radps,
                          const PanTiltLimits& limits, double step_s);

}  // namespace acda::model
