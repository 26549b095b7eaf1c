#include "acda/control/optimizer_registry.hpp"

#include "acda/control/dense_grid_optimizer.hpp"
#include "acda/control/golden_section_optimizer.hpp"

namespace acda::control {

namespace {

void register_baselines(OptimizerRegistry& registry) {
  registry.add("golden_section", "golden-section search on the motor's range (a unimodal baseline)",
               [](const PolicyOptimizerOptions& options) {
                 return std::make_unique<GoldenSectionOptimizer>(options);
               });
  registry.add(
      "dense_grid", "a dense grid over the motor's range, best point kept (a global baseline)",
      [](const PolicyOptimizerOptions& options) { return std::make_unique<DenseGridOptimizer>(options); });
}

}  // namespace

OptimizerRegistry& optimizer_registry() {
  static OptimizerRegistry registry("policy optimizer", register_baselines);
  return registry;
}

std::unique_ptr<PolicyOptimizer> make_optimizer(const std::string& name,
                                                const PolicyOptimizerOptions& options,
                                                const std::string& field) {
  return optimizer_registry().factory(field, name)(options);
}

}  // namespace acda::control
