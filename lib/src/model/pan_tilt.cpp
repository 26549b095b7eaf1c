#include "acda/model/pan_tilt.hpp"

#include <algorithm>
#include <cmath>

#include "acda/error.hpp"
#include "acda/model/angles.hpp"
#include "acda/parameter_ranges.hpp"
#include "acda/require.hpp"

namespace acda::model {

namespace {

constexpr double kHalfPi = kPi / 2.0;

/// The line of sight from `own` to `other` turned by the antenna's shifts (not normalized: the gain's formula
/// takes any elevation).
Pointing shifted_line_of_sight(const Eigen::Vector3d& own, const Eigen::Vector3d& other,
                               const PanTiltAntenna& antenna) {
  const Pointing sight = direction_to(own, other);
  return {sight.azimuth_rad + antenna.azimuth_shift_rad, sight.elevation_rad + antenna.elevation_shift_rad};
}

}  // namespace

Pointing direction_to(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d d = to - from;
  return {std::atan2(d.y(), d.x()), std::atan2(d.z(), std::hypot(d.x(), d.y()))};
}

double cos_angle_between(const Pointing& a, const Pointing& b) {
  return std::cos(a.elevation_rad) * std::cos(b.elevation_rad) * std::cos(a.azimuth_rad - b.azimuth_rad) +
         std::sin(a.elevation_rad) * std::sin(b.elevation_rad);
}

Pointing normalized(const Pointing& direction) {
  double azimuth = direction.azimuth_rad, elevation = direction.elevation_rad;
  if (elevation > kHalfPi) {  // over the zenith
    elevation = kPi - elevation;
    azimuth += kPi;
  } else if (elevation < -kHalfPi) {  // under the nadir
    elevation = -kPi - elevation;
    azimuth += kPi;
  }
  return {wrap_angle(azimuth), elevation};
}

void PanTiltLimits::validate(const std::string& prefix) const {
  require_in(prefix + "max_pan_rate_radps", max_pan_rate_radps, ranges::kAntennaRateRadps);
  require_in(prefix + "max_tilt_rate_radps", max_tilt_rate_radps, ranges::kAntennaRateRadps);
  require_in_range(prefix + "tilt_min_rad", tilt_min_rad, -kHalfPi, kHalfPi);
  require_in_range(prefix + "tilt_max_rad", tilt_max_rad, -kHalfPi, kHalfPi);
  if (!(tilt_min_rad < tilt_max_rad))
    throw InvalidArgument(prefix + "tilt_max_rad", to_text(tilt_max_rad),
                          "must be > tilt_min_rad (" + to_text(tilt_min_rad) + ")");
}

void PanTiltAntenna::validate(const std::string& prefix) const {
  pattern.validate(prefix);
  require_in(prefix + "azimuth_shift_rad", azimuth_shift_rad, ranges::kEnvironmentShiftRad);
  if (!(std::abs(elevation_shift_rad) < kHalfPi))
    throw InvalidArgument(prefix + "elevation_shift_rad", to_text(elevation_shift_rad),
                          "must be in (-pi/2, pi/2)");
  limits.validate(prefix);
}

Pointing optimal_pointing(const Eigen::Vector3d& own_position, const Eigen::Vector3d& other_position,
                          const PanTiltAntenna& antenna) {
  return normalized(shifted_line_of_sight(own_position, other_position, antenna));
}

double pan_tilt_gain_dbi(const PanTiltAntenna& antenna, const Pointing& axis,
                         const Eigen::Vector3d& own_position, const Eigen::Vector3d& other_position) {
  const double cosine = cos_angle_between(axis, shifted_line_of_sight(own_position, other_position, antenna));
  return antenna.pattern.gain_dbi_at_cosine(std::clamp(cosine, -1.0, 1.0));  // rounding kept off [-1, 1]
}

double rssi_dbm(const LinkBudget& link, const LinkEnd3d& a, const LinkEnd3d& b) {
  const double gains_dbi = pan_tilt_gain_dbi(*a.antenna, a.axis, a.position_m, b.position_m) +
                           pan_tilt_gain_dbi(*b.antenna, b.axis, b.position_m, a.position_m);
  return link.tx_power_dbm + link.free_space_gain_db((a.position_m - b.position_m).norm()) + gains_dbi;
}

PanTiltRates clamp_rates(const PanTiltRates& rates, const PanTiltLimits& limits) {
  return {clamp_control_rate(rates.pan_radps, limits.max_pan_rate_radps),
          clamp_control_rate(rates.tilt_radps, limits.max_tilt_rate_radps)};
}

Pointing step_pan_tilt(const Pointing& axis, const PanTiltRates& rates, double uav_turn_rate_radps,
                       const PanTiltLimits& limits, double step_s) {
  const PanTiltRates clamped = clamp_rates(rates, limits);
  return {
      step_antenna_heading(axis.azimuth_rad, clamped.pan_radps, uav_turn_rate_radps, step_s),
      std::clamp(axis.elevation_rad + clamped.tilt_radps * step_s, limits.tilt_min_rad, limits.tilt_max_rad)};
}

PanTiltRates rates_toward(const Pointing& axis, const Pointing& target, double uav_turn_rate_radps,
                          const PanTiltLimits& limits, double step_s) {
  if (!(std::isfinite(target.azimuth_rad) && std::isfinite(target.elevation_rad)))
    return clamp_rates({-uav_turn_rate_radps, 0.0}, limits);
  // The pan's own rate makes up for the UAV's turn, which eq. (8) adds.
  const double pan = angle_difference(target.azimuth_rad, axis.azimuth_rad) / step_s - uav_turn_rate_radps;
  const double tilt =
      (std::clamp(target.elevation_rad, limits.tilt_min_rad, limits.tilt_max_rad) - axis.elevation_rad) /
      step_s;
  return clamp_rates({pan, tilt}, limits);
}

}  // namespace acda::model
