// One control step of the learned controller (issue 5's figure: under 1 ms): the value function of eq. (25)
// over N = 5 with the MPCM 3x3 new-maneuver set (prepare: both trajectories of every branch), and policy
// iteration (eqs. 26-27) with NLopt's improvement; the pieces alone beside it.
#include <benchmark/benchmark.h>

#include <string>

#include "acda/control/policy_iteration.hpp"
#include "acda/control/value_function.hpp"
#include "acda/solvers/nlopt/nlopt_policy_optimizer.hpp"

namespace {

using namespace acda;

control::ValueInputs inputs() {
  control::ValueInputs in;
  in.local_state = model::UavState(0.0, 0.0, 0.1);
  in.local_maneuver = {12.0, 0.005};
  in.local_antenna_heading_rad = 0.2;
  in.remote_state = model::UavState(60.0, 25.0, -0.4);
  in.remote_maneuver = {13.0, -0.01};
  in.own_parameters = {13.0, -10.0, 0.3};
  return in;
}

const control::LookAheadValueFunction& value_function() {
  static const control::LookAheadValueFunction value(control::ValueFunctionOptions{}, learning::RssiModel{},
                                                     model::MobilityModel{});
  return value;
}

void BM_Prepare(benchmark::State& state) {
  const control::ValueInputs in = inputs();
  for (auto _ : state)
    benchmark::DoNotOptimize(value_function().prepare(in));
}
BENCHMARK(BM_Prepare);

void BM_Evaluate(benchmark::State& state) {
  const control::PreparedValue v = value_function().prepare(inputs());
  double u = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(v.value(u));
    u = u < 1.0 ? u + 1e-3 : -1.0;
  }
}
BENCHMARK(BM_Evaluate);

void BM_ControlStep(benchmark::State& state, const std::string& algorithm) {
  solvers::nlopt::NloptPolicyOptions options;
  options.algorithm = algorithm;
  solvers::nlopt::NloptPolicyOptimizer optimizer(options);
  const control::ValueInputs in = inputs();
  int evaluations = 0;
  for (auto _ : state) {
    const control::PreparedValue v = value_function().prepare(in);
    const control::PolicyIterationSummary s =
        control::iterate_policy(v.objective(), optimizer, 1.5707963267948966, 0.0, {});
    evaluations = s.evaluations;
    benchmark::DoNotOptimize(s.rate_radps);
  }
  state.counters["evaluations"] = evaluations;
}
BENCHMARK_CAPTURE(BM_ControlStep, LN_BOBYQA, std::string("LN_BOBYQA"));
BENCHMARK_CAPTURE(BM_ControlStep, LD_MMA, std::string("LD_MMA"));
BENCHMARK_CAPTURE(BM_ControlStep, GN_DIRECT_L, std::string("GN_DIRECT_L"));

}  // namespace
