#pragma once
// Policy iteration (eqs. 26-27) at one control step: evaluate the current policy u_j with the value
// function (eq. 26), improve it to u_{j+1} = argmax V (eq. 27) through a PolicyOptimizer, until the policy
// changes by less than a tolerance or an iteration cap is reached; the summary says which.
//
// What the iterations mean here: the policy is the antenna rate held over the look-ahead window, and V is
// evaluated exactly for it (a weighted sum, no bootstrapping). With the learned model fixed within the step,
// the first improvement already returns the maximiser, and the second only confirms it: a converged step
// takes two improvements (one for a policy already optimal). The paper's index j also advances the
// learning -- z_{j,R} is the model learned at iteration j -- which happens across time steps here: each
// step's fitter update is one learning iteration, and its policy iteration starts from the previous
// step's rate (warm start).
#include <ostream>
#include <string>

#include "acda/control/policy_optimizer.hpp"

namespace acda::control {

/// The stopping rule of policy iteration.
struct PolicyIterationOptions {
  double rate_tolerance_radps = 1e-4;              ///< stop when |u_{j+1} - u_j| is below this, > 0.
  int max_iterations = 10;                         ///< improvements at most, >= 1.
  void validate(const std::string& prefix) const;  ///< throws InvalidArgument naming the field and range.
};

/// How policy iteration ended.
enum class PolicyIterationTermination {
  converged,       ///< the policy changed by less than the tolerance.
  max_iterations,  ///< the cap was reached first.
};
/// "converged", "max_iterations".
const char* to_string(PolicyIterationTermination termination);

/// What one policy iteration did.
struct PolicyIterationSummary {
  double rate_radps = 0.0;     ///< the final policy.
  double value = 0.0;          ///< V there.
  double initial_value = 0.0;  ///< V at the initial policy.
  int iterations = 0;          ///< improvements made.
  int evaluations = 0;         ///< of V, the policy evaluations and all the optimiser's.
  int optimizer_failures = 0;  ///< improvements whose optimiser reported failure (their best point is used).
  PolicyIterationTermination termination = PolicyIterationTermination::max_iterations;  ///< how it ended.
  PolicyOptimizationSummary last_improvement;  ///< the optimiser's summary of the last improvement.
  double time_s = 0.0;                         ///< wall time (s).

  std::string brief_report() const;  ///< one line.
  std::string full_report() const;   ///< several lines, every field.
};
/// Writes summary.brief_report().
std::ostream& operator<<(std::ostream& out, const PolicyIterationSummary& summary);

/// Policy iteration from `initial_rate_radps` (clamped into [-rate_limit, rate_limit]). An improvement that
/// would lower V is not taken (the policy-improvement theorem; a local optimiser can return worse when its
/// evaluation budget runs out). Throws InvalidArgument for a bad call, as PolicyOptimizer::maximize.
PolicyIterationSummary iterate_policy(const ScalarObjective& value, PolicyOptimizer& optimizer,
                                      double rate_limit_radps, double initial_rate_radps,
                                      const PolicyIterationOptions& options);

}  // namespace acda::control
