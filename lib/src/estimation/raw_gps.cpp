#include "acda/estimation/raw_gps.hpp"

#include <cmath>

#include "acda/require.hpp"

namespace acda::estimation {

RawGpsReference::RawGpsReference(double gps_noise_std_m) : gps_noise_std_m_(gps_noise_std_m) {
  require_positive("raw_gps.gps_noise_std_m", gps_noise_std_m);
}

void RawGpsReference::initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance) {
  state_ = mean;
  covariance_ = covariance;
}

void RawGpsReference::step(const RemoteObservation& observation) {
  ++steps_;
  if (!observation.gps_m || !observation.gps_m->allFinite()) {
    ++held_steps_;
    return;
  }
  const Eigen::Vector2d move = *observation.gps_m - state_.head<2>();
  if (move.squaredNorm() > 0.0)
    state_[model::kStateHeading] = std::atan2(move.y(), move.x());
  state_.head<2>() = *observation.gps_m;
  covariance_.topLeftCorner<2, 2>() = gps_noise_std_m_ * gps_noise_std_m_ * Eigen::Matrix2d::Identity();
}

std::string RawGpsReference::report() const {
  return "steps: " + std::to_string(steps_) + "\nheld steps (no fix): " + std::to_string(held_steps_) + "\n";
}

}  // namespace acda::estimation
