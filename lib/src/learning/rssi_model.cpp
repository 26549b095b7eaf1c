#include "acda/learning/rssi_model.hpp"

#include <cmath>

#include "acda/model/angles.hpp"
#include "acda/require.hpp"

namespace acda::learning {

RemoteAntennaModel remote_antenna_model_from_name(const std::string& field, const std::string& name) {
  for (const auto model : {RemoteAntennaModel::same_type, RemoteAntennaModel::known_pattern})
    if (name == to_string(model))
      return model;
  throw InvalidArgument(field, name, "must be one of: same_type, known_pattern");
}

const char* to_string(RemoteAntennaModel model) {
  return model == RemoteAntennaModel::same_type ? "same_type" : "known_pattern";
}

namespace {

/// AF of the remote antenna for `sample`: 1 when it is assumed at its optimum.
double remote_array_factor(const RssiModel& rssi, const RssiSample& sample) {
  if (!sample.remote_antenna_heading_rad)
    return 1.0;
  const double gamma = model::optimal_antenna_heading(sample.remote_position_m, sample.own_position_m,
                                                      rssi.remote_antenna.environment_shift_rad);
  return rssi.remote_antenna.pattern.array_factor(gamma - *sample.remote_antenna_heading_rad);
}

}  // namespace

PreparedSample RssiModel::prepare(const RssiSample& sample) const {
  PreparedSample prepared;
  prepared.line_of_sight_rad =
      model::optimal_antenna_heading(sample.own_position_m, sample.remote_position_m, 0.0);
  prepared.own_antenna_heading_rad = sample.own_antenna_heading_rad;
  prepared.remote_array_factor = remote_array_factor(*this, sample);
  const double distance = (sample.own_position_m - sample.remote_position_m).norm();
  prepared.fixed_dbm = link.tx_power_dbm + link.free_space_gain_db(distance);  // eq. (10)
  if (remote_model == RemoteAntennaModel::known_pattern) {
    const model::AntennaPattern& remote = remote_antenna.pattern;
    prepared.fixed_dbm += (remote.gain_max_dbi - remote.gain_min_dbi) * prepared.remote_array_factor +
                          remote.gain_min_dbi;  // eq. (11), remote half
  }
  prepared.rssi_dbm = sample.rssi_dbm;
  return prepared;
}

double RssiModel::predict_rssi_dbm(const EnvironmentParameters& parameters, const RssiSample& sample) const {
  return predict_rssi_dbm(parameters, prepare(sample));
}

double RssiModel::predict_rssi_dbm(const EnvironmentParameters& parameters, const RssiSample& sample,
                                   Eigen::RowVector3d& jacobian) const {
  return predict_rssi_dbm(parameters, prepare(sample), &jacobian);
}

double RssiModel::predict_rssi_dbm(const EnvironmentParameters& parameters, const PreparedSample& sample,
                                   Eigen::RowVector3d* jacobian) const {
  const double gain_span = parameters.gain_max_dbi - parameters.gain_min_dbi;
  // gamma_t - theta_t (eq. 13); AF depends on it through cos and sin only, so it needs no wrapping.
  const double own_offset =
      sample.line_of_sight_rad + parameters.environment_shift_rad - sample.own_antenna_heading_rad;
  double own_af_derivative = 0.0;
  const double own_af = jacobian != nullptr ? model::array_factor_with_derivative(
                                                  own_pattern_shape, own_offset, own_af_derivative)
                                            : own_pattern_shape.array_factor(own_offset);
  const bool same_type = remote_model == RemoteAntennaModel::same_type;
  const double remote_af = same_type ? sample.remote_array_factor : 0.0;  // known: already in fixed_dbm
  double gains_dbi = gain_span * own_af + parameters.gain_min_dbi;        // eq. (11), own half
  if (same_type)
    gains_dbi += gain_span * remote_af + parameters.gain_min_dbi;
  if (jacobian != nullptr) {
    const double remote_min_weight = same_type ? 1.0 - remote_af : 0.0;
    *jacobian << own_af + remote_af, 1.0 - own_af + remote_min_weight,
        gain_span * own_af_derivative;  // d offset / d shift = 1
  }
  return sample.fixed_dbm + gains_dbi;
}

model::AntennaInEnvironment RssiModel::own_antenna(const EnvironmentParameters& parameters) const {
  model::AntennaInEnvironment antenna{own_pattern_shape, parameters.environment_shift_rad};
  antenna.pattern.gain_max_dbi = parameters.gain_max_dbi;
  antenna.pattern.gain_min_dbi = parameters.gain_min_dbi;
  return antenna;
}

void RssiModel::validate(const std::string& prefix) const {
  link.validate(prefix + "link.");
  own_pattern_shape.validate(prefix + "own_pattern_shape.");
  remote_antenna.validate(prefix + "remote_antenna.");
}

}  // namespace acda::learning
