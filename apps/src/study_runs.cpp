#include "study_runs.hpp"

#include "acda/error.hpp"
#include "acda/memory.hpp"
#include "acda/sim/parallel.hpp"
#include "config_file.hpp"
#include "processes.hpp"
#include "progress_line.hpp"
#include "seed_option.hpp"
#include "study_serialization.hpp"

namespace acda::app {

void StudyRunOptions::validate() const {
  if (realizations < 1)
    throw InvalidArgument("--realizations", std::to_string(realizations), "must be >= 1");
  require_seed_range("--seed", seed, realizations);
  // What the tables keep of each realisation (metrics, errors, estimates of every row), at most this.
  require_fits_in_memory("--realizations", realizations, 16 * 1024, "the tables' per-realisation values");
  sim::resolve_jobs(jobs, "--jobs");
}

void add_jobs_option(CLI::App& command, int& jobs) {
  command
      .add_option("--jobs", jobs,
                  "Threads for the realisations (0: every core); the tables are the same whatever the jobs")
      ->capture_default_str();
}

void add_study_options(CLI::App& command, StudyRunOptions& options, const std::string& default_out) {
  add_config_option(command, options.config_file);
  add_seed_option(command, options.seed, "Seed of the first realisation (realisation r has seed + r)");
  command.add_option("--realizations", options.realizations, "R, the number of realisations (>= 1)")
      ->capture_default_str();
  add_jobs_option(command, options.jobs);
  command.add_flag("--quiet", options.quiet, "No progress line on standard error");
  options.out_dir = default_out;
  command.add_option("--out", options.out_dir, kOutputDirectoryHelp)->type_name("DIR")->capture_default_str();
}

sim::EstimationStudyResult spread_estimation_study(const sim::Scenario& scenario,
                                                   sim::EstimationStudyOptions study,
                                                   const StudyRunOptions& options, const std::string& label) {
  study.jobs = options.jobs;
  const ProgressLine progress(label, options.quiet || !is_root_process());
  return spread_seed_blocks<sim::EstimationStudyResult>(
      study,
      [&](const sim::EstimationStudyOptions& block) {
        return sim::run_estimation_study(scenario, block, progress);
      },
      [](const sim::EstimationStudyResult& r) { return to_text(r); }, estimation_from_text,
      sim::merge_estimation_results);
}

sim::ExperimentResult spread_experiment(const sim::Scenario& scenario,
                                        const std::vector<sim::ExperimentArm>& arms,
                                        sim::ExperimentOptions experiment, const StudyRunOptions& options,
                                        const std::string& label) {
  experiment.jobs = options.jobs;
  const ProgressLine progress(label, options.quiet || !is_root_process());
  return spread_seed_blocks<sim::ExperimentResult>(
      experiment,
      [&](const sim::ExperimentOptions& block) {
        return sim::run_experiment(scenario, arms, block, progress);
      },
      [](const sim::ExperimentResult& r) { return to_text(r); }, experiment_from_text,
      sim::merge_experiment_results);
}

sim::IntentionStudyResult spread_intention_study(const sim::Scenario& scenario,
                                                 sim::IntentionStudyOptions study,
                                                 const StudyRunOptions& options, const std::string& label) {
  study.jobs = options.jobs;
  const ProgressLine progress(label, options.quiet || !is_root_process());
  return spread_seed_blocks<sim::IntentionStudyResult>(
      study,
      [&](sim::IntentionStudyOptions block) {
        block.traced_realization = 0;
        return sim::run_intention_study(scenario, block, progress);
      },
      [](const sim::IntentionStudyResult& r) { return to_text(r); }, intention_from_text,
      sim::merge_intention_results);
}

ProcessRunner::ProcessRunner(StudyRunOptions options, std::string label_prefix)
    : options_(std::move(options)), label_prefix_(std::move(label_prefix)) {}

StudyRunOptions ProcessRunner::options_for(const std::string& label) const {
  StudyRunOptions options = options_;
  options.quiet = options.quiet || label.empty();
  return options;
}

sim::ExperimentResult ProcessRunner::run_experiment(const sim::Scenario& scenario,
                                                    const std::vector<sim::ExperimentArm>& arms,
                                                    const sim::ExperimentOptions& options,
                                                    const std::string& label) {
  return spread_experiment(scenario, arms, options, options_for(label), label_prefix_ + label);
}

sim::EstimationStudyResult ProcessRunner::run_estimation_study(const sim::Scenario& scenario,
                                                               const sim::EstimationStudyOptions& options,
                                                               const std::string& label) {
  return spread_estimation_study(scenario, options, options_for(label), label_prefix_ + label);
}

sim::IntentionStudyResult ProcessRunner::run_intention_study(const sim::Scenario& scenario,
                                                             const sim::IntentionStudyOptions& options,
                                                             const std::string& label) {
  return spread_intention_study(scenario, options, options_for(label), label_prefix_ + label);
}

bool ProcessRunner::runs_unspread_parts() const {
  return is_root_process();
}

}  // namespace acda::app
