// One control step of a swarm (acda/sim/network_simulator.hpp) for N = 2..64 UAVs, K = min(N - 1, 4)
// antennas each: every UAV's predictor (the tracking one runs a filter per directed link, the learned one a
// shift filter per antenna beside them), the assignment,
// the pointing, the flight and every pair's RSSI. Counters: the directed links, the time per directed link,
// and the heap a simulation holds after its construction (bytes per directed link), from this program's own
// count of what operator new hands out and delete takes back.
#include <benchmark/benchmark.h>

#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>
#include <optional>

#include "acda/sim/network_simulator.hpp"

namespace {

std::atomic<long long> live_heap_bytes{0};

}  // namespace

void* operator new(std::size_t size) {
  void* block = std::malloc(size == 0 ? 1 : size);
  if (block == nullptr)
    throw std::bad_alloc();
  live_heap_bytes += static_cast<long long>(malloc_usable_size(block));
  return block;
}
void operator delete(void* block) noexcept {
  if (block == nullptr)
    return;
  live_heap_bytes -= static_cast<long long>(malloc_usable_size(block));
  std::free(block);
}
void operator delete(void* block, std::size_t) noexcept {
  operator delete(block);
}

namespace {

acda::sim::NetworkScenario swarm(int uav_count) {
  acda::sim::NetworkScenario scenario;
  scenario.uav_count = uav_count;
  scenario.antennas_per_uav = std::min(uav_count - 1, 4);
  scenario.duration_s = 2000.0;  // steps enough that a rebuild is rare
  return scenario;
}

void network_step(benchmark::State& state, const char* predictor) {
  const acda::sim::NetworkScenario scenario = swarm(static_cast<int>(state.range(0)));
  const acda::sim::NetworkPredictorFactory factory =
      acda::sim::network_predictor_registry().factory("predictor", predictor);
  std::optional<acda::sim::NetworkSimulation> simulation;
  const long long before = live_heap_bytes;
  simulation.emplace(scenario, 1, factory);
  const long long held = live_heap_bytes - before;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    if (simulation->done()) {
      state.PauseTiming();
      simulation.reset();
      simulation.emplace(scenario, ++seed, factory);
      state.ResumeTiming();
    }
    simulation->step();
    benchmark::DoNotOptimize(simulation->rssi_true_dbm().data());
  }
  const double links = scenario.directed_link_count();
  state.counters["directed_links"] = links;
  state.counters["per_link"] =
      benchmark::Counter(links, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["heap_bytes_per_link"] = static_cast<double>(held) / links;
}

void BM_NetworkStepTracking(benchmark::State& state) {
  network_step(state, "tracking");
}
void BM_NetworkStepLearned(benchmark::State& state) {
  network_step(state, "learned");
}
void BM_NetworkStepGpsAlignment(benchmark::State& state) {
  network_step(state, "gps-alignment");
}
void BM_NetworkStepOracle(benchmark::State& state) {
  network_step(state, "oracle");
}
BENCHMARK(BM_NetworkStepTracking)->RangeMultiplier(2)->Range(2, 64)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NetworkStepLearned)->Arg(16)->Arg(64)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NetworkStepGpsAlignment)->Arg(64)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NetworkStepOracle)->Arg(64)->Unit(benchmark::kMillisecond);

}  // namespace
