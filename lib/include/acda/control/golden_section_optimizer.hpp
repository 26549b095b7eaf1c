#pragma once
// Baseline policy optimiser: golden-section search over the whole rate range (exact for a unimodal value
// function, linear convergence by 0.618 per evaluation), the two ends of the range evaluated as well so
// that a maximiser on the motor limit is returned exactly.
#include "acda/control/policy_optimizer.hpp"

namespace acda::control {

/// What golden_section_maximize did.
struct GoldenSectionResult {
  int iterations = 0;      ///< bracket reductions.
  bool converged = false;  ///< the bracket shrank below the tolerance within the evaluation budget.
};

/// Golden-section maximisation of `objective` on [lower, upper] until the bracket is narrower than
/// `tolerance` or `objective` has made `max_evaluations` evaluations in all.
GoldenSectionResult golden_section_maximize(CountedObjective& objective, double lower, double upper,
                                            double tolerance, int max_evaluations);

/// Golden-section search over the whole rate range [-limit, limit], both ends evaluated as well, so that a
/// maximiser on the motor limit is returned exactly; exact for a unimodal value function.
class GoldenSectionOptimizer final : public PolicyOptimizer {
 public:
  /// Throws acda::InvalidArgument when `options` are out of range.
  explicit GoldenSectionOptimizer(PolicyOptimizerOptions options = {}) : PolicyOptimizer(options) {}
  std::string name() const override { return "golden_section"; }

 private:
  void search(CountedObjective& objective, double rate_limit_radps, double initial_rate_radps,
              PolicyOptimizationSummary& summary) override;
};

}  // namespace acda::control
