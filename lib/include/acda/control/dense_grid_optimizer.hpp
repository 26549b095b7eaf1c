#pragma once
// Baseline policy optimiser: the value on a uniform grid over the rate range (global for any value
// function resolved by the grid), optionally refined by golden-section search between the best point's
// neighbours.
#include "acda/control/policy_optimizer.hpp"

namespace acda::control {

/// The grid of DenseGridOptimizer.
struct DenseGridOptions {
  int grid_points = 101;  ///< including both ends, >= 3 and <= max_evaluations.
  bool refine = true;     ///< false: the answer is the best grid point (within half a spacing).
};

/// The value on `grid_points` rates spread evenly over [-limit, limit], optionally refined by golden-section
/// search between the best point's neighbours; global for a value function the grid resolves.
class DenseGridOptimizer final : public PolicyOptimizer {
 public:
  /// Throws acda::InvalidArgument when `options` are out of range or grid_points is not in [3,
  /// options.max_evaluations].
  explicit DenseGridOptimizer(PolicyOptimizerOptions options = {}, DenseGridOptions grid = {});
  std::string name() const override { return grid_.refine ? "dense_grid_refined" : "dense_grid"; }
  /// The grid options.
  const DenseGridOptions& grid() const { return grid_; }

 private:
  void search(CountedObjective& objective, double rate_limit_radps, double initial_rate_radps,
              PolicyOptimizationSummary& summary) override;
  DenseGridOptions grid_;
};

}  // namespace acda::control
