#include "acda/solvers/ceres/ceres_fitter.hpp"

#include <cmath>
#include <memory>

#include <ceres/ceres.h>

#include "acda/require.hpp"
#include "ceres_solve.hpp"

namespace acda::solvers::ceres {

namespace {

using RssiResidual =
    detail::RssiResidual<learning::RssiModel, learning::PreparedSample, learning::EnvironmentParameters, 3>;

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
  const std::unique_ptr<::ceres::LossFunction> loss =
      detail::make_loss(options_.loss, options_.loss_scale_db);
  ::ceres::Problem problem(detail::problem_options());
  double* parameters = estimate.data();
  for (const learning::PreparedSample& sample : window)
    problem.AddResidualBlock(new RssiResidual(setup().model, sample), loss.get(), parameters);
  if (options_.gain_min_prior_sd_db > 0.0)
    problem.AddResidualBlock(
        new detail::GainMinPrior<3>(setup().initial_guess.gain_min_dbi,
                                    setup().rssi_noise_sigma_db / options_.gain_min_prior_sd_db),
        nullptr, parameters);
  const Eigen::Vector3d lower = setup().bounds.lower(), upper = setup().bounds.upper();
  detail::solve_bounded(problem, parameters, lower.data(), upper.data(), 3,
                        detail::solver_options(options_.max_iterations, options_.function_tolerance,
                                               options_.gradient_tolerance, options_.parameter_tolerance),
                        summary.termination, summary.message, summary.iterations);
}

}  // namespace acda::solvers::ceres
