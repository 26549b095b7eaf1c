// The solver comparison: a wrong answer is counted as wrong, apart from the optimiser's own failures; the
// reference maximum of a constructed value function with a known optimum, where a derivative-free and a
// gradient method both succeed; on the comparison's value functions the gradient-based NLopt algorithms end
// in a local maximum of one of them (the value function has several: the beam's sidelobes), the global
// methods do not; the fitters' runs are judged against their window's least-squares minimum (noise-free data
// that identify: solved, the truth recovered; a steady aim: ambiguous and not identified); the profiles end
// at the fraction solved; bad settings are refused by name.
#include "acda/studies/solver_comparison.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "../support/rejected_field.hpp"
#include "acda/control/optimizer_registry.hpp"
#include "acda/error.hpp"
#include "acda/learning/fitter_registry.hpp"

namespace acda::studies {
namespace {

bool has_optimizer(const std::string& name) {
  const std::vector<std::string> names = control::optimizer_registry().names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST(SolverComparison, AWrongAnswerIsCountedApartFromTheOptimizersFailures) {
  const std::size_t names = control::optimizer_registry().names().size();
  SolverComparisonRuns runs;
  runs.problem_sets = {"one set"};
  runs.starts = 1;
  runs.optimizers.assign(names, std::vector<OptimizerCall>(3));
  runs.optimizers[0][1].wrong_answer = true;
  runs.optimizers[0][2].failed = true;
  const std::vector<OptimizerRow> rows = optimizer_rows(runs);
  ASSERT_EQ(rows.size(), names);
  EXPECT_EQ(rows[0].calls, 3);
  EXPECT_EQ(rows[0].wrong_answers, 1);
  EXPECT_EQ(rows[0].failures, 1);
  EXPECT_EQ(rows[1].wrong_answers, 0);
  EXPECT_EQ(optimizer_rows_by_set(runs)[0].problems, "one set");
}

// V(u) = -(u^2 - 1)^2 + 0.1 u on [-1.5, 1.5]: local maxima near -1 and +1, the global one where
// 4 u (u^2 - 1) = 0.1 near +1 (found here by Newton's method on that closed form).
control::ScalarObjective double_well() {
  return {[](double u) { return -(u * u - 1.0) * (u * u - 1.0) + 0.1 * u; },
          [](double u, double& d) {
            d = -4.0 * u * (u * u - 1.0) + 0.1;
            return -(u * u - 1.0) * (u * u - 1.0) + 0.1 * u;
          }};
}

double double_well_maximiser() {
  double u = 1.0;
  for (int i = 0; i < 50; ++i)
    u -= (4.0 * u * (u * u - 1.0) - 0.1) / (12.0 * u * u - 4.0);
  return u;
}

TEST(SolverComparison, TheReferenceOfAKnownOptimumIsFoundCheckedAndReachedByLocalAndGradientMethods) {
  const control::ScalarObjective objective = double_well();
  ReferenceOptions options;
  options.check_optimizer = has_optimizer("GN_DIRECT_L") ? "GN_DIRECT_L" : "";
  const PolicyReference reference = verified_reference(objective, 1.5, options);
  const double truth = double_well_maximiser();
  EXPECT_NEAR(reference.rate_radps, truth, 1e-7);
  EXPECT_NEAR(reference.grid_rate_radps, truth, 1e-7);
  EXPECT_EQ(reference.local_maxima, 2);
  if (options.check_optimizer.empty())
    GTEST_SKIP() << "built without NLopt: no global check, no gradient method";
  EXPECT_TRUE(reference.verified);
  EXPECT_NEAR(reference.check_rate_radps, truth, 1e-6);
  // From a start in the global maximum's basin, a derivative-free and a gradient method both succeed.
  for (const char* name : {"LN_BOBYQA", "LD_LBFGS"}) {
    const auto optimizer = control::make_optimizer(name, {1e-9, 500});
    const control::PolicyOptimizationSummary s = optimizer->maximize(objective, 1.5, 0.5);
    EXPECT_NEAR(s.rate_radps, truth, 1e-5) << name;
    EXPECT_LE(reference.value - s.value, 1e-6 * std::abs(reference.value)) << name;
  }
  // From the other basin, the gradient method ends in the local maximum: a wrong answer.
  const auto gradient = control::make_optimizer("LD_LBFGS", {1e-9, 500});
  EXPECT_LT(gradient->maximize(objective, 1.5, -0.8).rate_radps, 0.0);
}

TEST(SolverComparison, BadReferenceOptionsAreRefusedByName) {
  const control::ScalarObjective objective = double_well();
  EXPECT_EQ(testing_support::rejected_field([&] { verified_reference(objective, 1.0, {.grid_points = 2}); }),
            "grid_points");
  EXPECT_EQ(testing_support::rejected_field(
                [&] { verified_reference(objective, 1.0, {.check_optimizer = "no-such-optimizer"}); }),
            "check_optimizer");
  EXPECT_EQ(testing_support::rejected_field([&] { verified_reference(objective, 1.0, {.tolerance = 0.0}); }),
            "tolerance");
}

SolverComparisonSettings small_settings() {
  SolverComparisonSettings settings;
  settings.samples = 8;  // the fitters' part is not looked at by the optimisers' tests
  settings.look_ahead_steps = {5};
  settings.backends = {"mpcm"};
  settings.start_fractions = {0.0};
  return settings;
}

TEST(SolverComparison, GradientMethodsFromTheSameStartEndInTheSameLocalMaximum) {
  const SolverComparisonSettings settings = small_settings();
  const SolverComparisonRuns runs = run_solver_comparison(sim::Scenario{}, settings, 0, settings.repetitions);
  ASSERT_EQ(runs.problem_sets,
            (std::vector<std::string>{"random geometry; N = 5; mpcm", "study flight; N = 5; mpcm"}));
  for (const PolicyReference& reference : runs.references[0])
    EXPECT_TRUE(reference.verified || settings.reference_check.empty() || !has_optimizer("GN_DIRECT_L"));
  const std::vector<OptimizerRow> rows = optimizer_rows(runs);
  int gradient_methods = 0;
  for (std::size_t o = 0; o < rows.size(); ++o) {
    const OptimizerRow& row = rows[o];
    EXPECT_EQ(row.failures, 0) << row.optimizer;
    if (row.optimizer.rfind("LD_", 0) == 0) {
      ++gradient_methods;
      // Value function 18 has its global maximum at +0.63 rad/s and falls from the start 0 towards a local
      // one at -1.55: every gradient method follows the slope there.
      EXPECT_EQ(optimizer_rows_by_set(runs)[o].wrong_answers, 1) << row.optimizer;
      EXPECT_TRUE(runs.optimizers[runs.optimizer_call_index(o, 0, 0)][18].wrong_answer) << row.optimizer;
    } else if (row.optimizer == "golden_section" || row.optimizer == "dense_grid" ||
               row.optimizer.rfind("GN_", 0) == 0) {
      EXPECT_EQ(row.wrong_answers, 0) << row.optimizer;
    }
  }
  EXPECT_GT(runs.references[0][18].local_maxima, 1);
  // The profiles end, for each optimiser, at the fraction of calls that solved their problem.
  const PerformanceProfile profile = optimizer_profile(runs);
  const DataProfile data = optimizer_data_profile(runs);
  ASSERT_EQ(profile.fraction.size(), rows.size());
  ASSERT_EQ(data.fraction.size(), rows.size());
  for (std::size_t o = 0; o < rows.size(); ++o) {
    const double solved =
        static_cast<double>(rows[o].calls - rows[o].failures - rows[o].wrong_answers) / rows[o].calls;
    EXPECT_DOUBLE_EQ(profile.fraction[o].back(), solved) << rows[o].optimizer;
    EXPECT_DOUBLE_EQ(data.fraction[o].back(), solved) << rows[o].optimizer;
  }
  if (gradient_methods == 0)
    GTEST_SKIP() << "built without NLopt: no gradient-based optimiser";
}

TEST(SolverComparison, FittersAreJudgedAgainstTheirWindowsLeastSquaresMinimum) {
  SolverComparisonSettings settings = small_settings();
  settings.samples = 30;
  const SolverComparisonRuns runs = run_solver_comparison(sim::Scenario{}, settings, 0, 3);
  const std::vector<FitterRow> rows = fitter_rows(runs, settings.samples);
  const std::vector<std::string> fitters = learning::fitter_registry().names();
  ASSERT_EQ(rows.size(), data_settings().size() * fitters.size());
  for (const FitterRow& row : rows) {
    EXPECT_EQ(row.runs, 3);
    if (row.data == "noise 0 dB") {
      // Noise-free data that identify: the minimum is the truth, and plain least squares reach it.
      EXPECT_LT(row.estimator_error.gain_min_dbi, 1e-4) << row.fitter;
      EXPECT_LT(row.estimator_error.shift_rad, 1e-6) << row.fitter;
      EXPECT_GT(row.median_reciprocal_condition, 1e-9) << row.fitter;
      if (row.fitter == "ceres") {
        EXPECT_EQ(row.solved, 3);
      }
    }
    if (row.data == "noise 2 dB; steady at the line of sight") {
      EXPECT_EQ(row.ambiguous, 3) << row.fitter;  // any shift fits: the gains absorb it
      EXPECT_LT(row.median_reciprocal_condition, 1e-12) << row.fitter;
    }
  }
  const PerformanceProfile profile = fitter_profile(runs);
  const DataProfile data = fitter_data_profile(runs);
  for (std::size_t f = 0; f < fitters.size(); ++f) {
    int solved = 0, problems = 0;
    for (std::size_t i = f; i < rows.size(); i += fitters.size()) {
      solved += rows[i].solved;
      problems += rows[i].runs;
    }
    EXPECT_DOUBLE_EQ(profile.fraction[f].back(), static_cast<double>(solved) / problems) << fitters[f];
    if (!data.budget.empty()) {
      EXPECT_DOUBLE_EQ(data.fraction[f].back(), static_cast<double>(solved) / problems) << fitters[f];
    }
  }
}

TEST(SolverComparison, BadSettingsAreRefusedByName) {
  SolverComparisonSettings settings;
  for (double bad : {0.0, 1.0, -1e-3}) {
    settings.value_tolerance = bad;
    EXPECT_EQ(testing_support::rejected_field([&] { settings.validate(); }),
              "solver_comparison.value_tolerance");
    EXPECT_EQ(testing_support::rejected_field([&] { settings.validate("--"); }), "--value-tolerance");
  }
  const auto refused = [](auto change) {
    SolverComparisonSettings s;
    change(s);
    return testing_support::rejected_field([&] { s.validate("--"); });
  };
  EXPECT_EQ(refused([](auto& s) { s.fit_tolerance_db = 0.0; }), "--fit-tolerance-db");
  EXPECT_EQ(refused([](auto& s) { s.look_ahead_steps = {5, 0}; }), "--look-ahead-steps");
  EXPECT_EQ(refused([](auto& s) { s.look_ahead_steps.clear(); }), "--look-ahead-steps");
  EXPECT_EQ(refused([](auto& s) { s.backends = {"mpcm", "no-such-backend"}; }), "--backends");
  EXPECT_EQ(refused([](auto& s) { s.start_fractions = {1.5}; }), "--start-fractions");
  EXPECT_EQ(refused([](auto& s) { s.start_fractions = {std::nan("")}; }), "--start-fractions");
  EXPECT_EQ(refused([](auto& s) { s.reference_check = "no-such-optimizer"; }), "--reference-check");
}

}  // namespace
}  // namespace acda::studies
