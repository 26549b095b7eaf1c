#include "acda/control/dense_grid_optimizer.hpp"

#include <algorithm>

#include "acda/control/golden_section_optimizer.hpp"
#include "acda/error.hpp"

namespace acda::control {

DenseGridOptimizer::DenseGridOptimizer(PolicyOptimizerOptions options, DenseGridOptions grid)
    : PolicyOptimizer(options), grid_(grid) {
  if (grid_.grid_points < 3 || grid_.grid_points > options.max_evaluations)
    throw InvalidArgument(
        "grid_points", std::to_string(grid_.grid_points),
        "must be in [3, max_evaluations = " + std::to_string(options.max_evaluations) + "]");
}

void DenseGridOptimizer::search(CountedObjective& objective, double rate_limit_radps, double,
                                PolicyOptimizationSummary& summary) {
  const double spacing = 2.0 * rate_limit_radps / (grid_.grid_points - 1);
  for (int i = 0; i < grid_.grid_points; ++i)
    objective.value(std::min(-rate_limit_radps + i * spacing, rate_limit_radps));
  summary.iterations = 1;
  summary.termination = PolicyTermination::converged;
  if (!grid_.refine || spacing <= options().rate_tolerance_radps)
    return;
  const double best = objective.best_rate_radps();
  const GoldenSectionResult result = golden_section_maximize(
      objective, std::max(best - spacing, -rate_limit_radps), std::min(best + spacing, rate_limit_radps),
      options().rate_tolerance_radps, options().max_evaluations);
  summary.iterations += result.iterations;
  if (!result.converged)
    summary.termination = PolicyTermination::max_evaluations;
}

}  // namespace acda::control
