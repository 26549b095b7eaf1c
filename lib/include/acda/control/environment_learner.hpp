#pragma once
// The learned controller's model of its own antenna's environment (Section III-A2): the fitter, and when it
// is fed. In the learning phase every step with a finite RSSI is a sample; in the control phase, only with
// `keep_learning_with_gps` and both GPS fixes. The model in the form the remote estimators' RSSI update
// takes is derived from the learned parameters here too.
#include <memory>

#include <Eigen/Core>

#include "acda/estimation/measurement_models.hpp"
#include "acda/learning/environment_fitter.hpp"

namespace acda::control {

/// When an EnvironmentLearner feeds its fitter.
struct EnvironmentLearning {
  /// false: nothing is fitted, the fitter's first guess is the model throughout.
  bool learn_environment = true;
  bool keep_learning_with_gps = false;  ///< fit on control-phase steps with both GPS fixes too.
};

/// The learned controller's model of its own antenna's environment: a fitter, fed in the learning phase on
/// every step with a finite RSSI and in the control phase only with `keep_learning_with_gps` and both fixes.
class EnvironmentLearner {
 public:
  /// `fitter` must not be null (throws acda::InvalidArgument).
  EnvironmentLearner(std::unique_ptr<learning::EnvironmentFitter> fitter, const EnvironmentLearning& when);

  /// Forgets every sample; the model is the fitter's first guess again.
  void reset();
  /// Whether this step feeds the fitter: `learning` (the learning phase), `both_gps` (both fixes usable).
  bool fits_on(bool learning, bool both_gps) const;
  /// Feeds the sample of this step (own and remote position estimates, own antenna heading, measured RSSI)
  /// when `fits_on` says so and the RSSI is finite; else nothing is fitted (waiting_for_samples).
  learning::FitTermination observe(bool learning, bool both_gps, const Eigen::Vector2d& own_m,
                                   const Eigen::Vector2d& remote_m, double antenna_heading_rad,
                                   double rssi_dbm);

  /// The learned parameters so far (the fitter's first guess before any fit).
  const learning::EnvironmentParameters& parameters() const { return fitter_->parameters(); }
  /// The fitter.
  const learning::EnvironmentFitter& fitter() const { return *fitter_; }
  /// The learned model as the remote estimators' RSSI update takes it: the own antenna with the learned
  /// parameters, the remote antenna on its optimum (no shift; of the learned pattern when the model says
  /// the remote antenna is of the same type), noise `noise_std_db`.
  estimation::RssiModel estimator_model(double noise_std_db) const;

 private:
  std::unique_ptr<learning::EnvironmentFitter> fitter_;
  EnvironmentLearning when_;
};

}  // namespace acda::control
