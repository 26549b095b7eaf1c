#pragma once
// Environment fitting by nonlinear least squares over a sliding window of the latest samples (Ceres Solver,
// trust region with bounds): minimise sum_i rho((z_i - model(p; sample_i))^2) over p = (G_max, G_min,
// theta_env) within learning::ParameterBounds, warm-started from the previous fit. The residuals are eqs.
// (10)-(13) with the analytic Jacobian of learning::RssiModel. rho is a robust loss when outliers are
// expected. With more samples than unknowns the noise averages out, unlike the paper's three-sample solve
// (solvers/newton); the excitation still decides what is identified (learning/rssi_model.hpp).
// With `gain_min_prior_sd_db` > 0 the fit is a MAP estimate: a Gaussian prior on G_min centred at the first
// guess (the datasheet pattern) adds the residual (sigma / sd) (G_min - guess), sigma the assumed RSSI
// noise. G_min is what the data identify worst (little of it shows near the beam axis) and what trades off
// against theta_env when the samples lie on one side of the optimum; the datasheet's -3 dB beamwidth gives
// it, G_max and the array's shape known (papers/liu2020/README.md: G_min = -10 dBi for about 45 deg).
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>

#include "acda/choice.hpp"
#include "acda/learning/environment_fitter.hpp"

namespace acda::solvers::ceres {

/// The loss of the Ceres fitter's residuals.
enum class RobustLoss {
  none,    ///< plain least squares.
  huber,   ///< rho(s) = s for sqrt(s) <= scale, linear beyond.
  cauchy,  ///< rho(s) = scale^2 log(1 + s / scale^2).
};

}  // namespace acda::solvers::ceres

template <>
/// The names of RobustLoss's forms, as a config writes them.
struct acda::ChoiceNames<acda::solvers::ceres::RobustLoss> {
  /// The enum.
  using RobustLoss = acda::solvers::ceres::RobustLoss;
  /// Each form with its name.
  static constexpr std::pair<RobustLoss, std::string_view> entries[] = {
      {RobustLoss::none, "none"}, {RobustLoss::huber, "huber"}, {RobustLoss::cauchy, "cauchy"}};
};

namespace acda::solvers::ceres {

/// The fitter's registered name: "ceres" (plain least squares), "ceres-huber", "ceres-cauchy".
inline std::string ceres_fitter_name(RobustLoss loss) {
  return loss == RobustLoss::none ? "ceres" : "ceres-" + std::string(choice_text(loss));
}
/// One line on the fitter of `loss`, for listings.
inline std::string ceres_fitter_description(RobustLoss loss) {
  return loss == RobustLoss::none
             ? "Ceres least squares on a sliding window of samples"
             : "Ceres least squares on a sliding window, " + std::string(choice_text(loss)) + " loss";
}

/// Adds "ceres", "ceres-huber" and "ceres-cauchy" to learning::fitter_registry(), each made with the
/// request's setup, window (at least 3) and prior on G_min (once: later calls do nothing). Thread-safe.
void register_ceres_fitters();

/// The options of the Ceres fitter.
struct CeresFitterOptions {
  learning::FitSetup setup;            ///< the model, bounds, initial guess and noise.
  std::size_t window_length = 20;      ///< the latest samples a fit sees, >= min_samples.
  std::size_t min_samples = 3;         ///< the first fit waits for this many, >= 3.
  RobustLoss loss = RobustLoss::none;  ///< the residuals' loss.
  double loss_scale_db = 3.0;          ///< where the robust loss leaves the quadratic, > 0 (dB of residual).
  double gain_min_prior_sd_db = 0.0;   ///< sd of the prior on G_min, >= 0 (0: no prior).
  int max_iterations = 50;             ///< Ceres' max_num_iterations, >= 1.
  double function_tolerance = 1e-10;   ///< Ceres' relative cost-change tolerance, > 0.
  double gradient_tolerance = 1e-10;   ///< Ceres' projected-gradient tolerance, > 0.
  double parameter_tolerance = 1e-8;   ///< Ceres' relative step tolerance, > 0.
  void validate() const;               ///< throws InvalidArgument naming the field and its range.
};

/// The environment fitter by Ceres Solver: bounded (robust) least squares over a sliding window of samples,
/// with an optional Gaussian prior on G_min.
class CeresFitter final : public learning::EnvironmentFitter {
 public:
  /// Throws acda::InvalidArgument naming the field when `options` are out of range.
  explicit CeresFitter(CeresFitterOptions options = {});
  std::string name() const override;  ///< "ceres" or "ceres-huber", "ceres-cauchy".
  /// The options, validated.
  const CeresFitterOptions& options() const { return options_; }

 private:
  void fit(std::span<const learning::PreparedSample> window, Eigen::Vector3d& estimate,
           learning::FitSummary& summary) override;
  CeresFitterOptions options_;
};

}  // namespace acda::solvers::ceres
