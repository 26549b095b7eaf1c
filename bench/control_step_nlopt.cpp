// One control step of the learned controller (issue 5's figure: under 1 ms): the value function of eq. (25)
// over N = 5 with the MPCM 3x3 new-maneuver set (prepare: both trajectories of every branch), and policy
// iteration (eqs. 26-27) with NLopt's improvement; the pieces alone beside it. Each with the window policy
// of eq. (25) as written (held) and the rollout that acda's config uses by default (track).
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

const control::LookAheadValueFunction& value_function(control::WindowPolicy policy) {
  const auto make = [](control::WindowPolicy p) {
    control::ValueFunctionOptions options;
    options.window_policy = p;
    return control::LookAheadValueFunction(options, learning::RssiModel{}, model::MobilityModel{});
  };
  static const control::LookAheadValueFunction held = make(control::WindowPolicy::kHeld),
                                               track = make(control::WindowPolicy::kTrackOptimum);
  return policy == control::WindowPolicy::kHeld ? held : track;
}

void BM_Prepare(benchmark::State& state, control::WindowPolicy policy) {
  const control::ValueInputs in = inputs();
  for (auto _ : state)
    benchmark::DoNotOptimize(value_function(policy).prepare(in));
}
BENCHMARK_CAPTURE(BM_Prepare, held, control::WindowPolicy::kHeld);
BENCHMARK_CAPTURE(BM_Prepare, track, control::WindowPolicy::kTrackOptimum);

void BM_Evaluate(benchmark::State& state, control::WindowPolicy policy) {
  const control::PreparedValue v = value_function(policy).prepare(inputs());
  double u = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(v.value(u));
    u = u < 1.0 ? u + 1e-3 : -1.0;
  }
}
BENCHMARK_CAPTURE(BM_Evaluate, held, control::WindowPolicy::kHeld);
BENCHMARK_CAPTURE(BM_Evaluate, track, control::WindowPolicy::kTrackOptimum);

void BM_ControlStep(benchmark::State& state, const std::string& algorithm, control::WindowPolicy policy) {
  solvers::nlopt::NloptPolicyOptions options;
  options.algorithm = algorithm;
  solvers::nlopt::NloptPolicyOptimizer optimizer(options);
  const control::ValueInputs in = inputs();
  int evaluations = 0;
  for (auto _ : state) {
    const control::PreparedValue v = value_function(policy).prepare(in);
    const control::PolicyIterationSummary s =
        control::iterate_policy(v.objective(), optimizer, 1.5707963267948966, 0.0, {});
    evaluations = s.evaluations;
    benchmark::DoNotOptimize(s.rate_radps);
  }
  state.counters["evaluations"] = evaluations;
}
BENCHMARK_CAPTURE(BM_ControlStep, LN_BOBYQA_held, std::string("LN_BOBYQA"), control::WindowPolicy::kHeld);
BENCHMARK_CAPTURE(BM_ControlStep, LN_BOBYQA_track, std::string("LN_BOBYQA"),
                  control::WindowPolicy::kTrackOptimum);
BENCHMARK_CAPTURE(BM_ControlStep, LD_MMA_held, std::string("LD_MMA"), control::WindowPolicy::kHeld);
BENCHMARK_CAPTURE(BM_ControlStep, LD_MMA_track, std::string("LD_MMA"), control::WindowPolicy::kTrackOptimum);
BENCHMARK_CAPTURE(BM_ControlStep, GN_DIRECT_L_track, std::string("GN_DIRECT_L"),
                  control::WindowPolicy::kTrackOptimum);

}  // namespace
