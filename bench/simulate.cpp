// One 45-step realisation of the paper's default study with the oracle controller (issue 2's figure).
#include <benchmark/benchmark.h>

#include "acda/sim/simulator.hpp"

namespace {

void BM_SimulateOracleRealisation(benchmark::State& state) {
  const acda::sim::Scenario scenario;
  acda::control::OracleController a(scenario.uavs[0].antenna.environment_shift_rad);
  acda::control::OracleController b(scenario.uavs[1].antenna.environment_shift_rad);
  std::uint64_t seed = 0;
  for (auto _ : state) {
    acda::sim::Realization r = acda::sim::simulate(scenario, seed++, {&a, &b});
    benchmark::DoNotOptimize(r.steps.data());
  }
}
BENCHMARK(BM_SimulateOracleRealisation)->Unit(benchmark::kMicrosecond);

}  // namespace
