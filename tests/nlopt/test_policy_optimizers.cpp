// Every NLopt algorithm and both baselines on value functions whose maximiser is known in closed form,
// one of them on the motor limit.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>

#include "acda/control/dense_grid_optimizer.hpp"
#include "acda/control/golden_section_optimizer.hpp"
#include "acda/error.hpp"
#include "acda/learning/rssi_model.hpp"
#include "acda/solvers/nlopt/nlopt_policy_optimizer.hpp"

namespace acda::solvers::nlopt {
namespace {

using control::PolicyOptimizer;
using control::ScalarObjective;

constexpr double kRateTolerance = 1e-6;

struct Case {
  const char* name;
  ScalarObjective objective;
  double rate_limit_radps;
  double maximiser_radps;
};

/// One step of eq. (8) with delta = 1 s from an antenna `offset_rad` off its optimum: V(u) = gain(offset -
/// u), maximal at u = offset, or at the motor limit when the offset is beyond it.
Case antenna_step(const char* name, double offset_rad, double rate_limit_radps) {
  const model::AntennaPattern pattern;
  ScalarObjective objective;
  objective.value = [=](double u) { return pattern.gain_dbi(offset_rad - u); };
  objective.value_and_derivative = [=](double u, double& derivative) {
    derivative = -(pattern.gain_max_dbi - pattern.gain_min_dbi) *
                 model::array_factor_derivative(pattern, offset_rad - u);
    return pattern.gain_dbi(offset_rad - u);
  };
  return {name, objective, rate_limit_radps, std::clamp(offset_rad, -rate_limit_radps, rate_limit_radps)};
}

std::vector<Case> cases() {
  ScalarObjective cosine;
  cosine.value = [](double u) { return std::cos(u - 0.7); };
  cosine.value_and_derivative = [](double u, double& derivative) {
    derivative = -std::sin(u - 0.7);
    return std::cos(u - 0.7);
  };
  return {{"cosine", cosine, 1.5707963267948966, 0.7},
          antenna_step("antenna, interior", 0.4, 1.5707963267948966),
          antenna_step("antenna, at the limit", 1.0, 0.5),
          antenna_step("antenna, at the negative limit", -1.2, 0.5)};
}

struct Contender {
  std::unique_ptr<PolicyOptimizer> optimizer;
  double tolerance_radps;  ///< how close its answer must be: its own resolution.
};

std::vector<Contender> contenders() {
  control::PolicyOptimizerOptions common;
  common.rate_tolerance_radps = kRateTolerance;
  std::vector<Contender> all;
  all.push_back({std::make_unique<control::GoldenSectionOptimizer>(common), kRateTolerance});
  all.push_back({std::make_unique<control::DenseGridOptimizer>(common), kRateTolerance});
  // Unrefined: the best of 101 points, within half a spacing of a range of at most pi.
  all.push_back({std::make_unique<control::DenseGridOptimizer>(common, control::DenseGridOptions{101, false}),
                 0.5 * 3.1415926535897931 / 100.0});
  for (const std::string& algorithm : nlopt_algorithm_names()) {
    NloptPolicyOptions options;
    options.common = common;
    options.algorithm = algorithm;
    all.push_back({std::make_unique<NloptPolicyOptimizer>(options), 10.0 * kRateTolerance});
  }
  return all;
}

TEST(PolicyOptimizers, AllFindTheClosedFormMaximiser) {
  for (const Case& problem : cases()) {
    for (const Contender& contender : contenders()) {
      const control::PolicyOptimizationSummary summary =
          contender.optimizer->maximize(problem.objective, problem.rate_limit_radps, 0.0);
      EXPECT_NEAR(summary.rate_radps, problem.maximiser_radps, contender.tolerance_radps)
          << problem.name << ", " << contender.optimizer->name() << "\n"
          << summary;
      EXPECT_NE(summary.termination, control::PolicyTermination::failed)
          << problem.name << ", " << contender.optimizer->name() << "\n"
          << summary;
      EXPECT_LE(summary.evaluations, contender.optimizer->options().max_evaluations);
      EXPECT_LE(std::abs(summary.rate_radps), problem.rate_limit_radps);
      std::printf("%-32s %-26s error %9.2e  %4d evaluations  %8.2f us\n", problem.name,
                  contender.optimizer->name().c_str(), summary.rate_radps - problem.maximiser_radps,
                  summary.evaluations, summary.time_s * 1e6);
    }
  }
}

TEST(PolicyOptimizers, UnknownAlgorithmListsTheAllowedOnes) {
  NloptPolicyOptions options;
  options.algorithm = "GN_CRS2_LM";
  try {
    NloptPolicyOptimizer optimizer(options);
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "algorithm");
    EXPECT_EQ(error.value(), "GN_CRS2_LM");
    for (const std::string& name : nlopt_algorithm_names())
      EXPECT_NE(error.allowed().find(name), std::string::npos) << name;
  }
}

TEST(PolicyOptimizers, GradientAlgorithmsNeedTheDerivative) {
  NloptPolicyOptions options;
  options.algorithm = "LD_MMA";
  NloptPolicyOptimizer optimizer(options);
  EXPECT_TRUE(optimizer.needs_derivative());
  ScalarObjective value_only;
  value_only.value = [](double u) { return -u * u; };
  try {
    optimizer.maximize(value_only, 1.0);
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "objective.value_and_derivative");
  }
  EXPECT_THROW(control::GoldenSectionOptimizer{}.maximize(value_only, 0.0), InvalidArgument);
}

TEST(PolicyOptimizers, ObjectiveExceptionsReachTheCaller) {
  ScalarObjective throwing;
  throwing.value = [](double) -> double { throw std::runtime_error("value function failed"); };
  NloptPolicyOptimizer optimizer;
  EXPECT_THROW(optimizer.maximize(throwing, 1.0), std::runtime_error);
}

TEST(PolicyOptimizers, NonFiniteValuesAreCountedNeverChosen) {
  ScalarObjective holed;
  holed.value = [](double u) { return u < -0.5 ? std::nan("") : -(u - 0.2) * (u - 0.2); };
  for (const Contender& contender : contenders()) {
    if (contender.optimizer->needs_derivative())
      continue;
    const control::PolicyOptimizationSummary summary = contender.optimizer->maximize(holed, 1.0);
    EXPECT_TRUE(std::isfinite(summary.value)) << contender.optimizer->name();
    EXPECT_NEAR(summary.rate_radps, 0.2, contender.tolerance_radps) << contender.optimizer->name();
  }
  const auto grid = control::DenseGridOptimizer{}.maximize(holed, 1.0);
  EXPECT_EQ(grid.non_finite_values, 25);  // the grid points below -0.5
}

TEST(PolicyOptimizers, BudgetIsHonoured) {
  control::PolicyOptimizerOptions tight;
  tight.rate_tolerance_radps = 1e-12;
  tight.max_evaluations = 20;
  const Case problem = cases().front();
  const auto summary =
      control::GoldenSectionOptimizer(tight).maximize(problem.objective, problem.rate_limit_radps);
  EXPECT_EQ(summary.termination, control::PolicyTermination::max_evaluations);
  EXPECT_EQ(summary.evaluations, 20);
  EXPECT_NE(summary.full_report().find("max_evaluations"), std::string::npos);
  EXPECT_THROW(control::DenseGridOptimizer(tight, {21, true}), InvalidArgument);
  tight.max_evaluations = 2;
  EXPECT_THROW(control::GoldenSectionOptimizer{tight}, InvalidArgument);
}

}  // namespace
}  // namespace acda::solvers::nlopt
