#include "acda/control/policy_iteration.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "acda/require.hpp"

namespace acda::control {

void PolicyIterationOptions::validate(const std::string& prefix) const {
  require_positive(prefix + "rate_tolerance_radps", rate_tolerance_radps);
  if (max_iterations < 1)
    throw InvalidArgument(prefix + "max_iterations", std::to_string(max_iterations), "must be >= 1");
}

const char* to_string(PolicyIterationTermination termination) {
  return termination == PolicyIterationTermination::converged ? "converged" : "max_iterations";
}

std::string PolicyIterationSummary::brief_report() const {
  std::ostringstream out;
  out.precision(10);
  out << to_string(termination) << ": rate " << rate_radps << " rad/s, value " << value << " (from "
      << initial_value << "); " << iterations << " improvements, " << evaluations << " evaluations, "
      << time_s * 1e6 << " us";
  return out.str();
}

std::string PolicyIterationSummary::full_report() const {
  std::ostringstream out;
  out.precision(10);
  out << "Policy iteration\n  termination         " << to_string(termination) << "\n  rate_radps          "
      << rate_radps << "\n  value               " << value << "\n  initial_value       " << initial_value
      << "\n  iterations          " << iterations << "\n  evaluations         " << evaluations
      << "\n  optimizer_failures  " << optimizer_failures << "\n  time (us)           " << time_s * 1e6
      << "\n  last improvement: " << last_improvement.brief_report() << '\n';
  return out.str();
}

std::ostream& operator<<(std::ostream& out, const PolicyIterationSummary& summary) {
  return out << summary.full_report();
}

PolicyIterationSummary iterate_policy(const ScalarObjective& value, PolicyOptimizer& optimizer,
                                      double rate_limit_radps, double initial_rate_radps,
                                      const PolicyIterationOptions& options) {
  options.validate("policy_iteration.");
  require_positive("rate_limit_radps", rate_limit_radps);
  require_finite("initial_rate_radps", initial_rate_radps);
  if (!value.value)
    throw InvalidArgument("value.value", "empty", "must be set");
  const auto start = std::chrono::steady_clock::now();
  PolicyIterationSummary summary;
  double rate = std::clamp(initial_rate_radps, -rate_limit_radps, rate_limit_radps);
  double current = value.value(rate);  // policy evaluation (eq. 26)
  if (!std::isfinite(current))
    current = -INFINITY;
  summary.initial_value = current;
  summary.evaluations = 1;
  while (summary.iterations < options.max_iterations) {
    ++summary.iterations;
    summary.last_improvement = optimizer.maximize(value, rate_limit_radps, rate);  // eq. (27)
    summary.evaluations += summary.last_improvement.evaluations;
    if (summary.last_improvement.termination == PolicyTermination::failed)
      ++summary.optimizer_failures;
    double change = 0.0;  // an improvement that is none leaves the policy as it is
    if (summary.last_improvement.value > current) {
      change = std::abs(summary.last_improvement.rate_radps - rate);
      rate = summary.last_improvement.rate_radps;
      current = summary.last_improvement.value;  // the evaluation of the new policy: already known
    }
    if (change < options.rate_tolerance_radps) {
      summary.termination = PolicyIterationTermination::converged;
      break;
    }
  }
  summary.rate_radps = rate;
  summary.value = current;
  summary.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace acda::control
