#include "acda/estimation/climb_filter.hpp"

#include <cmath>

#include "acda/error.hpp"
#include "acda/estimation/scalar_update.hpp"
#include "acda/require.hpp"

namespace acda::estimation {

ClimbFilter::ClimbFilter(const model::VerticalMobility& vertical, double step_s,
                         double gps_vertical_noise_std_m)
    : step_s_(step_s) {
  vertical.validate("vertical.");
  require_positive("step_s", step_s);
  require_positive("vertical_noise_std_m", gps_vertical_noise_std_m);
  switch_probability_ = -std::expm1(-vertical.switch_rate_per_s * step_s);
  if (vertical.climb_rate_pdf) {
    climb_mean_mps_ = vertical.climb_rate_pdf->mean();
    climb_variance_ = vertical.climb_rate_pdf->variance();
  } else {
    climb_mean_mps_ = vertical.climb_rate_mean_mps;
    climb_variance_ = vertical.climb_rate_std_mps * vertical.climb_rate_std_mps;
  }
  measurement_variance_ = gps_vertical_noise_std_m * gps_vertical_noise_std_m;
}

void ClimbFilter::initialize(double altitude_m, double altitude_variance_m2) {
  require_finite("altitude_m", altitude_m);
  if (!(altitude_variance_m2 >= 0.0) || !std::isfinite(altitude_variance_m2))
    throw InvalidArgument("altitude_variance_m2", to_text(altitude_variance_m2), "must be finite and >= 0");
  mean_ = Eigen::Vector2d(altitude_m, climb_mean_mps_);
  covariance_ = Eigen::Vector2d(altitude_variance_m2, climb_variance_).asDiagonal();
}

void ClimbFilter::predict(std::optional<double> known_climb_rate_mps) {
  if (known_climb_rate_mps && std::isfinite(*known_climb_rate_mps)) {
    // The rate over the step is known: the altitude moves by it exactly and keeps its variance.
    mean_ = Eigen::Vector2d(mean_[0] + *known_climb_rate_mps * step_s_, *known_climb_rate_mps);
    covariance_ = Eigen::Vector2d(covariance_(0, 0), 0.0).asDiagonal();
    return;
  }
  // F = [[1, step_s], [0, 1 - p]], the climb rate's input p mu, Q = diag(0, p (2 - p) sigma^2); the
  // altitude integrates the rate in force over the step (vertical_mobility.hpp's step).
  const double p = switch_probability_;
  Eigen::Matrix2d transition;
  transition << 1.0, step_s_, 0.0, 1.0 - p;
  mean_ = Eigen::Vector2d(mean_[0] + step_s_ * mean_[1], (1.0 - p) * mean_[1] + p * climb_mean_mps_);
  covariance_ = transition * covariance_ * transition.transpose();
  covariance_(1, 1) += p * (2.0 - p) * climb_variance_;
}

void ClimbFilter::update(double gps_altitude_m) {
  if (!std::isfinite(gps_altitude_m)) {
    ++rejected_;
    return;
  }
  // H = [1, 0]: the innovation's variance is the altitude's plus the GPS's (> 0), so the gain exists.
  const Eigen::RowVector2d h(1.0, 0.0);
  scalar_kalman_update<2>(mean_, covariance_, h, gps_altitude_m - mean_[0],
                          innovation_variance<2>(covariance_, h, measurement_variance_),
                          measurement_variance_);
}

}  // namespace acda::estimation
