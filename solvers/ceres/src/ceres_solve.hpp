#pragma once
// What the Ceres fitters share (internal to solvers/ceres): the robust loss, Ceres' termination in acda's
// words, and the solver's options for a small dense bounded problem.
#include <cmath>
#include <memory>
#include <string>

#include <ceres/ceres.h>
#include <Eigen/Core>

#include "acda/learning/fit_summary.hpp"
#include "acda/solvers/ceres/ceres_fitter.hpp"

namespace acda::solvers::ceres::detail {

/// One sample's residual z - model(p) and its analytic derivative, for a model of N parameters whose
/// predict_rssi_dbm(Parameters, Sample, Eigen::Matrix<double, 1, N>*) gives both and whose Parameters are
/// made by from_vector (learning::RssiModel, learning::PanTiltRssiModel).
template <class Model, class Sample, class Parameters, int N>
class RssiResidual final : public ::ceres::SizedCostFunction<1, N> {
 public:
  RssiResidual(const Model& model, const Sample& sample) : model_(model), sample_(sample) {}

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const Parameters p =
        Parameters::from_vector(Eigen::Map<const Eigen::Matrix<double, N, 1>>(parameters[0]));
    const bool with_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
    Eigen::Matrix<double, 1, N> jacobian;
    residuals[0] =
        sample_.rssi_dbm - model_.predict_rssi_dbm(p, sample_, with_jacobian ? &jacobian : nullptr);
    if (with_jacobian)
      Eigen::Map<Eigen::Matrix<double, 1, N>>{jacobians[0]} = -jacobian;
    return std::isfinite(residuals[0]);
  }

 private:
  const Model& model_;
  const Sample& sample_;
};

/// The prior on G_min (the parameter block's entry 1 of N) as one more residual, weight * (G_min - mean):
/// weight = sigma_rssi / sd_prior puts it in the units of the RSSI residuals, so the cost is sigma^2 times
/// the negative log posterior.
template <int N>
class GainMinPrior final : public ::ceres::SizedCostFunction<1, N> {
 public:
  GainMinPrior(double mean_dbi, double weight) : mean_dbi_(mean_dbi), weight_(weight) {}

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    residuals[0] = weight_ * (parameters[0][1] - mean_dbi_);
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      for (int i = 0; i < N; ++i)
        jacobians[0][i] = 0.0;
      jacobians[0][1] = weight_;
    }
    return true;
  }

 private:
  double mean_dbi_, weight_;
};

/// Gaussian priors at 0 on the parameter block's entries `first`, first + 1 of N as two more residuals,
/// weight_i * p_i, in the units of the RSSI residuals as GainMinPrior's (a weight of 0: that entry's prior
/// absent).
template <int N>
class ZeroMeanPrior final : public ::ceres::SizedCostFunction<2, N> {
 public:
  ZeroMeanPrior(int first, double first_weight, double second_weight)
      : first_(first), weights_{first_weight, second_weight} {}

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    for (int r = 0; r < 2; ++r)
      residuals[r] = weights_[r] * parameters[0][first_ + r];
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      for (int i = 0; i < 2 * N; ++i)
        jacobians[0][i] = 0.0;
      for (int r = 0; r < 2; ++r)
        jacobians[0][r * N + first_ + r] = weights_[r];  // row-major: residual r, parameter first + r
    }
    return true;
  }

 private:
  int first_;
  double weights_[2];
};

/// The loss of `loss` at `scale` (dB of residual); null for plain least squares.
std::unique_ptr<::ceres::LossFunction> make_loss(RobustLoss loss, double scale);

/// Ceres' termination as a fit's.
learning::FitTermination termination_of(::ceres::TerminationType type);

/// Dense normal Cholesky, silent, one thread, with these limits.
::ceres::Solver::Options solver_options(int max_iterations, double function_tolerance,
                                        double gradient_tolerance, double parameter_tolerance);

/// A problem that does not own its loss functions.
::ceres::Problem::Options problem_options();

/// Bounds each of the `size` entries of the block `parameters` within [lower, upper], solves with
/// `options`, and reports how it ended.
void solve_bounded(::ceres::Problem& problem, double* parameters, const double* lower, const double* upper,
                   int size, const ::ceres::Solver::Options& options, learning::FitTermination& termination,
                   std::string& message, int& iterations);

}  // namespace acda::solvers::ceres::detail
