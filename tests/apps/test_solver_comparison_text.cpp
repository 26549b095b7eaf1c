// The solver comparison's runs as the MPI ranks send them (study_serialization.hpp): read back, every number
// is the same bit for bit, so a run spread over ranks writes the tables a single process writes.
#include <gtest/gtest.h>

#include "acda/studies/solver_comparison.hpp"
#include "study_serialization.hpp"

namespace acda::app {
namespace {

TEST(SolverComparisonText, RunsReadBackAsWritten) {
  studies::SolverComparisonSettings settings;
  settings.samples = 8;
  settings.look_ahead_steps = {1};
  settings.backends = {"mpcm"};
  settings.start_fractions = {0.0, 0.5};
  const studies::SolverComparisonRuns runs = studies::run_solver_comparison(sim::Scenario{}, settings, 0, 2);
  const std::string text = to_text(runs);
  const studies::SolverComparisonRuns back = solver_comparison_from_text(text);
  EXPECT_EQ(to_text(back), text);
  EXPECT_EQ(back.problem_sets, runs.problem_sets);
  EXPECT_EQ(back.starts, 2);
  ASSERT_EQ(back.references.size(), runs.references.size());
  EXPECT_EQ(back.references[1][1].check_value, runs.references[1][1].check_value);
  EXPECT_EQ(back.fitters[3][1].estimator_error.gain_min_dbi, runs.fitters[3][1].estimator_error.gain_min_dbi);
  EXPECT_EQ(back.fitters[3][1].solved, runs.fitters[3][1].solved);
  // Two blocks merged are the runs of both, in order; blocks of other problem sets are refused.
  const studies::SolverComparisonRuns merged = studies::merge_solver_comparison_runs({runs, back});
  EXPECT_EQ(merged.references[0].size(), 4u);
  studies::SolverComparisonRuns other = runs;
  other.problem_sets[0] = "another set";
  EXPECT_THROW(studies::merge_solver_comparison_runs({runs, other}), std::invalid_argument);
}

}  // namespace
}  // namespace acda::app
