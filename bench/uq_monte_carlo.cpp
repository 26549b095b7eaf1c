// Monte Carlo, 10^3 samples of (v, w), v ~ U(10, 15), w ~ N(0, 0.01^2): generate + evaluate + sum of
// g = v cos(0.3 + v w) (goal < 10 us; OpenTURNS C++ 30 us, numpy 25 us), beside the same draws and sum
// in a bare loop, which is the backend's overhead baseline.
#include <cmath>
#include <memory>
#include <random>

#include <benchmark/benchmark.h>

#include "acda/random.hpp"
#include "acda/uq/distributions.hpp"
#include "acda/uq/expectation.hpp"
#include "acda/uq/monte_carlo.hpp"

namespace {

using namespace acda;

void BM_MonteCarlo1000(benchmark::State& state) {
  const uq::JointDistribution joint(
      {std::make_shared<uq::Uniform>(10.0, 15.0), std::make_shared<uq::Normal>(0.0, 0.01)});
  const uq::MonteCarloBackend backend({1000, 1});
  Rng rng = make_stream(1, 0);
  for (auto _ : state) {
    const auto estimate = uq::expectation([](const auto& x) { return x[0] * std::cos(0.3 + x[0] * x[1]); },
                                          backend.draw(joint, rng));
    benchmark::DoNotOptimize(estimate.mean);
  }
}
BENCHMARK(BM_MonteCarlo1000);

void BM_MonteCarlo1000BareLoop(benchmark::State& state) {
  Rng rng = make_stream(1, 0);
  std::normal_distribution<double> curvature(0.0, 0.01);
  for (auto _ : state) {
    double sum = 0.0;
    for (int j = 0; j < 1000; ++j) {
      const double v = 10.0 + 5.0 * uq::open_unit_uniform(rng);
      sum += v * std::cos(0.3 + v * curvature(rng));
    }
    benchmark::DoNotOptimize(sum / 1000.0);
  }
}
BENCHMARK(BM_MonteCarlo1000BareLoop);

}  // namespace
