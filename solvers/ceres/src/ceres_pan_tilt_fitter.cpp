#include "acda/solvers/ceres/ceres_pan_tilt_fitter.hpp"

#include <cmath>
#include <memory>

#include <ceres/ceres.h>

#include "acda/require.hpp"
#include "ceres_solve.hpp"

namespace acda::solvers::ceres {
namespace {

using PanTiltRssiResidual = detail::RssiResidual<learning::PanTiltRssiModel, learning::PreparedPanTiltSample,
                                                 learning::PanTiltEnvironment, 4>;

}  // namespace

void CeresPanTiltFitterOptions::validate() const {
  setup.validate("setup.");
  require_positive("loss_scale_db", loss_scale_db);
  if (max_iterations < 1)
    throw InvalidArgument("max_iterations", std::to_string(max_iterations), "must be >= 1");
}

CeresPanTiltFitter::CeresPanTiltFitter(CeresPanTiltFitterOptions options)
    : PanTiltFitter((options.validate(), options.setup)), options_(std::move(options)) {}

void CeresPanTiltFitter::solve(std::span<const learning::PreparedPanTiltSample> samples,
                               Eigen::Vector4d& estimate, learning::PanTiltFit& fit) {
  const std::unique_ptr<::ceres::LossFunction> loss =
      detail::make_loss(options_.loss, options_.loss_scale_db);
  ::ceres::Problem problem(detail::problem_options());
  double* parameters = estimate.data();
  for (const learning::PreparedPanTiltSample& sample : samples)
    problem.AddResidualBlock(new PanTiltRssiResidual(setup().model, sample), loss.get(), parameters);
  if (setup().gain_min_prior_sd_db > 0.0)
    problem.AddResidualBlock(
        new detail::GainMinPrior<4>(setup().prior_gain_min_dbi,
                                    setup().rssi_noise_sigma_db / setup().gain_min_prior_sd_db),
        nullptr, parameters);
  const double azimuth_sd = setup().azimuth_shift_prior_sd_rad,
               elevation_sd = setup().elevation_shift_prior_sd_rad;
  if (azimuth_sd > 0.0 || elevation_sd > 0.0) {
    const auto weight = [&](double sd) { return sd > 0.0 ? setup().rssi_noise_sigma_db / sd : 0.0; };
    problem.AddResidualBlock(new detail::ZeroMeanPrior<4>(2, weight(azimuth_sd), weight(elevation_sd)),
                             nullptr, parameters);
  }
  const Eigen::Vector4d lower = setup().bounds.lower(), upper = setup().bounds.upper();
  const CeresFitterOptions defaults;  // the 2-D fitter's tolerances
  detail::solve_bounded(problem, parameters, lower.data(), upper.data(), 4,
                        detail::solver_options(options_.max_iterations, defaults.function_tolerance,
                                               defaults.gradient_tolerance, defaults.parameter_tolerance),
                        fit.termination, fit.message, fit.iterations);
}

}  // namespace acda::solvers::ceres
