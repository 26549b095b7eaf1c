// `acda compare-solvers`: the same data through every solver (solver_comparison.hpp), written as
// fitters.csv, optimizers.csv, optimizer_profile.csv and compare_solvers.md. The repetitions run on --jobs
// threads and, in an MPI run, over the ranks (processes.hpp); rank 0 writes the files.
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "acda/studies/solver_comparison.hpp"
#include "commands.hpp"
#include "config_file.hpp"
#include "output_directory.hpp"
#include "output_number.hpp"
#include "processes.hpp"
#include "progress_line.hpp"
#include "study_runs.hpp"
#include "study_serialization.hpp"

namespace acda::app {
namespace {

struct CompareSolversOptions {
  std::string config_file;
  std::string out_dir = "out/compare-solvers";
  studies::SolverComparisonSettings settings;
  bool quiet = false;
};

std::string fitters_csv(const std::vector<studies::FitterRow>& rows) {
  std::ostringstream csv;
  csv << "fitter,data,gain_max_error_dbi,gain_min_error_dbi,environment_shift_error_rad,iterations_per_"
         "update,"
         "time_per_update_us,updates,failures,ill_conditioned_steps\n";
  for (const studies::FitterRow& r : rows)
    csv << r.fitter << ',' << r.data << ',' << number_text(r.gain_max_error_dbi) << ','
        << number_text(r.gain_min_error_dbi) << ',' << number_text(r.shift_error_rad) << ','
        << number_text(r.iterations_per_update) << ',' << number_text(r.time_per_update_us) << ','
        << r.updates << ',' << r.failures << ',' << r.ill_conditioned_steps << '\n';
  return csv.str();
}

std::string optimizers_csv(const std::vector<studies::OptimizerRow>& rows) {
  std::ostringstream csv;
  csv << "optimizer,calls,mean_rate_error_radps,max_rate_error_radps,mean_value_shortfall,evaluations_per_"
         "call,"
         "time_per_call_us,failures,wrong_answers\n";
  for (const studies::OptimizerRow& r : rows)
    csv << r.optimizer << ',' << r.calls << ',' << number_text(r.mean_rate_error_radps) << ','
        << number_text(r.max_rate_error_radps) << ',' << number_text(r.mean_value_shortfall) << ','
        << number_text(r.evaluations_per_call) << ',' << number_text(r.time_per_call_us) << ',' << r.failures
        << ',' << r.wrong_answers << '\n';
  return csv.str();
}

/// optimizer,tau,fraction: the performance profile in evaluations, a row per optimiser per breakpoint.
std::string optimizer_profile_csv(const std::vector<studies::OptimizerRow>& rows,
                                  const studies::PerformanceProfile& profile) {
  std::ostringstream csv;
  csv << "optimizer,tau,fraction\n";
  for (std::size_t s = 0; s < rows.size(); ++s)
    for (std::size_t t = 0; t < profile.tau.size(); ++t)
      csv << rows[s].optimizer << ',' << number_text(profile.tau[t]) << ','
          << number_text(profile.fraction[s][t]) << '\n';
  return csv.str();
}

std::string markdown(const std::vector<studies::FitterRow>& fitters,
                     const std::vector<studies::OptimizerRow>& optimizers,
                     const studies::SolverComparisonSettings& settings) {
  std::ostringstream md;
  char line[256];
  md << "# Solver comparison\n\n## Environment fitters\n\n"
     << settings.repetitions << " seeds x " << settings.samples
     << " samples per setting (UAV 1's antenna as the truth; the antenna sweeps across its beam). Errors: "
        "mean "
        "|final estimate - truth|.\n\n| fitter | data | G_max (dB) | G_min (dB) | theta_env (rad) | "
        "iterations / "
        "update | us / update | failures |\n|---|---|---|---|---|---|---|---|\n";
  for (const studies::FitterRow& r : fitters) {
    std::snprintf(line, sizeof line, "| %s | %s | %.3g | %.3g | %.3g | %.2f | %.1f | %ld |\n",
                  r.fitter.c_str(), r.data.c_str(), r.gain_max_error_dbi, r.gain_min_error_dbi,
                  r.shift_error_rad, r.iterations_per_update, r.time_per_update_us, r.failures);
    md << line;
  }
  md << "\n## Policy optimisers\n\n"
     << settings.repetitions
     << " value functions of eq. (25) (MPCM 3x3, N = 5) on random geometries, against a 20001-point grid "
        "refined "
        "by golden section. Failures: the optimiser's own error codes; wrong answers: calls that returned a "
        "value more than "
     << format_text("%g", settings.value_tolerance)
     << " x |maximum| below the reference's (`--value-tolerance`). The performance profile in evaluations "
        "(Dolan and More: the fraction of value functions each solves within tau times the cheapest "
        "solver's evaluations) is in `optimizer_profile.csv`.\n\n| optimiser | mean rate error (rad/s) "
        "| "
        "max rate error (rad/s) | mean value shortfall | evaluations / call | us / call | failures | wrong "
        "answers |\n|---|---|---|---|---|---|---|---|\n";
  for (const studies::OptimizerRow& r : optimizers) {
    std::snprintf(line, sizeof line, "| %s | %.2e | %.2e | %.2e | %.1f | %.1f | %d | %d |\n",
                  r.optimizer.c_str(), r.mean_rate_error_radps, r.max_rate_error_radps,
                  r.mean_value_shortfall, r.evaluations_per_call, r.time_per_call_us, r.failures,
                  r.wrong_answers);
    md << line;
  }
  return md.str();
}

void run_compare_solvers(CompareSolversOptions options) {
  options.settings.validate("--");
  const Config config = load_config_or_defaults(options.config_file);
  options.settings.ceres_window = config.control.ceres_window;
  const studies::SolverComparisonSettings& settings = options.settings;
  std::optional<OutputDirectory> out = open_output_directory(options.out_dir, "compare-solvers");
  const ProgressLine progress("acda compare-solvers", options.quiet || !is_root_process());
  // Repetition r is "seed" r + 1 of the blocks spread over the processes.
  const studies::SolverComparisonRuns runs = spread_over_processes<studies::SolverComparisonRuns>(
      1, settings.repetitions,
      [&](std::uint64_t first_seed, int count) {
        return studies::run_solver_comparison(config.scenario, settings, static_cast<int>(first_seed - 1),
                                              count, progress);
      },
      [](const studies::SolverComparisonRuns& r) { return to_text(r); }, solver_comparison_from_text,
      studies::merge_solver_comparison_runs);
  if (!is_root_process())
    return;
  const std::vector<studies::FitterRow> fitters = studies::fitter_rows(runs, settings.samples);
  const std::vector<studies::OptimizerRow> optimizers = studies::optimizer_rows(runs);
  const std::string md = markdown(fitters, optimizers, settings);
  out->write({{"fitters.csv", fitters_csv(fitters)},
              {"optimizers.csv", optimizers_csv(optimizers)},
              {"optimizer_profile.csv", optimizer_profile_csv(optimizers, studies::optimizer_profile(runs))},
              {"compare_solvers.md", md}});
  out->commit();
  std::cout << md << "-> " << options.out_dir
            << "/{fitters.csv,optimizers.csv,optimizer_profile.csv,compare_solvers.md}\n";
}

}  // namespace

void add_compare_solvers_command(CLI::App& app) {
  auto options = std::make_shared<CompareSolversOptions>();
  CLI::App* command = app.add_subcommand(
      "compare-solvers",
      "Every environment fitter at RSSI noise 0-4 dB and with outliers, every policy optimiser on the value "
      "function of eq. (25); write fitters.csv, optimizers.csv, optimizer_profile.csv and "
      "compare_solvers.md");
  add_config_option(*command, options->config_file);
  command->add_option("--samples", options->settings.samples, "Samples per fitter run, >= 3")
      ->capture_default_str();
  command
      ->add_option("--repetitions", options->settings.repetitions,
                   "Seeds per data setting and value functions, >= 1 (spread over the ranks of an MPI run)")
      ->capture_default_str();
  command
      ->add_option("--value-tolerance", options->settings.value_tolerance,
                   "A policy optimiser's call is a wrong answer when its value falls this much (relative to "
                   "|maximum|, at least 1 dBm) below the reference maximum; in (0, 1)")
      ->capture_default_str();
  add_jobs_option(*command, options->settings.jobs);
  command->add_flag("--quiet", options->quiet, "No progress line on standard error");
  command->add_option("--out", options->out_dir, kOutputDirectoryHelp)
      ->type_name("DIR")
      ->capture_default_str();
  command->callback([options] { run_compare_solvers(*options); });
}

}  // namespace acda::app
