// One Ceres fit on a full 20-sample sliding window, warm-started from the last (issue 5: under 200 us).
#include <benchmark/benchmark.h>

#include "acda/learning/synthetic_samples.hpp"
#include "acda/solvers/ceres/ceres_fitter.hpp"

namespace {

using namespace acda;

/// state.range(0): the robust loss (0 none, 1 Huber, 2 Cauchy); 2 dB RSSI noise, the beam swept +-0.5 rad.
void BM_CeresWindowFit(benchmark::State& state) {
  learning::SyntheticLinkOptions link = learning::same_type_link({11.0, -8.0, 0.25});
  link.aim_offset_rad = 0.25;
  link.rssi_noise_sigma_db = 2.0;
  Rng rng = make_stream(8, 0);
  const auto samples = learning::synthetic_samples(link, 1024, rng);
  solvers::ceres::CeresFitterOptions options;
  options.setup.model = learning::rssi_model_of(link, learning::RemoteAntennaModel::same_type);
  options.window_length = 20;
  options.loss = static_cast<solvers::ceres::RobustLoss>(state.range(0));
  solvers::ceres::CeresFitter fitter(options);
  for (std::size_t k = 0; k < options.window_length; ++k)
    fitter.update(samples[k]);
  std::size_t k = options.window_length;
  long iterations = 0;
  for (auto _ : state) {
    const learning::FitSummary summary = fitter.update(samples[k++ % samples.size()]);
    iterations += summary.iterations;
    benchmark::DoNotOptimize(summary.parameters);
  }
  state.SetLabel(fitter.name());
  state.counters["ceres_steps"] =
      benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_CeresWindowFit)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

}  // namespace
