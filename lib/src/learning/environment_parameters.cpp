#include "acda/learning/environment_parameters.hpp"

#include "acda/model/angles.hpp"
#include "acda/require.hpp"

namespace acda::learning {

void EnvironmentParameters::validate(const std::string& prefix) const {
  require_finite(prefix + "gain_max_dbi", gain_max_dbi);
  require_finite(prefix + "gain_min_dbi", gain_min_dbi);
  require_in_range(prefix + "environment_shift_rad", environment_shift_rad, -model::kPi, model::kPi);
}

Eigen::Vector3d ParameterBounds::lower() const {
  return {gain_max_lower_dbi, gain_min_lower_dbi, -environment_shift_limit_rad};
}

Eigen::Vector3d ParameterBounds::upper() const {
  return {gain_max_upper_dbi, gain_min_upper_dbi, environment_shift_limit_rad};
}

Eigen::Vector3d ParameterBounds::clamp(const Eigen::Vector3d& parameters) const {
  return parameters.cwiseMax(lower()).cwiseMin(upper());
}

bool ParameterBounds::on_bound(const Eigen::Vector3d& parameters, double tolerance) const {
  return ((parameters - lower()).array().abs() <= tolerance).any() ||
         ((upper() - parameters).array().abs() <= tolerance).any();
}

void ParameterBounds::validate(const std::string& prefix) const {
  require_finite(prefix + "gain_max_upper_dbi", gain_max_upper_dbi);
  require_in_range(prefix + "gain_max_lower_dbi", gain_max_lower_dbi, -1e6, gain_max_upper_dbi);
  require_finite(prefix + "gain_min_lower_dbi", gain_min_lower_dbi);
  require_in_range(prefix + "gain_min_upper_dbi", gain_min_upper_dbi, gain_min_lower_dbi, gain_max_lower_dbi);
  require_in_range(prefix + "environment_shift_limit_rad", environment_shift_limit_rad, 0.0, model::kPi);
}

}  // namespace acda::learning
