#include "study_runs.hpp"

#include "acda/error.hpp"
#include "acda/sim/parallel.hpp"
#include "config_file.hpp"

namespace acda::app {

void StudyRunOptions::validate() const {
  if (realizations < 1)
    throw InvalidArgument("--realizations", std::to_string(realizations), "must be >= 1");
  sim::resolve_jobs(jobs, "--jobs");
}

void add_study_options(CLI::App& command, StudyRunOptions& options, const std::string& default_out) {
  add_config_option(command, options.config_file);
  command.add_option("--seed", options.seed, "Seed of the first realisation (realisation r has seed + r)")
      ->capture_default_str();
  command.add_option("--realizations", options.realizations, "R, the number of realisations (>= 1)")
      ->capture_default_str();
  command
      .add_option("--jobs", options.jobs,
                  "Threads for the realisations (0: every core); the tables are the same whatever the jobs")
      ->capture_default_str();
  command.add_flag("--quiet", options.quiet, "No progress line on standard error");
  options.out_dir = default_out;
  command.add_option("--out", options.out_dir, "Output directory (created if missing)")
      ->type_name("DIR")
      ->capture_default_str();
}

}  // namespace acda::app
