#include "ceres_solve.hpp"

namespace acda::solvers::ceres::detail {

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

::ceres::Solver::Options solver_options(int max_iterations, double function_tolerance,
                                        double gradient_tolerance, double parameter_tolerance) {
  ::ceres::Solver::Options options;
  options.linear_solver_type = ::ceres::DENSE_NORMAL_CHOLESKY;
  options.max_num_iterations = max_iterations;
  options.function_tolerance = function_tolerance;
  options.gradient_tolerance = gradient_tolerance;
  options.parameter_tolerance = parameter_tolerance;
  options.logging_type = ::ceres::SILENT;
  options.num_threads = 1;
  return options;
}

::ceres::Problem::Options problem_options() {
  ::ceres::Problem::Options options;
  options.loss_function_ownership = ::ceres::DO_NOT_TAKE_OWNERSHIP;
  return options;
}

void solve_bounded(::ceres::Problem& problem, double* parameters, const double* lower, const double* upper,
                   int size, const ::ceres::Solver::Options& options, learning::FitTermination& termination,
                   std::string& message, int& iterations) {
  for (int i = 0; i < size; ++i) {
    problem.SetParameterLowerBound(parameters, i, lower[i]);
    problem.SetParameterUpperBound(parameters, i, upper[i]);
  }
  ::ceres::Solver::Summary summary;
  ::ceres::Solve(options, &problem, &summary);
  termination = termination_of(summary.termination_type);
  message = summary.message;
  iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
}

}  // namespace acda::solvers::ceres::detail
