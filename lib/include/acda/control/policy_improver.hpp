#pragma once
// The learned controller's policy improvement (Section III-B): policy iteration on the value of the coming
// step over the antenna's rate, by a policy optimiser, within the motor limit, warm-started from the rate
// last commanded.
#include <memory>

#include "acda/control/policy_iteration.hpp"
#include "acda/control/policy_optimizer.hpp"

namespace acda::control {

/// The learned controller's policy improvement (Section III-B): policy iteration over the antenna's rate by
/// a policy optimiser, within the motor limit, warm-started from the rate last commanded.
class PolicyImprover {
 public:
  /// `optimizer` must not be null (throws acda::InvalidArgument); `rate_limit_radps` > 0 and `options`
  /// are validated by the controller.
  PolicyImprover(std::unique_ptr<PolicyOptimizer> optimizer, double rate_limit_radps,
                 const PolicyIterationOptions& options);

  /// A new flight: the next warm start is rate 0.
  void reset() { previous_rate_radps_ = 0.0; }
  /// Policy iteration on `value` from the last command's rate; its rate may be non-finite.
  PolicyIterationSummary improve(const ScalarObjective& value);
  /// The rate that went out this step, whoever commanded it (0 after a held step): the next warm start.
  void commanded(double rate_radps) { previous_rate_radps_ = rate_radps; }

 private:
  std::unique_ptr<PolicyOptimizer> optimizer_;
  double rate_limit_radps_;
  PolicyIterationOptions options_;
  double previous_rate_radps_ = 0.0;
};

}  // namespace acda::control
