#include "acda/estimation/raw_gps.hpp"

#include <cmath>

#include "acda/require.hpp"

namespace acda::estimation {

RawGpsReference::RawGpsReference(double gps_noise_std_m, double max_speed_mps, double step_s)
    : gps_noise_std_m_(gps_noise_std_m), max_speed_mps_(max_speed_mps), step_s_(step_s) {
  require_positive("raw_gps.gps_noise_std_m", gps_noise_std_m);
  if (!(max_speed_mps > 0.0))
    throw InvalidArgument("raw_gps.max_speed_mps", to_text(max_speed_mps), "must be > 0 (+inf: no check)");
  require_positive("raw_gps.step_s", step_s);
}

void RawGpsReference::initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance) {
  state_ = mean;
  covariance_ = covariance;
  has_fix_ = false;
  steps_since_fix_ = refused_in_a_row_ = 0;
}

bool RawGpsReference::plausible(const Eigen::Vector2d& fix_m) const {
  if (!has_fix_ || !std::isfinite(max_speed_mps_))
    return true;
  constexpr double kNoiseAllowance = 6.0 * 1.4142135623730951;  // 6 sqrt(2): the difference of two fixes
  const double reach_m =
      max_speed_mps_ * step_s_ * static_cast<double>(steps_since_fix_) + kNoiseAllowance * gps_noise_std_m_;
  return (fix_m - state_.head<2>()).norm() <= reach_m;
}

void RawGpsReference::step(const RemoteObservation& observation) {
  ++steps_;
  ++steps_since_fix_;
  const bool finite = observation.gps_m && observation.gps_m->allFinite();
  rejected_fixes_ += observation.gps_m && !finite ? 1 : 0;
  bool keep = finite;
  if (keep && !plausible(*observation.gps_m) && refused_in_a_row_ < kRecoveryAfter) {
    ++implausible_fixes_;
    ++refused_in_a_row_;
    keep = false;
  }
  if (!keep) {
    ++held_steps_;
    return;
  }
  const Eigen::Vector2d move = *observation.gps_m - state_.head<2>();
  if (move.squaredNorm() > 0.0)
    state_[model::kStateHeading] = std::atan2(move.y(), move.x());
  state_.head<2>() = *observation.gps_m;
  covariance_.topLeftCorner<2, 2>() = gps_noise_std_m_ * gps_noise_std_m_ * Eigen::Matrix2d::Identity();
  has_fix_ = true;
  steps_since_fix_ = refused_in_a_row_ = 0;
}

std::string RawGpsReference::report() const {
  return "steps: " + std::to_string(steps_) + "\nheld steps (no fix): " + std::to_string(held_steps_) +
         "\nrejected fixes (NaN/Inf): " + std::to_string(rejected_fixes_) +
         "\nimplausible fixes (farther than max speed allows): " + std::to_string(implausible_fixes_) + "\n";
}

}  // namespace acda::estimation
