// Policy iteration (eqs. 26-27) converges, and its maximiser equals a dense-grid maximiser of the same value
// function.
#include <gtest/gtest.h>

#include "../support/rejected_field.hpp"
#include "acda/control/dense_grid_optimizer.hpp"
#include "acda/control/golden_section_optimizer.hpp"
#include "acda/control/policy_iteration.hpp"
#include "acda/control/value_function.hpp"
#include "acda/error.hpp"

namespace acda::control {
namespace {

PreparedValue prepared(const LookAheadValueFunction& value, double antenna_heading) {
  ValueInputs in;
  in.local_state = model::UavState(0.0, 0.0, 0.0);
  in.local_maneuver = {12.0, 0.005};
  in.local_antenna_heading_rad = antenna_heading;
  in.remote_state = model::UavState(35.0, -12.0, 0.3);
  in.remote_maneuver = {11.0, 0.01};
  in.own_parameters = {13.0, -10.0, 0.3};
  return value.prepare(in);
}

TEST(PolicyIteration, ConvergesToTheDenseGridMaximiser) {
  const LookAheadValueFunction value(ValueFunctionOptions{}, learning::RssiModel{}, model::MobilityModel{});
  const double limit = 1.5707963267948966;
  for (double heading : {-1.0, 0.0, 0.5, 2.0}) {  // 2.0: the maximiser lies on the motor limit
    const PreparedValue v = prepared(value, heading);
    DenseGridOptimizer grid(PolicyOptimizerOptions{1e-6, 5000}, DenseGridOptions{4001, false});
    const PolicyOptimizationSummary reference = grid.maximize(v.objective(), limit);
    const double spacing = 2.0 * limit / 4000;
    GoldenSectionOptimizer golden;
    DenseGridOptimizer refined;
    for (PolicyOptimizer* optimizer : std::initializer_list<PolicyOptimizer*>{&golden, &refined}) {
      const PolicyIterationSummary summary = iterate_policy(v.objective(), *optimizer, limit, 0.0, {});
      EXPECT_EQ(summary.termination, PolicyIterationTermination::converged) << summary;
      EXPECT_LE(summary.iterations, 2) << summary;
      EXPECT_NEAR(summary.rate_radps, reference.rate_radps, spacing)
          << optimizer->name() << ", heading " << heading;
      EXPECT_GE(summary.value, reference.value - 1e-9);
      EXPECT_GE(summary.value, summary.initial_value);
    }
  }
}

TEST(PolicyIteration, StopsAtTheCapAndSaysSo) {
  // An objective whose maximiser (and maximum) moves at every call: the policy never settles.
  int calls = 0;
  ScalarObjective drifting{[&calls](double u) {
                             const double peak = 1e-3 * ++calls;
                             return peak - (u - peak) * (u - peak);
                           },
                           {}};
  GoldenSectionOptimizer golden;
  PolicyIterationOptions options;
  options.max_iterations = 3;
  options.rate_tolerance_radps = 1e-9;
  const PolicyIterationSummary summary = iterate_policy(drifting, golden, 1.0, 0.0, options);
  EXPECT_EQ(summary.iterations, 3);
  EXPECT_EQ(summary.termination, PolicyIterationTermination::max_iterations);
}

TEST(PolicyIteration, OptionsAreValidatedNamingTheField) {
  PolicyIterationOptions options;
  options.max_iterations = 0;
  EXPECT_EQ(testing_support::rejected_field([&] { options.validate("policy_iteration."); }),
            "policy_iteration.max_iterations");
}

}  // namespace
}  // namespace acda::control
