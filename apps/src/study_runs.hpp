#pragma once
// The studies behind `acda estimate`, `acda control` and `acda reproduce`: their command-line options, the
// studies spread over the processes of the run, and the files of Tables I and II, which `reproduce` writes
// as the single commands do.
#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "acda/sim/estimation_study.hpp"
#include "acda/sim/experiment.hpp"
#include "acda/sim/intention_study.hpp"
#include "acda/studies/study_runner.hpp"
#include "config_keys.hpp"
#include "output_directory.hpp"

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

/// The studies of a library protocol (studies::run_reproduce) spread over the processes: the spread_*
/// above with `options`' jobs, each progress line labelled `label_prefix` + the study's label (none for an
/// empty label, or when options.quiet). Only rank 0 runs the unspread parts.
class ProcessRunner final : public studies::StudyRunner {
 public:
  ProcessRunner(StudyRunOptions options, std::string label_prefix);
  sim::ExperimentResult run_experiment(const sim::Scenario& scenario,
                                       const std::vector<sim::ExperimentArm>& arms,
                                       const sim::ExperimentOptions& options,
                                       const std::string& label) override;
  sim::EstimationStudyResult run_estimation_study(const sim::Scenario& scenario,
                                                  const sim::EstimationStudyOptions& options,
                                                  const std::string& label) override;
  sim::IntentionStudyResult run_intention_study(const sim::Scenario& scenario,
                                                const sim::IntentionStudyOptions& options,
                                                const std::string& label) override;
  bool runs_unspread_parts() const override;

 private:
  StudyRunOptions options_for(const std::string& label) const;
  StudyRunOptions options_;
  std::string label_prefix_;
};

/// Table I's files: estimates.csv, table1.csv, table1.md into `out`.
void write_table1_files(const OutputDirectory& out, const sim::EstimationStudyResult& result);

/// Table II's files: table2.csv, table2.md, realizations.csv and steps.csv (the first seed's run of every
/// arm of `config`'s Table II again, step by step) into `out`. `traced_realizations` > 0 also
/// writes traces.csv: steps.csv's rows, with a leading seed column, for that many of the first
/// realisations (at most options.realizations).
void write_table2_files(const OutputDirectory& out, const Config& config, const StudyRunOptions& options,
                        const sim::ExperimentResult& result, int traced_realizations = 0);

}  // namespace acda::app
