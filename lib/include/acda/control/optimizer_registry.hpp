#pragma once
// The registry of policy optimisers (acda/registry.hpp). The library registers its baselines on first use
// (golden_section, dense_grid); the NLopt back-end adds its algorithms with
// acda::solvers::register_solvers(); a user's optimiser is added with optimizer_registry().add(...).
#include <functional>
#include <memory>
#include <string>

#include "acda/control/policy_optimizer.hpp"
#include "acda/registry.hpp"

namespace acda::control {

/// Makes a policy optimiser with the given options.
using OptimizerFactory = std::function<std::unique_ptr<PolicyOptimizer>(const PolicyOptimizerOptions&)>;
/// The registry of policy optimisers.
using OptimizerRegistry = Registry<OptimizerFactory>;

/// The one registry of policy optimisers, with the library's baselines registered.
OptimizerRegistry& optimizer_registry();

/// The optimiser registered as `name`, made with `options`. Throws InvalidArgument naming `field` for an
/// unknown or unavailable name, and whatever the optimiser refuses of `options`.
std::unique_ptr<PolicyOptimizer> make_optimizer(const std::string& name,
                                                const PolicyOptimizerOptions& options = {},
                                                const std::string& field = "optimizer");

}  // namespace acda::control
