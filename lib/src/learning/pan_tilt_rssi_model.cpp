#include "acda/learning/pan_tilt_rssi_model.hpp"

#include <algorithm>
#include <cmath>

#include "acda/model/angles.hpp"
#include "acda/require.hpp"

namespace acda::learning {

Eigen::Vector4d PanTiltBounds::lower() const {
  const Eigen::Vector3d flat = horizontal.lower();
  return {flat[0], flat[1], flat[2], -elevation_shift_limit_rad};
}

Eigen::Vector4d PanTiltBounds::upper() const {
  const Eigen::Vector3d flat = horizontal.upper();
  return {flat[0], flat[1], flat[2], elevation_shift_limit_rad};
}

Eigen::Vector4d PanTiltBounds::clamp(const Eigen::Vector4d& parameters) const {
  return parameters.cwiseMax(lower()).cwiseMin(upper());
}

bool PanTiltBounds::on_bound(const Eigen::Vector4d& parameters, double tolerance) const {
  return ((parameters - lower()).array().abs() <= tolerance).any() ||
         ((upper() - parameters).array().abs() <= tolerance).any();
}

void PanTiltBounds::validate(const std::string& prefix) const {
  horizontal.validate(prefix + "horizontal.");
  if (!(elevation_shift_limit_rad >= 0.0 && elevation_shift_limit_rad < model::kPi / 2.0))
    throw InvalidArgument(prefix + "elevation_shift_limit_rad", to_text(elevation_shift_limit_rad),
                          "must be in [0, pi/2)");
}

bool PanTiltRssiSample::is_finite() const {
  return own_position_m.allFinite() && remote_position_m.allFinite() && std::isfinite(own_axis.azimuth_rad) &&
         std::isfinite(own_axis.elevation_rad) && std::isfinite(rssi_dbm);
}

PreparedPanTiltSample PanTiltRssiModel::prepare(const PanTiltRssiSample& sample) const {
  PreparedPanTiltSample prepared;
  prepared.line_of_sight = model::direction_to(sample.own_position_m, sample.remote_position_m);
  prepared.own_axis = sample.own_axis;
  prepared.fixed_dbm =
      link.tx_power_dbm + link.free_space_gain_db((sample.remote_position_m - sample.own_position_m).norm());
  if (remote_model == RemoteAntennaModel::known_pattern)
    prepared.fixed_dbm += remote_pattern.gain_max_dbi;  // the remote at its optimum: AF = 1
  prepared.rssi_dbm = sample.rssi_dbm;
  return prepared;
}

double PanTiltRssiModel::predict_rssi_dbm(const PanTiltEnvironment& parameters,
                                          const PreparedPanTiltSample& sample,
                                          Eigen::RowVector4d* jacobian) const {
  // The best axis b = line of sight turned by the shifts; the cosine of the axis a's angle off it,
  //   c = cos e_a cos e_b cos(az_a - az_b) + sin e_a sin e_b  (pan_tilt.hpp; no normalisation needed).
  const double best_azimuth = sample.line_of_sight.azimuth_rad + parameters.azimuth_shift_rad;
  const double best_elevation = sample.line_of_sight.elevation_rad + parameters.elevation_shift_rad;
  const double cos_axis = std::cos(sample.own_axis.elevation_rad),
               sin_axis = std::sin(sample.own_axis.elevation_rad);
  const double cos_best = std::cos(best_elevation), sin_best = std::sin(best_elevation);
  const double turn = sample.own_axis.azimuth_rad - best_azimuth;
  const double cos_turn = std::cos(turn), sin_turn = std::sin(turn);
  const double cosine = std::clamp(cos_axis * cos_best * cos_turn + sin_axis * sin_best, -1.0, 1.0);
  const double gain_span = parameters.gain_max_dbi - parameters.gain_min_dbi;
  const bool same_type = remote_model == RemoteAntennaModel::same_type;
  double af_slope = 0.0;  // dAF / dc
  const double af = model::array_factor_at_cosine_with_derivative(own_pattern_shape, cosine, af_slope);
  double gains_dbi = gain_span * af + parameters.gain_min_dbi;  // eq. (11), own half
  if (same_type)
    gains_dbi += parameters.gain_max_dbi;  // the remote at its optimum, of the same type
  if (jacobian != nullptr) {
    const double dc_dazimuth = cos_axis * cos_best * sin_turn;  // d turn / d d_az = -1
    const double dc_delevation = -cos_axis * sin_best * cos_turn + sin_axis * cos_best;
    *jacobian << af + (same_type ? 1.0 : 0.0), 1.0 - af, gain_span * af_slope * dc_dazimuth,
        gain_span * af_slope * dc_delevation;
  }
  return sample.fixed_dbm + gains_dbi;
}

model::PanTiltAntenna PanTiltRssiModel::own_antenna(const PanTiltEnvironment& parameters) const {
  model::PanTiltAntenna antenna;
  antenna.pattern = own_pattern_shape;
  antenna.pattern.gain_max_dbi = parameters.gain_max_dbi;
  antenna.pattern.gain_min_dbi = parameters.gain_min_dbi;
  antenna.azimuth_shift_rad = parameters.azimuth_shift_rad;
  antenna.elevation_shift_rad = parameters.elevation_shift_rad;
  return antenna;
}

void PanTiltRssiModel::validate(const std::string& prefix) const {
  link.validate(prefix + "link.");
  own_pattern_shape.validate(prefix + "own_pattern_shape.");
  remote_pattern.validate(prefix + "remote_pattern.");
}

}  // namespace acda::learning
