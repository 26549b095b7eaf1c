#pragma once
// A controller's belief of the remote UAV: the estimator of the learning phase and, when one is given, the
// estimator that takes over from the control phase on (the hand-over; acda's particle filter after the
// paper's MPCM-UKF). Both are fed from the first fix on, so that the one taking over has converged; once it
// tracks, the first is no longer stepped (nothing reads it).
#include <functional>
#include <memory>

#include <Eigen/Core>

#include "acda/estimation/remote_estimator.hpp"
#include "acda/model/mobility.hpp"

namespace acda::control {

/// Makes a fresh, uninitialised remote estimator (one per realisation).
using RemoteEstimatorMaker = std::function<std::unique_ptr<estimation::RemoteEstimator>()>;

/// A controller's belief of the remote UAV: the learning phase's estimator and, optionally, the one that
/// takes over from the control phase on (both fed from the first fix).
class RemoteTracker {
 public:
  /// This step's observation for an estimator whose last estimate is the state, moving by the maneuver.
  using ObservationFor =
      std::function<estimation::RemoteObservation(const model::UavState&, const model::Maneuver&)>;

  /// `learning_phase` must be given; `control_phase` may be empty (the first estimator throughout).
  /// `fallback_maneuver` stands for the maneuver of an estimator that tracks none (maneuver_estimate() is
  /// nullopt). Throws acda::InvalidArgument when `learning_phase` is empty or makes a null estimator.
  RemoteTracker(RemoteEstimatorMaker learning_phase, RemoteEstimatorMaker control_phase,
                const model::Maneuver& fallback_maneuver);

  /// Fresh estimators, back in the learning phase.
  void reset();
  /// Both estimators at `mean`, `covariance` (the one taking over at the first's initial estimate).
  void initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance);
  /// The control phase: both estimators take `learned` as their RSSI model; the second, if any, tracks.
  void start_control_phase(const estimation::RssiModel& learned);
  /// One step of every estimator still stepped, each with the observation built from its own estimate.
  void step(const ObservationFor& observation);
  /// The tracking estimator's estimate put on `mean`, `covariance` (a search that found the remote).
  void relocate(const model::UavState& mean, const Eigen::Matrix3d& covariance);

  /// The estimator whose estimate is used now.
  const estimation::RemoteEstimator& tracking() const;
  /// The learning phase's estimator (the same one through both phases).
  const estimation::RemoteEstimator& learning_phase_estimator() const { return *learning_; }
  /// The tracking estimator's state estimate.
  model::UavState state() const { return tracking().state(); }
  /// The tracking estimator's position-and-heading covariance.
  Eigen::Matrix3d covariance() const { return tracking().covariance(); }
  /// The tracking estimator's maneuver estimate, or the fallback.
  model::Maneuver maneuver() const;

 private:
  bool handed_over() const { return control_phase_ && successor_; }

  RemoteEstimatorMaker make_learning_, make_successor_;
  model::Maneuver fallback_maneuver_;
  std::unique_ptr<estimation::RemoteEstimator> learning_, successor_;
  bool control_phase_ = false;
};

}  // namespace acda::control
