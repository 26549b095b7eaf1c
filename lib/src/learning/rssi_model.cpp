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

double array_factor_derivative(const model::AntennaPattern& shape, double offset_rad) {
  // AF = sin(pi/2n) D(x), x = psi/2, D(x) = sin(n x)/sin(x) = sum_{m=0}^{n-1} cos((n-1-2m) x), so
  // dD/dx = -sum_m (n-1-2m) sin((n-1-2m) x); sin(j x) for j = 1, 2, ... by the Chebyshev recurrence.
  const int n = shape.element_count;
  const double ka_da = 2.0 * model::kPi * shape.element_spacing_wavelengths;
  const double x = 0.5 * (ka_da * (std::cos(offset_rad) - 1.0) - model::kPi / n);
  const double dx_da = -0.5 * ka_da * std::sin(offset_rad);
  const double sin_x = std::sin(x), two_cos_x = 2.0 * std::cos(x);
  double sin_previous = 0.0, sin_current = sin_x, d_dirichlet = 0.0;  // sin(0 x), sin(1 x)
  for (int j = 1; j <= n - 1; ++j) {
    if ((n - 1 - j) % 2 == 0)  // j = n-1-2m for m = (n-1-j)/2 and, mirrored, m' = n-1-m: twice
      d_dirichlet -= 2.0 * j * sin_current;
    const double sin_next = two_cos_x * sin_current - sin_previous;
    sin_previous = sin_current;
    sin_current = sin_next;
  }
  return std::sin(model::kPi / (2.0 * n)) * d_dirichlet * dx_da;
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

double RssiModel::predict_rssi_dbm(const EnvironmentParameters& parameters, const RssiSample& sample) const {
  Eigen::RowVector3d unused;
  return predict_rssi_dbm(parameters, sample, unused);
}

double RssiModel::predict_rssi_dbm(const EnvironmentParameters& parameters, const RssiSample& sample,
                                   Eigen::RowVector3d& jacobian) const {
  const double gain_span = parameters.gain_max_dbi - parameters.gain_min_dbi;
  const double own_offset = model::optimal_antenna_heading(sample.own_position_m, sample.remote_position_m,
                                                           parameters.environment_shift_rad) -
                            sample.own_antenna_heading_rad;  // gamma_t - theta_t, eq. (13)
  const double own_af = own_pattern_shape.array_factor(own_offset);
  const double remote_af = remote_array_factor(*this, sample);
  const double own_gain = gain_span * own_af + parameters.gain_min_dbi;  // eq. (11), own half
  double remote_gain;
  if (remote_model == RemoteAntennaModel::same_type) {
    remote_gain = gain_span * remote_af + parameters.gain_min_dbi;
    jacobian << own_af + remote_af, 2.0 - own_af - remote_af, 0.0;
  } else {
    const model::AntennaPattern& remote = remote_antenna.pattern;
    remote_gain = (remote.gain_max_dbi - remote.gain_min_dbi) * remote_af + remote.gain_min_dbi;
    jacobian << own_af, 1.0 - own_af, 0.0;
  }
  jacobian[2] = gain_span * array_factor_derivative(own_pattern_shape, own_offset);  // d offset/d shift = 1
  const double distance = (sample.own_position_m - sample.remote_position_m).norm();
  return link.tx_power_dbm + link.free_space_gain_db(distance) + own_gain + remote_gain;  // eq. (10)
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
