#include "acda/control/policy_improver.hpp"

#include <utility>

#include "acda/error.hpp"

namespace acda::control {

PolicyImprover::PolicyImprover(std::unique_ptr<PolicyOptimizer> optimizer, double rate_limit_radps,
                               const PolicyIterationOptions& options)
    : optimizer_(optimizer ? std::move(optimizer)
                           : throw InvalidArgument("optimizer", "null", "must be given")),
      rate_limit_radps_(rate_limit_radps),
      options_(options) {}

PolicyIterationSummary PolicyImprover::improve(const ScalarObjective& value) {
  return iterate_policy(value, *optimizer_, rate_limit_radps_, previous_rate_radps_, options_);
}

}  // namespace acda::control
