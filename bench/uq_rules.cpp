// Building Gauss rules (issue 3): a 5-point rule of a classical family (goal < 5 us), and rules of a pdf
// given only as a function, N(0, 1e-3^2) on [-1, 1] (goal: 32 points < 1 ms; OpenTURNS' adaptive
// Stieltjes: 0.4-0.9 ms for 5 points, 1.1 s for 32, 255 unfinished in 11 minutes).
#include <cmath>

#include <benchmark/benchmark.h>

#include "acda/uq/distributions.hpp"
#include "acda/uq/gauss_rule.hpp"
#include "acda/uq/stieltjes.hpp"

namespace {

using namespace acda;

void BM_ClassicalRule(benchmark::State& state) {
  const uq::Uniform speed(10.0, 15.0);
  const int points = static_cast<int>(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(uq::gauss_rule(speed, points).nodes.data());
}
BENCHMARK(BM_ClassicalRule)->Arg(5)->Arg(32);

void BM_PdfGivenAsFunctionRule(benchmark::State& state) {
  const int points = static_cast<int>(state.range(0));
  auto pdf = [](double x) { return std::exp(-0.5 * x * x / 1e-6); };
  uq::StieltjesSummary summary;
  for (auto _ : state) {
    const uq::GaussRule rule =
        uq::golub_welsch(uq::discretised_stieltjes(pdf, -1.0, 1.0, points, {}, &summary));
    benchmark::DoNotOptimize(rule.nodes.data());
  }
  state.counters["nodes"] = double(summary.discretisation_nodes);
  state.counters["converged"] = summary.converged;
}
BENCHMARK(BM_PdfGivenAsFunctionRule)->Arg(5)->Arg(32)->Arg(255)->Unit(benchmark::kMicrosecond);

}  // namespace
