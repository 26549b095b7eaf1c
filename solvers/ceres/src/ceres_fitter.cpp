#include "acda/solvers/ceres/ceres_fitter.hpp"

#include <cmath>
#include <memory>

#include <ceres/ceres.h>

#include "acda/require.hpp"

namespace acda::solvers::ceres {

namespace {

/// One sample's residual z - model(p) and its analytic derivative.
class RssiResidual final : public ::ceres::SizedCostFunction<1, 3> {
 public:
  RssiResidual(const learning::RssiModel& model, const learning::PreparedSample& sample)
      : model_(model), sample_(sample) {}

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const learning::EnvironmentParameters p{parameters[0][0], parameters[0][1], parameters[0][2]};
    const bool with_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
    Eigen::RowVector3d jacobian;
    residuals[0] =
        sample_.rssi_dbm - model_.predict_rssi_dbm(p, sample_, with_jacobian ? &jacobian : nullptr);
    if (with_jacobian)
      Eigen::Map<Eigen::RowVector3d>{jacobians[0]} = -jacobian;
    return std::isfinite(residuals[0]);
  }

 private:
  const learning::RssiModel& model_;
  const learning::PreparedSample& sample_;
};

/// The prior on G_min as one more residual, weight * (G_min - mean): weight = sigma_rssi / sd_prior puts it
/// in the units of the RSSI residuals, so the cost is sigma^2 times the negative log posterior.
class GainMinPrior final : public ::ceres::SizedCostFunction<1, 3> {
 public:
  GainMinPrior(double mean_dbi, double weight) : mean_dbi_(mean_dbi), weight_(weight) {}

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    residuals[0] = weight_ * (parameters[0][1] - mean_dbi_);
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      jacobians[0][0] = jacobians[0][2] = 0.0;
      jacobians[0][1] = weight_;
    }
    return true;
  }

 private:
  double mean_dbi_, weight_;
};

std::unique_ptr<::ceres::LossFunction> make_loss(RobustLoss loss, double scale) {
  switch (loss) {
    case RobustLoss::huber:
      return std::make_unique<::ceres::HuberLoss>(scale);
    case RobustLoss::cauchy:
      return std::make_unique<::ceres::CauchyLoss>(scale);
    case RobustLoss::none:
      break;
  }
  return nullptr;
}

learning::FitTermination termination_of(::ceres::TerminationType type) {
  switch (type) {
    case ::ceres::CONVERGENCE:
      return learning::FitTermination::converged;
    case ::ceres::NO_CONVERGENCE:
      return learning::FitTermination::max_iterations;
    default:
      return learning::FitTermination::failed;
  }
}

}  // namespace

void CeresFitterOptions::validate() const {
  setup.validate("setup.");
  if (min_samples < 3)
    throw InvalidArgument("min_samples", std::to_string(min_samples), "must be >= 3");
  if (window_length < min_samples)
    throw InvalidArgument("window_length", std::to_string(window_length),
                          "must be >= min_samples (" + std::to_string(min_samples) + ")");
  require_positive("loss_scale_db", loss_scale_db);
  require_non_negative("gain_min_prior_sd_db", gain_min_prior_sd_db);
  if (max_iterations < 1)
    throw InvalidArgument("max_iterations", std::to_string(max_iterations), "must be >= 1");
  require_positive("function_tolerance", function_tolerance);
  require_positive("gradient_tolerance", gradient_tolerance);
  require_positive("parameter_tolerance", parameter_tolerance);
}

CeresFitter::CeresFitter(CeresFitterOptions options)
    : EnvironmentFitter((options.validate(), options.setup), options.window_length, options.min_samples),
      options_(std::move(options)) {}

std::string CeresFitter::name() const {
  return ceres_fitter_name(options_.loss);
}

void CeresFitter::fit(std::span<const learning::PreparedSample> window, Eigen::Vector3d& estimate,
                      learning::FitSummary& summary) {
  const std::unique_ptr<::ceres::LossFunction> loss = make_loss(options_.loss, options_.loss_scale_db);
  ::ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ::ceres::DO_NOT_TAKE_OWNERSHIP;
  ::ceres::Problem problem(problem_options);
  double* parameters = estimate.data();
  for (const learning::PreparedSample& sample : window)
    problem.AddResidualBlock(new RssiResidual(setup().model, sample), loss.get(), parameters);
  if (options_.gain_min_prior_sd_db > 0.0)
    problem.AddResidualBlock(new GainMinPrior(setup().initial_guess.gain_min_dbi,
                                              setup().rssi_noise_sigma_db / options_.gain_min_prior_sd_db),
                             nullptr, parameters);
  const Eigen::Vector3d lower = setup().bounds.lower(), upper = setup().bounds.upper();
  for (int i = 0; i < 3; ++i) {
    problem.SetParameterLowerBound(parameters, i, lower[i]);
    problem.SetParameterUpperBound(parameters, i, upper[i]);
  }
  ::ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ::ceres::DENSE_NORMAL_CHOLESKY;
  solver_options.max_num_iterations = options_.max_iterations;
  solver_options.function_tolerance = options_.function_tolerance;
  solver_options.gradient_tolerance = options_.gradient_tolerance;
  solver_options.parameter_tolerance = options_.parameter_tolerance;
  solver_options.logging_type = ::ceres::SILENT;
  solver_options.num_threads = 1;
  ::ceres::Solver::Summary ceres_summary;
  ::ceres::Solve(solver_options, &problem, &ceres_summary);
  summary.termination = termination_of(ceres_summary.termination_type);
  summary.message = ceres_summary.message;
  summary.iterations = ceres_summary.num_successful_steps + ceres_summary.num_unsuccessful_steps;
}

}  // namespace acda::solvers::ceres
