// Expectations over a cached rule (issue 3): the 5x5 MPCM mean of g = v cos(0.3 + v w), v ~ U(10, 15),
// w ~ N(0, 0.01^2) (goal < 0.2 us), per point (glibc cos) and as a batch mapping (vectorised cos of
// batch_math.hpp), each beside the same evaluations in a bare loop (backend overhead goal <= 20%); the
// 3-vector one-step mapping of eq. (18) (goal < 0.5 us); building the 5x5 experiment.
#include <cmath>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "paper_test_function.hpp"

#include "acda/model/paper_mappings.hpp"
#include "acda/uq/batch_math.hpp"
#include "acda/uq/distributions.hpp"
#include "acda/uq/expectation.hpp"
#include "acda/uq/mpcm.hpp"

namespace {

using namespace acda;
using bench::paper_maneuver;
using bench::TestBatchMapping;

struct TestMapping {
  template <class Point>
  double operator()(const Point& x) const {
    return x[0] * std::cos(0.3 + x[0] * x[1]);
  }
};

void BM_Mpcm5x5BareLoop(benchmark::State& state) {
  const uq::WeightedPoints set = uq::MpcmBackend({{5, 5}}).generate(paper_maneuver());
  std::vector<double> speed(25), curvature(25), weight(25);
  for (int j = 0; j < 25; ++j) {
    speed[j] = set.points(0, j);
    curvature[j] = set.points(1, j);
    weight[j] = set.weights[j];
  }
  for (auto _ : state) {
    double sum = 0.0;
    for (int j = 0; j < 25; ++j)
      sum += weight[j] * speed[j] * std::cos(0.3 + speed[j] * curvature[j]);
    benchmark::DoNotOptimize(sum);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Mpcm5x5BareLoop);

void BM_Mpcm5x5Expectation(benchmark::State& state) {
  const uq::WeightedPoints set = uq::MpcmBackend({{5, 5}}).generate(paper_maneuver());
  for (auto _ : state) {
    const auto estimate = uq::expectation(TestMapping{}, set);
    benchmark::DoNotOptimize(estimate.mean);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Mpcm5x5Expectation);

void BM_Mpcm5x5BatchBareLoop(benchmark::State& state) {
  const uq::WeightedPoints set = uq::MpcmBackend({{5, 5}}).generate(paper_maneuver());
  Eigen::ArrayXd speed = set.points.row(0).transpose(), curvature = set.points.row(1).transpose();
  const Eigen::VectorXd weight = set.weights;
  Eigen::ArrayXd value(25);
  for (auto _ : state) {
    value = 0.3 + speed * curvature;
    uq::batch_cos(value.data(), value.data(), value.size());
    value *= speed;
    benchmark::DoNotOptimize(value.matrix().dot(weight));
    benchmark::ClobberMemory();
  }
  state.SetLabel(uq::to_string(uq::batch_math_kernel()));
}
BENCHMARK(BM_Mpcm5x5BatchBareLoop);

void BM_Mpcm5x5BatchExpectation(benchmark::State& state) {
  const uq::WeightedPoints set = uq::MpcmBackend({{5, 5}}).generate(paper_maneuver());
  for (auto _ : state) {
    const auto estimate = uq::expectation(TestBatchMapping{}, set);
    benchmark::DoNotOptimize(estimate.mean);
    benchmark::ClobberMemory();
  }
  state.SetLabel(uq::to_string(uq::batch_math_kernel()));
}
BENCHMARK(BM_Mpcm5x5BatchExpectation);

void BM_Mpcm5x5OneStepMapping(benchmark::State& state) {
  const uq::WeightedPoints set = uq::MpcmBackend({{5, 5}}).generate(paper_maneuver());
  const model::OneStepPrediction mapping{model::UavState(40.0, 0.0, 0.5), 1.0};
  for (auto _ : state) {
    const auto estimate = uq::expectation(mapping, set);
    benchmark::DoNotOptimize(estimate.mean.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Mpcm5x5OneStepMapping);

void BM_Mpcm5x5BuildExperiment(benchmark::State& state) {
  const uq::JointDistribution joint = paper_maneuver();
  const uq::MpcmBackend backend({{5, 5}});
  for (auto _ : state)
    benchmark::DoNotOptimize(backend.generate(joint).weights.data());
}
BENCHMARK(BM_Mpcm5x5BuildExperiment);

}  // namespace
