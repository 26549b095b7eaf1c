#include "acda/estimation/raw_gps.hpp"

#include <cmath>

#include "acda/require.hpp"

namespace acda::estimation {

RawGpsReference::RawGpsReference(double gps_noise_std_m, double max_speed_mps, double step_s)
    : gps_noise_std_m_((require_positive("raw_gps.gps_noise_std_m", gps_noise_std_m), gps_noise_std_m)),
      jump_check_({.max_speed_mps = max_speed_mps,
                   .step_s = step_s,
                   .noise_allowance_m = 6.0 * 1.4142135623730951 * gps_noise_std_m,  // two fixes' noise
                   .recovery_after = 5},
                  "raw_gps.") {}

void RawGpsReference::initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance) {
  state_ = mean;
  covariance_ = covariance;
  jump_check_.reset();
}

void RawGpsReference::step(const RemoteObservation& observation) {
  ++steps_;
  const bool finite = observation.gps_m && observation.gps_m->allFinite();
  rejected_fixes_ += observation.gps_m && !finite ? 1 : 0;
  if (!finite)
    jump_check_.skip();
  if (!finite || !jump_check_.accept(*observation.gps_m)) {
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
  return "steps: " + std::to_string(steps_) + "\nheld steps (no fix): " + std::to_string(held_steps_) +
         "\nrejected fixes (NaN/Inf): " + std::to_string(rejected_fixes_) +
         "\nimplausible fixes (farther than max speed allows): " + std::to_string(implausible_fixes()) + "\n";
}

}  // namespace acda::estimation
