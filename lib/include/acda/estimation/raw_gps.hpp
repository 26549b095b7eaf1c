#pragma once
// Reference: the raw GPS fix itself (Table I's "GPS signals" column). The position is the last fix (held
// through a gap, counted); the heading is the direction of the last displacement between fixes. Uses GPS
// whatever the measurement mode allows, and ignores RSSI.
//
// A fix is its own estimate, so an outlier cannot be down-weighted, only refused (position_jump_check.hpp): a
// fix farther from the last kept one than the UAV can fly since (max_speed_mps times the steps elapsed, plus
// 6 sqrt(2) GPS stds for the noise of both fixes: a correct fix is refused with probability exp(-18)) is held
// like a gap and counted; after 5 refusals in a row the next fix is kept whatever its distance.
#include <limits>
#include <string>

#include <Eigen/Core>

#include "acda/estimation/position_jump_check.hpp"
#include "acda/estimation/remote_estimator.hpp"

namespace acda::estimation {

/// Reference: the raw GPS fix as the estimate (Table I's "GPS signals"), the heading that of the last
/// displacement between fixes; implausible jumps refused (position_jump_check.hpp).
class RawGpsReference final : public RemoteEstimator {
 public:
  /// `gps_noise_std_m` > 0; `max_speed_mps` > 0 (+inf: no fix refused); `step_s` > 0.
  explicit RawGpsReference(double gps_noise_std_m = 1.0,
                           double max_speed_mps = std::numeric_limits<double>::infinity(),
                           double step_s = 1.0);
  /// "raw gps".
  std::string name() const override { return "raw gps"; }
  void initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance) override;
  void step(const RemoteObservation& observation) override;
  /// The last kept fix and the heading of the last displacement.
  model::UavState state() const override { return state_; }
  /// The initial covariance, its position block set to gps_noise_std_m^2 I at each kept fix.
  Eigen::Matrix3d covariance() const override { return covariance_; }
  std::string report() const override;
  /// No usable fix: absent, non-finite or refused.
  long held_steps() const { return held_steps_; }
  /// NaN/Inf fixes.
  long rejected_fixes() const { return rejected_fixes_; }
  /// Refused: farther than max_speed_mps allows.
  long implausible_fixes() const { return jump_check_.refused(); }

 private:
  double gps_noise_std_m_;
  PositionJumpCheck jump_check_;
  model::UavState state_ = model::UavState::Zero();
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Identity();
  long steps_ = 0, held_steps_ = 0, rejected_fixes_ = 0;
};

}  // namespace acda::estimation
