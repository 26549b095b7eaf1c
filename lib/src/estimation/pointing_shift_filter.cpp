#include "acda/estimation/pointing_shift_filter.hpp"

#include <cmath>

#include "acda/error.hpp"
#include "acda/estimation/scalar_update.hpp"
#include "acda/model/angles.hpp"
#include "acda/require.hpp"

namespace acda::estimation {
namespace {

constexpr double kUnknownOffsetVarianceDb2 = 1e4;

}  // namespace

double quadratic_gain_curvature(const model::AntennaPattern& pattern, double offset_rad) {
  require_positive("offset_rad", offset_rad);
  return (pattern.gain_max_dbi - pattern.gain_dbi(offset_rad)) / (offset_rad * offset_rad);
}

void PointingShiftFilterOptions::validate(const std::string& prefix) const {
  require_in_range(prefix + "max_azimuth_shift_rad", max_azimuth_shift_rad, 0.0, M_PI);
  if (!(max_elevation_shift_rad >= 0.0 && max_elevation_shift_rad < M_PI / 2))
    throw InvalidArgument(prefix + "max_elevation_shift_rad", to_text(max_elevation_shift_rad),
                          "must be in [0, pi/2)");
  require_positive(prefix + "curvature_db_per_rad2", curvature_db_per_rad2);
  require_positive(prefix + "rssi_noise_std_db", rssi_noise_std_db);
  require_non_negative(prefix + "offset_drift_db", offset_drift_db);
  require_non_negative(prefix + "gate_sigmas", gate_sigmas);
}

void PointingShiftFilter::forget_offset() {
  covariance_.row(0).setZero();
  covariance_.col(0).setZero();
  covariance_(0, 0) = kUnknownOffsetVarianceDb2;
}

PointingShiftFilter::PointingShiftFilter(const PointingShiftFilterOptions& options) : options_(options) {
  options_.validate();
  state_.setZero();
  covariance_ = Eigen::Vector3d(kUnknownOffsetVarianceDb2,
                                options_.max_azimuth_shift_rad * options_.max_azimuth_shift_rad / 3.0,
                                options_.max_elevation_shift_rad * options_.max_elevation_shift_rad / 3.0)
                    .asDiagonal();
}

void PointingShiftFilter::update(const model::Pointing& axis, const model::Pointing& line_of_sight,
                                 double rssi_less_free_space_db) {
  const double p = model::angle_difference(axis.azimuth_rad, line_of_sight.azimuth_rad);
  const double q = axis.elevation_rad - line_of_sight.elevation_rad;
  const double cos_squared = std::cos(line_of_sight.elevation_rad) * std::cos(line_of_sight.elevation_rad);
  const double kappa = options_.curvature_db_per_rad2;
  const double y = rssi_less_free_space_db + kappa * (cos_squared * p * p + q * q);
  if (!std::isfinite(y)) {
    ++rejected_;
    return;
  }
  covariance_(0, 0) += options_.offset_drift_db * options_.offset_drift_db;  // c's random walk
  const Eigen::RowVector3d h(1.0, 2.0 * kappa * cos_squared * p, 2.0 * kappa * q);
  // The innovation's variance is at least the noise's (> 0): the gain exists.
  const double noise_variance = options_.rssi_noise_std_db * options_.rssi_noise_std_db;
  const double s = innovation_variance<3>(covariance_, h, noise_variance);
  const double innovation = y - h.dot(state_);
  if (options_.gate_sigmas > 0.0 &&
      innovation * innovation > options_.gate_sigmas * options_.gate_sigmas * s) {
    ++gated_;
    return;
  }
  scalar_kalman_update<3>(state_, covariance_, h, innovation, s, noise_variance);
  ++samples_;
}

}  // namespace acda::estimation
