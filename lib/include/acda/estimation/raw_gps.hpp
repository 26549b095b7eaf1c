#pragma once
// Reference: the raw GPS fix itself (Table I's "GPS signals" column). The position is the last fix (held
// through a gap, counted); the heading is the direction of the last displacement between fixes. Uses GPS
// whatever the measurement mode allows, and ignores RSSI.
#include <string>

#include <Eigen/Core>

#include "acda/estimation/remote_estimator.hpp"

namespace acda::estimation {

class RawGpsReference final : public RemoteEstimator {
 public:
  explicit RawGpsReference(double gps_noise_std_m = 1.0);
  std::string name() const override { return "raw gps"; }
  void initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance) override;
  void step(const RemoteObservation& observation) override;
  model::UavState state() const override { return state_; }
  Eigen::Matrix3d covariance() const override { return covariance_; }
  std::string report() const override;
  long held_steps() const { return held_steps_; }

 private:
  double gps_noise_std_m_;
  model::UavState state_ = model::UavState::Zero();
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Identity();
  long steps_ = 0, held_steps_ = 0;
};

}  // namespace acda::estimation
