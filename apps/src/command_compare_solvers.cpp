// `acda compare-solvers`: the same data through every solver (solver_comparison.hpp), written as
// fitters.csv, optimizers.csv, optimizers_by_set.csv, references.csv, profiles.csv, figures/ and
// compare_solvers.md (solver_comparison_output.hpp). The repetitions run on --jobs threads and, in an MPI
// run, over the ranks (processes.hpp); rank 0 writes the files.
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
#include "plot_runner.hpp"
#include "processes.hpp"
#include "progress_line.hpp"
#include "solver_comparison_output.hpp"
#include "study_runs.hpp"
#include "study_serialization.hpp"

namespace acda::app {
namespace {

struct CompareSolversOptions {
  std::string config_file;
  std::string out_dir = "out/compare-solvers";
  studies::SolverComparisonSettings settings;
  bool quiet = false;
  bool plots = true;
};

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
  out->write({{"fitters.csv", fitters_csv(studies::fitter_rows(runs, settings.samples))},
              {"optimizers.csv", optimizers_csv(studies::optimizer_rows(runs), false)},
              {"optimizers_by_set.csv", optimizers_csv(studies::optimizer_rows_by_set(runs), true)},
              {"references.csv", references_csv(runs)},
              {"profiles.csv", profiles_csv(runs)}});
  PlotOutcome plots;
  if (options.plots)
    plots = run_plot_script(out->staging(), out->path());
  const std::string md = solver_comparison_markdown(runs, settings, plots.figures);
  out->write({{"compare_solvers.md", md}});
  out->commit();
  std::cout << md << "-> " << options.out_dir
            << "/{fitters.csv,optimizers.csv,optimizers_by_set.csv,references.csv,profiles.csv,"
               "compare_solvers.md}\n";
  if (options.plots)
    std::cout << "figures: " << plots.message << '\n';
}

}  // namespace

void add_compare_solvers_command(CLI::App& app) {
  auto options = std::make_shared<CompareSolversOptions>();
  CLI::App* command = app.add_subcommand(
      "compare-solvers",
      "Every environment fitter at RSSI noise 0-4 dB, with outliers and on poorly identifying pointing, "
      "against each window's least-squares minimum; every policy optimiser from several starts on value "
      "functions of eq. (25) from random geometries and the scenario's flights, against verified maxima; "
      "write the tables, the performance and data profiles, figures and compare_solvers.md");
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
  command
      ->add_option(
          "--fit-tolerance-db", options->settings.fit_tolerance_db,
          "A fitter's run solves its last window when its RMS residual is at most this (dB) above the "
          "window's global least-squares minimum's; > 0")
      ->capture_default_str();
  command
      ->add_option("--look-ahead-steps", options->settings.look_ahead_steps,
                   "The optimisers' problem sets: look-ahead lengths N, each in [1, 50] (comma-separated)")
      ->delimiter(',')
      ->capture_default_str();
  command
      ->add_option("--backends", options->settings.backends,
                   "The optimisers' problem sets: uncertainty backends of the remote's new maneuver "
                   "(comma-separated; acda list backends)")
      ->delimiter(',')
      ->capture_default_str();
  command
      ->add_option("--start-fractions", options->settings.start_fractions,
                   "Each optimiser starts from each of these fractions of the motor limit, in [-1, 1] "
                   "(comma-separated)")
      ->delimiter(',')
      ->capture_default_str();
  command
      ->add_option("--reference-check", options->settings.reference_check,
                   "The registered optimiser (a global method) that checks each reference maximum; \"\" for "
                   "none")
      ->capture_default_str();
  add_jobs_option(*command, options->settings.jobs);
  command->add_flag("--quiet", options->quiet, "No progress line on standard error");
  command->add_flag("!--no-plots", options->plots, "Write the tables and the report, skip the figures");
  command->add_option("--out", options->out_dir, kOutputDirectoryHelp)
      ->type_name("DIR")
      ->capture_default_str();
  command->callback([options] { run_compare_solvers(*options); });
}

}  // namespace acda::app
