#pragma once
// The per-realisation data of the studies (and the per-repetition runs of compare-solvers) as text, for
// gathering the blocks of an MPI run: exact (doubles by their bits, so NaN and Inf survive and the merged
// tables equal a one-process run's bit for bit), and without the traces (each rank merges its own block from
// the object itself, so rank 0, which writes the files, keeps the first block's trace).
#include <string>

#include "acda/sim/estimation_study.hpp"
#include "acda/sim/experiment.hpp"
#include "acda/sim/intention_study.hpp"
#include "acda/studies/solver_comparison.hpp"

namespace acda::app {

std::string to_text(const sim::EstimationStudyResult& result);
sim::EstimationStudyResult estimation_from_text(const std::string& text);

std::string to_text(const sim::ExperimentResult& result);
sim::ExperimentResult experiment_from_text(const std::string& text);

std::string to_text(const sim::IntentionStudyResult& result);
sim::IntentionStudyResult intention_from_text(const std::string& text);

std::string to_text(const studies::SolverComparisonRuns& runs);
studies::SolverComparisonRuns solver_comparison_from_text(const std::string& text);

}  // namespace acda::app
