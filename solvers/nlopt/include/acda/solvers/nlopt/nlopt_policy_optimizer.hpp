#pragma once
// NLopt (Johnson, "The NLopt nonlinear-optimization package") behind control::PolicyOptimizer: the policy
// improvement of eq. (27) over the antenna rate within the motor limit, the algorithm chosen by NLopt's
// own name. Only deterministic algorithms that honour bound constraints in one dimension are offered:
//   derivative-free local  LN_COBYLA, LN_BOBYQA, LN_NELDERMEAD, LN_SBPLX
//   global                 GN_DIRECT, GN_DIRECT_L
//   gradient (dV/du used)  LD_MMA, LD_CCSAQ, LD_SLSQP, LD_LBFGS
// Stopping: |du| below rate_tolerance_radps (NLopt's xtol_abs) or max_evaluations (maxeval).
#include <string>
#include <vector>

#include "acda/control/policy_optimizer.hpp"

namespace acda::solvers::nlopt {

/// The names above, in that order.
const std::vector<std::string>& nlopt_algorithm_names();
/// One line on the algorithm `name` (one of the names above), for listings.
std::string nlopt_algorithm_description(const std::string& name);

/// Adds every algorithm above to control::optimizer_registry() under its NLopt name, made with the
/// registry's common options (once: later calls do nothing). Thread-safe.
void register_nlopt_optimizers();

/// The options of an NLopt policy optimiser.
struct NloptPolicyOptions {
  control::PolicyOptimizerOptions common;  ///< the tolerance and evaluation budget every back-end shares.
  std::string algorithm = "LN_BOBYQA";     ///< one of nlopt_algorithm_names().
  /// LN_* and LD_* only: NLopt's initial step, as a fraction of the rate range (0, 1].
  double initial_step_fraction = 0.1;
  void validate()
      const;  ///< throws InvalidArgument naming the field; an unknown algorithm lists the allowed.
};

/// A policy optimiser on one of NLopt's algorithms (nlopt_algorithm_names()).
class NloptPolicyOptimizer final : public control::PolicyOptimizer {
 public:
  /// Throws acda::InvalidArgument naming the field when `options` are out of range.
  explicit NloptPolicyOptimizer(NloptPolicyOptions options = {});
  std::string name() const override { return "nlopt-" + options_.algorithm; }
  bool needs_derivative() const override;
  /// The options, validated.
  const NloptPolicyOptions& nlopt_options() const { return options_; }

 private:
  void search(control::CountedObjective& objective, double rate_limit_radps, double initial_rate_radps,
              control::PolicyOptimizationSummary& summary) override;
  NloptPolicyOptions options_;
};

}  // namespace acda::solvers::nlopt
