#pragma once
// The environment parameters of one UAV's own antenna that the RSSI model of eqs. (10)-(13) leaves unknown,
// and the bounds the paper puts on them while learning (Section V).
#include <string>

#include <Eigen/Core>

namespace acda::learning {

/// (G_max, G_min, theta_env) of eqs. (11) and (13) for the UAV's own antenna. As a vector: in this order.
struct EnvironmentParameters {
  double gain_max_dbi = 13.0;          ///< G_max: the gain on the beam axis (dBi).
  double gain_min_dbi = -10.0;         ///< G_min: the floor of eq. (11)'s linear form (dBi).
  double environment_shift_rad = 0.0;  ///< theta_env: the shift of the best direction from the line of sight.

  /// (G_max, G_min, theta_env).
  Eigen::Vector3d as_vector() const { return {gain_max_dbi, gain_min_dbi, environment_shift_rad}; }
  /// From (G_max, G_min, theta_env).
  static EnvironmentParameters from_vector(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }
  /// Throws acda::InvalidArgument naming `prefix` + the field when a value is out of its physical range.
  void validate(const std::string& prefix) const;
};

/// Box bounds of the learned parameters. Section V: "the directional antenna's maximum gain is no more than
/// the maximum gain given in the data sheet, and the environment-specific shift angle is no more than 20
/// degrees"; the other limits are ours (wide, to keep G_min < G_max). Each bound is a parameter.
struct ParameterBounds {
  double gain_max_lower_dbi = 0.0;                         ///< G_max >= this (dBi).
  double gain_max_upper_dbi = 13.0;                        ///< the datasheet value (NanoStation loco M5).
  double gain_min_lower_dbi = -40.0;                       ///< G_min >= this (dBi).
  double gain_min_upper_dbi = -1.0;                        ///< below gain_max_lower_dbi, so G_min < G_max.
  double environment_shift_limit_rad = 0.349065850398866;  ///< 20 degrees: |theta_env| <= this.

  /// (gain_max_lower, gain_min_lower, -environment_shift_limit).
  Eigen::Vector3d lower() const;
  /// (gain_max_upper, gain_min_upper, environment_shift_limit).
  Eigen::Vector3d upper() const;
  /// Each parameter clamped into its interval.
  Eigen::Vector3d clamp(const Eigen::Vector3d& parameters) const;
  /// Whether any parameter of `parameters` lies on one of its bounds (within `tolerance`).
  bool on_bound(const Eigen::Vector3d& parameters, double tolerance = 1e-12) const;
  /// Throws acda::InvalidArgument naming `prefix` + the field when a bound is out of range or the intervals
  /// are empty.
  void validate(const std::string& prefix) const;
};

}  // namespace acda::learning
