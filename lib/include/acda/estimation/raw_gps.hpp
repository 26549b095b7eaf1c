#pragma once
// Reference: the raw GPS fix itself (Table I's "GPS signals" column). The position is the last fix (held
// through a gap, counted); the heading is the direction of the last displacement between fixes. Uses GPS
// whatever the measurement mode allows, and ignores RSSI.
//
// A fix is its own estimate, so an outlier cannot be down-weighted, only refused: a fix farther from the last
// kept one than the UAV can fly since (max_speed_mps times the steps elapsed, plus 6 sqrt(2) GPS stds for the
// noise of both fixes: a correct fix is refused with probability exp(-18)) is held like a gap and counted.
// After `kRecoveryAfter` refusals in a row the next fix is kept whatever its distance (the reference was
// wrong).
#include <limits>
#include <string>

#include <Eigen/Core>

#include "acda/estimation/remote_estimator.hpp"

namespace acda::estimation {

class RawGpsReference final : public RemoteEstimator {
 public:
  static constexpr int kRecoveryAfter = 5;
  /// `gps_noise_std_m` > 0; `max_speed_mps` > 0 (+inf: no fix refused); `step_s` > 0.
  explicit RawGpsReference(double gps_noise_std_m = 1.0,
                           double max_speed_mps = std::numeric_limits<double>::infinity(),
                           double step_s = 1.0);
  std::string name() const override { return "raw gps"; }
  void initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance) override;
  void step(const RemoteObservation& observation) override;
  model::UavState state() const override { return state_; }
  Eigen::Matrix3d covariance() const override { return covariance_; }
  std::string report() const override;
  long held_steps() const { return held_steps_; }          ///< no usable fix: absent, non-finite or refused
  long rejected_fixes() const { return rejected_fixes_; }  ///< NaN/Inf fixes
  long implausible_fixes() const {
    return implausible_fixes_;
  }  ///< refused: farther than max_speed_mps allows

 private:
  bool plausible(const Eigen::Vector2d& fix_m) const;

  double gps_noise_std_m_, max_speed_mps_, step_s_;
  model::UavState state_ = model::UavState::Zero();
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Identity();
  bool has_fix_ = false;
  long steps_since_fix_ = 0, refused_in_a_row_ = 0;
  long steps_ = 0, held_steps_ = 0, rejected_fixes_ = 0, implausible_fixes_ = 0;
};

}  // namespace acda::estimation
