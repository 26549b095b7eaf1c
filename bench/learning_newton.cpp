// One update of the paper's learner: Newton's method on the three latest samples (issue 5: under 5 us).
#include <benchmark/benchmark.h>

#include "acda/learning/synthetic_samples.hpp"
#include "acda/solvers/newton/newton_fitter.hpp"

namespace {

using namespace acda;

/// Updates on a stream with RSSI noise `state.range(0)` dB: noise-free the warm start is already the
/// solution (the residual check and one evaluation); with noise each update solves anew.
void BM_NewtonUpdate(benchmark::State& state) {
  learning::SyntheticLinkOptions link = learning::same_type_link({11.0, -8.0, 0.25});
  link.rssi_noise_sigma_db = static_cast<double>(state.range(0));
  Rng rng = make_stream(7, 0);
  const auto samples = learning::synthetic_samples(link, 1024, rng);
  solvers::newton::NewtonFitterOptions options;
  options.setup.model = learning::rssi_model_of(link, learning::RemoteAntennaModel::same_type);
  solvers::newton::NewtonFitter fitter(options);
  std::size_t k = 0;
  long iterations = 0;
  for (auto _ : state) {
    const learning::FitSummary summary = fitter.update(samples[k++ % samples.size()]);
    iterations += summary.iterations;
    benchmark::DoNotOptimize(summary.parameters);
  }
  state.counters["newton_steps"] =
      benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
  state.counters["ill_conditioned"] = benchmark::Counter(
      static_cast<double>(fitter.totals().ill_conditioned_steps), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_NewtonUpdate)->Arg(0)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace
