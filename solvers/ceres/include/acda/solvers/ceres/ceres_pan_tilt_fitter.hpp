#pragma once
// The 3-D environment fit by Ceres Solver (beyond the paper): bounded (robust) least squares of the 3-D
// RSSI model over a batch of samples, minimise sum_i rho((z_i - model(p; sample_i))^2) over
// p = (G_max, G_min, d_az, d_el) inside learning::PanTiltBounds, from the caller's start, with the analytic
// Jacobian of learning::PanTiltRssiModel; with the setup's priors (on G_min, on the shifts), a MAP estimate
// as the 2-D Ceres fitter's (ceres_fitter.hpp). Ceres' tolerances are the 2-D fitter's defaults.
#include <string>

#include "acda/learning/pan_tilt_fitter.hpp"
#include "acda/solvers/ceres/ceres_fitter.hpp"

namespace acda::solvers::ceres {

/// The options of the 3-D Ceres fitter.
struct CeresPanTiltFitterOptions {
  learning::PanTiltFitSetup setup;     ///< the model, bounds, noise and priors
  RobustLoss loss = RobustLoss::none;  ///< the residuals' loss
  double loss_scale_db = 3.0;          ///< where the robust loss leaves the quadratic, > 0 (dB)
  int max_iterations = 50;             ///< Ceres' max_num_iterations, >= 1
  /// Throws acda::InvalidArgument naming the field and its range.
  void validate() const;
};

/// The 3-D environment fitter by Ceres Solver.
class CeresPanTiltFitter final : public learning::PanTiltFitter {
 public:
  /// Throws acda::InvalidArgument naming the field when `options` are out of range.
  explicit CeresPanTiltFitter(CeresPanTiltFitterOptions options = {});
  std::string name() const override { return ceres_fitter_name(options_.loss); }
  /// The options, validated.
  const CeresPanTiltFitterOptions& options() const { return options_; }

 private:
  void solve(std::span<const learning::PreparedPanTiltSample> samples, Eigen::Vector4d& estimate,
             learning::PanTiltFit& fit) override;
  CeresPanTiltFitterOptions options_;
};

}  // namespace acda::solvers::ceres
