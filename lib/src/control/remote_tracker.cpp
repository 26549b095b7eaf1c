#include "acda/control/remote_tracker.hpp"

#include <utility>

#include "acda/error.hpp"

namespace acda::control {

RemoteTracker::RemoteTracker(RemoteEstimatorMaker learning_phase, RemoteEstimatorMaker control_phase,
                             const model::Maneuver& fallback_maneuver)
    : make_learning_(learning_phase ? std::move(learning_phase)
                                    : throw InvalidArgument("remote tracker", "none", "needs an estimator")),
      make_successor_(std::move(control_phase)),
      fallback_maneuver_(fallback_maneuver) {
  reset();
}

void RemoteTracker::reset() {
  learning_ = make_learning_();
  if (!learning_)
    throw InvalidArgument("remote tracker", "null", "its estimator maker made no estimator");
  successor_ = make_successor_ ? make_successor_() : nullptr;
  if (make_successor_ && !successor_)
    throw InvalidArgument("remote tracker", "null", "its control-phase estimator maker made no estimator");
  control_phase_ = false;
}

void RemoteTracker::initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance) {
  learning_->initialize(mean, covariance);
  if (successor_)
    successor_->initialize(learning_->state(), learning_->covariance());
}

void RemoteTracker::start_control_phase(const estimation::RssiModel& learned) {
  control_phase_ = true;
  learning_->set_rssi_model(learned);
  if (successor_)
    successor_->set_rssi_model(learned);
}

void RemoteTracker::step(const ObservationFor& observation) {
  const auto maneuver_of = [this](const estimation::RemoteEstimator& estimator) {
    return estimator.maneuver_estimate().value_or(fallback_maneuver_);
  };
  if (successor_)
    successor_->step(observation(successor_->state(), maneuver_of(*successor_)));
  if (!handed_over())
    learning_->step(observation(learning_->state(), maneuver_of(*learning_)));
}

void RemoteTracker::relocate(const model::UavState& mean, const Eigen::Matrix3d& covariance) {
  (handed_over() ? *successor_ : *learning_).initialize(mean, covariance);
}

const estimation::RemoteEstimator& RemoteTracker::tracking() const {
  return handed_over() ? *successor_ : *learning_;
}

model::Maneuver RemoteTracker::maneuver() const {
  return tracking().maneuver_estimate().value_or(fallback_maneuver_);
}

}  // namespace acda::control
