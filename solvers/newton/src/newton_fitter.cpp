#include "acda/solvers/newton/newton_fitter.hpp"

#include <algorithm>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "acda/require.hpp"

namespace acda::solvers::newton {

namespace {
constexpr std::size_t kEquations = 3;  // three samples, three unknowns (Section III-A2)
}

IllConditionedStep ill_conditioned_step_from_name(const std::string& field, const std::string& name) {
  for (const auto handling : {IllConditionedStep::damp, IllConditionedStep::skip})
    if (name == to_string(handling))
      return handling;
  throw InvalidArgument(field, name, "must be one of: damp, skip");
}

const char* to_string(IllConditionedStep handling) {
  return handling == IllConditionedStep::damp ? "damp" : "skip";
}

void NewtonFitterOptions::validate() const {
  setup.validate("setup.");
  if (max_iterations < 1)
    throw InvalidArgument("max_iterations", std::to_string(max_iterations), "must be >= 1");
  require_positive("step_tolerance", step_tolerance);
  require_positive("residual_tolerance_db", residual_tolerance_db);
  if (!(min_reciprocal_condition > 0.0 && min_reciprocal_condition < 1.0))
    throw InvalidArgument("min_reciprocal_condition", to_text(min_reciprocal_condition), "must be in (0, 1)");
  require_positive("damping", damping);
}

NewtonFitter::NewtonFitter(NewtonFitterOptions options)
    : EnvironmentFitter((options.validate(), options.setup), kEquations, kEquations),
      options_(std::move(options)) {}

void NewtonFitter::fit(std::span<const learning::PreparedSample> window, Eigen::Vector3d& estimate,
                       learning::FitSummary& summary) {
  const learning::RssiModel& model = setup().model;
  const learning::ParameterBounds& bounds = setup().bounds;
  const Eigen::Vector3d start = estimate;
  Eigen::Vector3d residual;
  Eigen::Matrix3d jacobian;
  Eigen::RowVector3d row;
  summary.termination = learning::FitTermination::max_iterations;
  double previous_residual_norm = std::numeric_limits<double>::infinity();
  for (int iteration = 0; iteration < options_.max_iterations; ++iteration) {
    const auto parameters = learning::EnvironmentParameters::from_vector(estimate);
    for (std::size_t i = 0; i < kEquations; ++i) {
      residual[i] = model.predict_rssi_dbm(parameters, window[i], &row) - window[i].rssi_dbm;
      jacobian.row(i) = row;
    }
    if (residual.lpNorm<Eigen::Infinity>() < options_.residual_tolerance_db) {
      summary.termination = learning::FitTermination::converged;
      break;
    }
    const double residual_norm = residual.norm();
    if (iteration > 0 && bounds.on_bound(estimate) && residual_norm >= previous_residual_norm) {
      summary.termination = learning::FitTermination::converged;
      summary.message = "stalled on a bound: the three equations have no solution inside the bounds";
      break;
    }
    previous_residual_norm = residual_norm;
    summary.iterations = iteration + 1;
    const Eigen::PartialPivLU<Eigen::Matrix3d> lu(jacobian);
    Eigen::Vector3d step;
    if (lu.rcond() >= options_.min_reciprocal_condition) {
      step = -lu.solve(residual);
    } else {
      ++summary.ill_conditioned_steps;
      if (options_.ill_conditioned_step == IllConditionedStep::skip) {
        estimate = start;
        summary.termination = learning::FitTermination::ill_conditioned;
        summary.message = "singular Jacobian: step skipped";
        return;
      }
      const Eigen::Matrix3d normal = jacobian.transpose() * jacobian;
      const double mu = options_.damping * std::max(normal.trace() / 3.0, 1e-12);
      step = -(normal + mu * Eigen::Matrix3d::Identity()).ldlt().solve(jacobian.transpose() * residual);
    }
    const Eigen::Vector3d next = bounds.clamp(estimate + step);
    const double moved = (next - estimate).lpNorm<Eigen::Infinity>();
    estimate = next;
    if (!(moved >= options_.step_tolerance)) {  // also stops on a step clamped to nothing at a bound
      summary.termination = learning::FitTermination::converged;
      break;
    }
  }
  if (!estimate.allFinite()) {
    estimate = start;
    summary.termination = learning::FitTermination::failed;
    summary.message = "non-finite iterate";
  }
}

}  // namespace acda::solvers::newton
