// Monte Carlo, 10^3 samples of (v, w), v ~ U(10, 15), w ~ N(0, 0.01^2): generate + evaluate + sum of
// g = v cos(0.3 + v w) (goal < 10 us; OpenTURNS C++ 30 us, numpy 25 us), per point (glibc cos) and as a
// batch mapping (vectorised cos, batch_math.hpp), each beside the same draws and sum in a bare loop, which
// is the backend's overhead baseline; and the draws alone.
#include <cmath>
#include <memory>

#include <boost/random/normal_distribution.hpp>

#include <benchmark/benchmark.h>

#include "paper_test_function.hpp"

#include "acda/random.hpp"
#include "acda/uq/batch_math.hpp"
#include "acda/uq/distributions.hpp"
#include "acda/uq/expectation.hpp"
#include "acda/uq/monte_carlo.hpp"

namespace {

using namespace acda;
using bench::paper_maneuver;
using bench::TestBatchMapping;

void BM_MonteCarlo1000(benchmark::State& state) {
  const uq::JointDistribution joint = paper_maneuver();
  const uq::MonteCarloBackend backend({1000, 1});
  Rng rng = make_stream(1, 0);
  for (auto _ : state) {
    const auto estimate = uq::expectation([](const auto& x) { return x[0] * std::cos(0.3 + x[0] * x[1]); },
                                          backend.draw(joint, rng));
    benchmark::DoNotOptimize(estimate.mean);
  }
}
BENCHMARK(BM_MonteCarlo1000);

/// The same draws (Boost's ziggurat normal, as the backend; std::normal_distribution would be another
/// algorithm, not the backend's overhead) and evaluations, point by point in a bare loop.
void BM_MonteCarlo1000BareLoop(benchmark::State& state) {
  Rng rng = make_stream(1, 0);
  boost::random::normal_distribution<double> curvature(0.0, 0.01);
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

void BM_MonteCarlo1000Batch(benchmark::State& state) {
  const uq::JointDistribution joint = paper_maneuver();
  const uq::MonteCarloBackend backend({1000, 1});
  Rng rng = make_stream(1, 0);
  for (auto _ : state) {
    const auto estimate = uq::expectation(TestBatchMapping{}, backend.draw(joint, rng));
    benchmark::DoNotOptimize(estimate.mean);
  }
  state.SetLabel(uq::to_string(uq::batch_math_kernel()));
}
BENCHMARK(BM_MonteCarlo1000Batch);

/// The same draws (Boost's ziggurat normal, as the backend) and evaluations in bare arrays.
void BM_MonteCarlo1000BatchBareLoop(benchmark::State& state) {
  Rng rng = make_stream(1, 0);
  boost::random::normal_distribution<double> curvature(0.0, 0.01);
  Eigen::ArrayXd v(1000), w(1000), y(1000);
  for (auto _ : state) {
    for (int j = 0; j < 1000; ++j)
      v[j] = 10.0 + 5.0 * uq::open_unit_uniform(rng);
    for (int j = 0; j < 1000; ++j)
      w[j] = curvature(rng);
    y = 0.3 + v * w;
    uq::batch_cos(y.data(), y.data(), y.size());
    benchmark::DoNotOptimize((v * y).sum() / 1000.0);
  }
  state.SetLabel(uq::to_string(uq::batch_math_kernel()));
}
BENCHMARK(BM_MonteCarlo1000BatchBareLoop);

void BM_MonteCarlo1000DrawsOnly(benchmark::State& state) {
  const uq::JointDistribution joint = paper_maneuver();
  const uq::MonteCarloBackend backend({1000, 1});
  Rng rng = make_stream(1, 0);
  for (auto _ : state)
    benchmark::DoNotOptimize(backend.draw(joint, rng).points.data());
}
BENCHMARK(BM_MonteCarlo1000DrawsOnly);

}  // namespace
