// Policy improvement on one step of the antenna's gain (eq. 27 with N = 0): each NLopt algorithm beside the
// golden-section and dense-grid baselines; the value function is cheap here, so this is the optimisers' own
// overhead per call.
#include <benchmark/benchmark.h>

#include "acda/control/dense_grid_optimizer.hpp"
#include "acda/control/golden_section_optimizer.hpp"
#include "acda/learning/rssi_model.hpp"
#include "acda/solvers/nlopt/nlopt_policy_optimizer.hpp"

namespace {

using namespace acda;

control::ScalarObjective antenna_step(double offset_rad) {
  const model::AntennaPattern pattern;
  control::ScalarObjective objective;
  objective.value = [=](double u) { return pattern.gain_dbi(offset_rad - u); };
  objective.value_and_derivative = [=](double u, double& derivative) {
    derivative = -(pattern.gain_max_dbi - pattern.gain_min_dbi) *
                 model::array_factor_derivative(pattern, offset_rad - u);
    return pattern.gain_dbi(offset_rad - u);
  };
  return objective;
}

void run(benchmark::State& state, control::PolicyOptimizer& optimizer) {
  const control::ScalarObjective objective = antenna_step(0.4);
  long evaluations = 0;
  for (auto _ : state) {
    const control::PolicyOptimizationSummary summary = optimizer.maximize(objective, 1.5707963267948966);
    evaluations += summary.evaluations;
    benchmark::DoNotOptimize(summary.rate_radps);
  }
  state.SetLabel(optimizer.name());
  state.counters["evaluations"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kAvgIterations);
}

void BM_GoldenSection(benchmark::State& state) {
  control::GoldenSectionOptimizer optimizer;
  run(state, optimizer);
}
BENCHMARK(BM_GoldenSection)->Unit(benchmark::kMicrosecond);

void BM_DenseGridRefined(benchmark::State& state) {
  control::DenseGridOptimizer optimizer;
  run(state, optimizer);
}
BENCHMARK(BM_DenseGridRefined)->Unit(benchmark::kMicrosecond);

/// state.range(0): the index into solvers::nlopt::nlopt_algorithm_names().
void BM_Nlopt(benchmark::State& state) {
  solvers::nlopt::NloptPolicyOptions options;
  options.algorithm = solvers::nlopt::nlopt_algorithm_names().at(static_cast<std::size_t>(state.range(0)));
  solvers::nlopt::NloptPolicyOptimizer optimizer(options);
  run(state, optimizer);
}
BENCHMARK(BM_Nlopt)->DenseRange(0, 9)->Unit(benchmark::kMicrosecond);

}  // namespace
