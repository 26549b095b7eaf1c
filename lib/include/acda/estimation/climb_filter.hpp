#pragma once
// The vertical half of a 3-D track (beyond the paper): a Kalman filter on [altitude, climb rate] for a UAV
// whose climb rate switches as vertical_mobility.hpp draws it, updated by GPS altitudes. The switching is
// replaced by its best linear model: with p = 1 - exp(-lambda_v delta) the chance of a new climb rate over a
// step, mu and sigma^2 the climb-rate pdf's mean and variance,
//   c[k+1] = (1 - p) c[k] + p mu + w[k],   Var(w) = p (2 - p) sigma^2,
// whose w is uncorrelated with c[k] and across steps, so the filter's covariance is the mean squared error
// of its estimate while the altitude stays within its limits (which the filter does not model). A UAV's
// own, known climb rate replaces the switching (predict with it).
#include <optional>

#include <Eigen/Core>

#include "acda/model/vertical_mobility.hpp"

namespace acda::estimation {

/// A Kalman filter on [altitude (m), climb rate (m/s)] under a VerticalMobility's switching.
class ClimbFilter {
 public:
  /// `vertical` validated, with a climb-rate pdf or a fixed climb rate (then sigma = 0 and mu that rate);
  /// step_s > 0; gps_vertical_noise_std_m > 0. Throws acda::InvalidArgument naming the field.
  ClimbFilter(const model::VerticalMobility& vertical, double step_s, double gps_vertical_noise_std_m);
  /// The estimate at step 0: the altitude's mean and variance (m, m^2, variance >= 0); the climb rate
  /// starts at the pdf's mean and variance. Throws acda::InvalidArgument for a non-finite mean or a
  /// negative or non-finite variance.
  void initialize(double altitude_m, double altitude_variance_m2);
  /// From step k to k+1: under the switching model, or with the climb rate `known_climb_rate_mps` in force
  /// over the step (a UAV's own; it is then the estimate's climb rate, with no uncertainty). A non-finite
  /// known rate is taken as unknown.
  void predict(std::optional<double> known_climb_rate_mps = std::nullopt);
  /// The GPS altitude of the step (m); a non-finite one is dropped and counted.
  void update(double gps_altitude_m);
  /// The estimate [altitude, climb rate] (m, m/s) and its covariance.
  const Eigen::Vector2d& mean() const { return mean_; }
  const Eigen::Matrix2d& covariance() const { return covariance_; }  ///< (m^2, m^2/s, m^2/s^2)
  /// The altitude expected one step on: altitude + climb rate step_s (m).
  double predicted_altitude_m() const { return mean_[0] + mean_[1] * step_s_; }
  /// Non-finite altitudes dropped so far.
  long rejected_measurements() const { return rejected_; }

 private:
  double step_s_;
  double switch_probability_;
  double climb_mean_mps_;
  double climb_variance_;
  double measurement_variance_;
  Eigen::Vector2d mean_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance_ = Eigen::Matrix2d::Zero();
  long rejected_ = 0;
};

}  // namespace acda::estimation
