#include <memory>
#include <mutex>

#include "acda/control/optimizer_registry.hpp"
#include "acda/solvers/nlopt/nlopt_policy_optimizer.hpp"

namespace acda::solvers::nlopt {

void register_nlopt_optimizers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (const std::string& name : nlopt_algorithm_names())
      control::optimizer_registry().add(name, nlopt_algorithm_description(name),
                                        [name](const control::PolicyOptimizerOptions& common) {
                                          NloptPolicyOptions options;
                                          options.common = common;
                                          options.algorithm = name;
                                          return std::make_unique<NloptPolicyOptimizer>(options);
                                        });
  });
}

}  // namespace acda::solvers::nlopt
