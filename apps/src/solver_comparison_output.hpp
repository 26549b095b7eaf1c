#pragma once
// The files of `acda compare-solvers` from the solver comparison's runs (studies/solver_comparison.hpp):
// the tables as CSV, the profiles as one CSV, the references, and the Markdown report.
#include <string>
#include <vector>

#include "acda/studies/solver_comparison.hpp"

namespace acda::app {

/// fitter,data,... a row per fitter and data setting.
std::string fitters_csv(const std::vector<studies::FitterRow>& rows);
/// optimizer,calls,... a row per optimiser (over every problem set); `by_set`: problems,optimizer,... a row
/// per problem set and optimiser.
std::string optimizers_csv(const std::vector<studies::OptimizerRow>& rows, bool by_set);
/// problem_set,problem,rate_radps,value,...: each problem's reference maximum and its check.
std::string references_csv(const studies::SolverComparisonRuns& runs);
/// solvers,profile,solver,x,fraction: the performance (x = tau) and data (x = budget in simplex gradients)
/// profiles of the optimisers and of the fitters, a row per solver per breakpoint.
std::string profiles_csv(const studies::SolverComparisonRuns& runs);
/// compare_solvers.md; `figures`: the figure files written (links), may be empty.
std::string solver_comparison_markdown(const studies::SolverComparisonRuns& runs,
                                       const studies::SolverComparisonSettings& settings,
                                       const std::vector<std::string>& figures);

}  // namespace acda::app
