// Issue 7's scaling figure: 100 realisations of the Table I study (every estimator in every mode, the
// particle filter at 1000 particles) on 1 and on 2 threads, wall time (the speed-up goal on this 2-core
// machine: >= 1.8x). The tables are the same whatever the jobs (tests/apps checks it bit for bit).
#include <benchmark/benchmark.h>

#include "acda/sim/estimation_study.hpp"

namespace {

void BM_EstimationStudy100Realisations(benchmark::State& state) {
  const acda::sim::Scenario scenario;
  acda::sim::EstimationStudyOptions options;
  options.realizations = 100;
  options.particle_count = 1000;
  options.jobs = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const acda::sim::EstimationStudyResult result = acda::sim::run_estimation_study(scenario, options);
    benchmark::DoNotOptimize(result.rows.data());
  }
}
BENCHMARK(BM_EstimationStudy100Realisations)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1)
    ->Repetitions(3);

}  // namespace
