#pragma once
// The studies behind `acda estimate`, `acda control` and `acda reproduce`: each runs on the config's
// scenario, writes its files into a directory and returns its result, so that `reproduce` runs the same
// code as the single commands.
#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "acda/sim/estimation_study.hpp"
#include "acda/sim/experiment.hpp"
#include "acda/sim/intention_study.hpp"
#include "config_keys.hpp"

namespace acda::app {

/// What every study command takes on its command line.
struct StudyRunOptions {
  std::string config_file;
  std::uint64_t seed = 1;
  int realizations = 10;  ///< the paper's
  int jobs = 0;           ///< threads; 0: every core. The tables do not depend on it.
  bool quiet = false;     ///< no progress line
  std::string out_dir;
  /// Throws acda::InvalidArgument naming the option.
  void validate() const;
};

/// Adds --jobs (threads; 0: every core), as every command that runs many independent repetitions has it.
void add_jobs_option(CLI::App& command, int& jobs);

/// Adds --config, --seed, --realizations, --jobs, --quiet and --out (default `default_out`).
void add_study_options(CLI::App& command, StudyRunOptions& options, const std::string& default_out);

/// The studies spread over the processes of an MPI run (processes.hpp), each process's block on
/// options.jobs threads; the same result on every process, and the same as one process's run. The progress
/// line is rank 0's, labelled `label`.
sim::EstimationStudyResult spread_estimation_study(const sim::Scenario& scenario,
                                                   sim::EstimationStudyOptions study,
                                                   const StudyRunOptions& options, const std::string& label);
sim::ExperimentResult spread_experiment(const sim::Scenario& scenario,
                                        const std::vector<sim::ExperimentArm>& arms,
                                        sim::ExperimentOptions experiment, const StudyRunOptions& options,
                                        const std::string& label);
sim::IntentionStudyResult spread_intention_study(const sim::Scenario& scenario,
                                                 sim::IntentionStudyOptions study,
                                                 const StudyRunOptions& options, const std::string& label);

/// Table I: writes estimates.csv, table1.csv, table1.md into options.out_dir (on rank 0).
sim::EstimationStudyResult run_table1(const Config& config, const StudyRunOptions& options);

/// Table II: writes table2.csv, table2.md, realizations.csv, steps.csv into options.out_dir (on rank 0).
/// `traced_realizations` > 0 also writes traces.csv: steps.csv's rows, with a leading seed column, for that
/// many of the first realisations (at most options.realizations).
sim::ExperimentResult run_table2(const Config& config, const StudyRunOptions& options,
                                 int traced_realizations = 0);

}  // namespace acda::app
