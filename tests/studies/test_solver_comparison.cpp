// The solver comparison's optimiser rows: a wrong answer is counted as wrong, apart from the optimiser's own
// failures; on the comparison's 20 value functions the gradient-based NLopt algorithms end in a local
// maximum of one of them (the value function has several: the beam's sidelobes), the global methods do not.
#include "acda/studies/solver_comparison.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../support/rejected_field.hpp"
#include "acda/control/optimizer_registry.hpp"
#include "acda/error.hpp"

namespace acda::studies {
namespace {

TEST(SolverComparison, AWrongAnswerIsCountedApartFromTheOptimizersFailures) {
  const std::size_t names = control::optimizer_registry().names().size();
  SolverComparisonRuns runs;
  runs.optimizers.assign(names, std::vector<OptimizerCall>(3));
  runs.optimizers[0][1].wrong_answer = true;
  runs.optimizers[0][2].failed = true;
  const std::vector<OptimizerRow> rows = optimizer_rows(runs);
  ASSERT_EQ(rows.size(), names);
  EXPECT_EQ(rows[0].calls, 3);
  EXPECT_EQ(rows[0].wrong_answers, 1);
  EXPECT_EQ(rows[0].failures, 1);
  EXPECT_EQ(rows[1].wrong_answers, 0);
}

TEST(SolverComparison, GradientMethodsFromTheSameStartEndInTheSameLocalMaximum) {
  SolverComparisonSettings settings;
  settings.samples = 8;  // the fitters' part is not looked at here
  const SolverComparisonRuns runs = run_solver_comparison(sim::Scenario{}, settings, 0, settings.repetitions);
  const std::vector<OptimizerRow> rows = optimizer_rows(runs);
  int gradient_methods = 0;
  for (std::size_t o = 0; o < rows.size(); ++o) {
    const OptimizerRow& row = rows[o];
    EXPECT_EQ(row.failures, 0) << row.optimizer;
    if (row.optimizer.rfind("LD_", 0) == 0) {
      ++gradient_methods;
      // Value function 18 has its global maximum at +0.63 rad/s and falls from the start 0 towards a local
      // one at -1.55: every gradient method follows the slope there.
      EXPECT_EQ(row.wrong_answers, 1) << row.optimizer;
      EXPECT_TRUE(runs.optimizers[o][18].wrong_answer) << row.optimizer;
    } else if (row.optimizer == "golden_section" || row.optimizer == "dense_grid" ||
               row.optimizer.rfind("GN_", 0) == 0) {
      EXPECT_EQ(row.wrong_answers, 0) << row.optimizer;
    }
  }
  // The profile ends, for each optimiser, at the fraction of value functions it solved.
  const PerformanceProfile profile = optimizer_profile(runs);
  ASSERT_EQ(profile.fraction.size(), rows.size());
  for (std::size_t o = 0; o < rows.size(); ++o)
    EXPECT_DOUBLE_EQ(
        profile.fraction[o].back(),
        static_cast<double>(rows[o].calls - rows[o].failures - rows[o].wrong_answers) / rows[o].calls)
        << rows[o].optimizer;
  if (gradient_methods == 0)
    GTEST_SKIP() << "built without NLopt: no gradient-based optimiser";
}

TEST(SolverComparison, AToleranceOutsideZeroToOneIsRefusedByName) {
  SolverComparisonSettings settings;
  for (double bad : {0.0, 1.0, -1e-3}) {
    settings.value_tolerance = bad;
    EXPECT_EQ(testing_support::rejected_field([&] { settings.validate(); }),
              "solver_comparison.value_tolerance");
    EXPECT_EQ(testing_support::rejected_field([&] { settings.validate("--"); }), "--value-tolerance");
  }
}

}  // namespace
}  // namespace acda::studies
