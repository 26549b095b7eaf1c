// A policy optimiser of your own: a coarse grid over the motor's range, then the vertex of the parabola
// through the best grid point and its two neighbours. Registered by name, it runs in the library's solver
// comparison beside NLopt's algorithms and the baselines, and improves Table II's policy
// (control.optimizer).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "acda/control/optimizer_registry.hpp"
#include "acda/solvers/register.hpp"
#include "acda/studies/solver_comparison.hpp"
#include "acda/studies/table2.hpp"

namespace {

class GridParabolaOptimizer final : public acda::control::PolicyOptimizer {
 public:
  explicit GridParabolaOptimizer(const acda::control::PolicyOptimizerOptions& options)
      : PolicyOptimizer(options) {}
  std::string name() const override { return "grid-parabola"; }

 protected:
  void search(acda::control::CountedObjective& objective, double rate_limit_radps, double /*initial*/,
              acda::control::PolicyOptimizationSummary& summary) override {
    constexpr int kGrid = 21;
    const double spacing = 2.0 * rate_limit_radps / (kGrid - 1);
    double values[kGrid];
    int best = 0;
    for (int i = 0; i < kGrid; ++i) {
      values[i] = objective.value(-rate_limit_radps + i * spacing);  // NaN is read as -inf by the base
      if (values[i] > values[best])
        best = i;
    }
    summary.iterations = 1;
    summary.termination = acda::control::PolicyTermination::converged;
    const int middle = std::clamp(best, 1, kGrid - 2);
    const double left = values[middle - 1], centre = values[middle], right = values[middle + 1];
    const double curvature = left - 2.0 * centre + right;
    if (!(curvature < 0.0))  // not concave there (or not finite): the grid's best stands
      return;
    const double vertex = -rate_limit_radps + middle * spacing + 0.5 * spacing * (left - right) / curvature;
    objective.value(std::clamp(vertex, -rate_limit_radps, rate_limit_radps));  // the base keeps the best
    summary.message = "grid of 21, then the parabola's vertex";
  }
};

}  // namespace

int main() {
  using namespace acda;
  solvers::register_solvers();  // NLopt's algorithms, to compare with; Ceres for Table II's fitter
  control::optimizer_registry().add("grid-parabola", "21-point grid, then a parabola through the best three",
                                    [](const control::PolicyOptimizerOptions& options) {
                                      return std::make_unique<GridParabolaOptimizer>(options);
                                    });

  // The closed form first: V(u) = -(u - 0.3)^2 has its maximum at u = 0.3, which a parabola finds exactly.
  control::ScalarObjective quadratic;
  quadratic.value = [](double u) { return -(u - 0.3) * (u - 0.3); };
  const control::PolicyOptimizationSummary parabola =
      control::make_optimizer("grid-parabola")->maximize(quadratic, 1.5);
  std::printf("grid-parabola on -(u - 0.3)^2: u = %.12f in %d evaluations\n", parabola.rate_radps,
              parabola.evaluations);
  if (std::abs(parabola.rate_radps - 0.3) > 1e-12)
    return 1;

  // The solver comparison (acda compare-solvers): every registered optimiser on the same value functions.
  studies::SolverComparisonSettings settings;
  settings.samples = 3;
  settings.repetitions = 4;
  const sim::Scenario scenario;
  const studies::SolverComparisonRuns runs =
      studies::run_solver_comparison(scenario, settings, 0, settings.repetitions);
  for (const studies::OptimizerRow& row : studies::optimizer_rows(runs))
    if (row.optimizer == "grid-parabola" || row.optimizer == "golden_section" || row.optimizer == "LN_BOBYQA")
      std::printf("optimizer %s: mean rate error %.2e rad/s, %.1f evaluations per call, %d failures\n",
                  row.optimizer.c_str(), row.mean_rate_error_radps, row.evaluations_per_call, row.failures);

  // Table II's learned controller improving its policy with it.
  studies::Table2Spec table;
  table.control.optimizer = "grid-parabola";
  table.controllers = {"oracle", "learned-fused"};
  table.realizations = 2;
  for (const sim::ArmSummary& arm : studies::run_table2(scenario, table).summaries)
    std::printf("controller %s with grid-parabola: mean RSSI %.2f dBm\n", arm.name.c_str(),
                arm.rssi_true_dbm.mean);
  return 0;
}
