#include "acda/control/policy_optimizer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "acda/require.hpp"

namespace acda::control {

const char* to_string(PolicyTermination termination) {
  switch (termination) {
    case PolicyTermination::converged:
      return "converged";
    case PolicyTermination::max_evaluations:
      return "max_evaluations";
    case PolicyTermination::failed:
      break;
  }
  return "failed";
}

void PolicyOptimizerOptions::validate(const std::string& prefix) const {
  require_positive(prefix + "rate_tolerance_radps", rate_tolerance_radps);
  if (max_evaluations < 3)
    throw InvalidArgument(prefix + "max_evaluations", std::to_string(max_evaluations), "must be >= 3");
}

std::string PolicyOptimizationSummary::brief_report() const {
  std::ostringstream out;
  out.precision(10);
  out << to_string(termination) << ": rate " << rate_radps << " rad/s, value " << value << "; " << evaluations
      << " evaluations, " << iterations << " iterations, " << time_s * 1e6 << " us";
  return out.str();
}

std::string PolicyOptimizationSummary::full_report() const {
  std::ostringstream out;
  out.precision(10);
  out << "Policy optimisation\n  termination         " << to_string(termination)
      << (message.empty() ? "" : " (" + message + ")") << "\n  rate_radps          " << rate_radps
      << "\n  value               " << value << "\n  evaluations         " << evaluations
      << "\n  non_finite_values   " << non_finite_values << "\n  iterations          " << iterations
      << "\n  time (us)           " << time_s * 1e6 << '\n';
  return out.str();
}

std::ostream& operator<<(std::ostream& out, const PolicyOptimizationSummary& summary) {
  return out << summary.full_report();
}

double CountedObjective::record(double rate_radps, double value) {
  ++evaluations_;
  if (!std::isfinite(value)) {
    ++non_finite_values_;
    value = -std::numeric_limits<double>::infinity();
  }
  if (value > best_value_ || evaluations_ == 1) {
    best_value_ = value;
    best_rate_ = rate_radps;
  }
  return value;
}

double CountedObjective::value(double rate_radps) {
  return record(rate_radps, objective_.value(rate_radps));
}

double CountedObjective::value_and_derivative(double rate_radps, double& derivative) {
  const double value = record(rate_radps, objective_.value_and_derivative(rate_radps, derivative));
  if (!std::isfinite(derivative))
    derivative = 0.0;
  return value;
}

PolicyOptimizer::PolicyOptimizer(PolicyOptimizerOptions options) : options_(options) {
  options_.validate("");
}

PolicyOptimizationSummary PolicyOptimizer::maximize(const ScalarObjective& objective, double rate_limit_radps,
                                                    double initial_rate_radps) {
  require_positive("rate_limit_radps", rate_limit_radps);
  require_finite("initial_rate_radps", initial_rate_radps);
  if (!objective.value)
    throw InvalidArgument("objective.value", "empty", "must be set");
  if (needs_derivative() && !objective.value_and_derivative)
    throw InvalidArgument("objective.value_and_derivative", "empty", "must be set for " + name());
  const auto start = std::chrono::steady_clock::now();
  CountedObjective counted(objective);
  PolicyOptimizationSummary summary;
  search(counted, rate_limit_radps, std::clamp(initial_rate_radps, -rate_limit_radps, rate_limit_radps),
         summary);
  summary.rate_radps = counted.best_rate_radps();
  summary.value = counted.best_value();
  summary.evaluations = counted.evaluations();
  summary.non_finite_values = counted.non_finite_values();
  summary.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace acda::control
