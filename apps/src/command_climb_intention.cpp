// `acda climb-intention`: Table III in 3-D flight (beyond the paper; acda/sim/climb_intention_study.hpp):
// UAV 1 of the [network] swarm flown for --duration seconds on R seeds, its climb-rate pdf, climb switch
// rate and GPS altitude noise estimated from its GPS altitudes, its maneuver pdfs (Table III's rows) from
// the horizontal fixes; writes climb_intention.md, climb_intention_table.csv (the vertical rows beside the
// true values), climb_intention_horizontal.csv (the horizontal rows) and climb_intention.csv (every
// realisation's estimates).
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "acda/sim/climb_intention_study.hpp"
#include "commands.hpp"
#include "config_file.hpp"
#include "intention_rows_output.hpp"
#include "output_directory.hpp"
#include "output_number.hpp"
#include "processes.hpp"
#include "study_runs.hpp"

namespace acda::app {
namespace {

struct ClimbIntentionCommandOptions {
  StudyRunOptions run;
  double duration_s = sim::ClimbIntentionStudyOptions{}.duration_s;
};

std::string realizations_csv(const sim::ClimbIntentionStudyResult& result) {
  std::ostringstream out;
  out << "seed,climb_rate_mean_mps,climb_rate_variance,switch_rate_per_s,altitude_noise_variance_m2,"
         "increments,missing_steps,implausible_altitudes,speed_mean_mps,speed_variance,curvature_mean_per_m,"
         "curvature_variance,maneuver_switch_rate_per_s\n";
  for (std::size_t r = 0; r < result.seeds.size(); ++r) {
    out << result.seeds[r];
    if (const auto& e = result.estimates[r]) {
      out << ',' << number_text(e->climb_rate_mean_mps) << ',' << number_text(e->climb_rate_variance) << ','
          << (e->switch_rate_per_s ? number_text(*e->switch_rate_per_s) : "") << ','
          << number_text(e->altitude_noise_variance_m2) << ',' << e->increments << ',' << e->missing_steps
          << ',' << e->implausible_altitudes;
    } else {
      out << ",,,,,,,";  // too short a flight for an estimate
    }
    const estimation::IntentionEstimate& h = result.horizontal_estimates[r];
    out << ',' << number_text(h.speed_mean_mps) << ',' << number_text(h.speed_variance) << ','
        << number_text(h.curvature_mean_per_m) << ',' << number_text(h.curvature_variance) << ','
        << number_text(h.switch_rate_per_s) << '\n';
  }
  return out.str();
}

std::string table_markdown(const sim::ClimbIntentionStudyResult& result, double duration_s) {
  std::ostringstream out;
  out << "# The remote's intention in 3-D flight\n\n"
      << "UAV 1 of the [network] swarm, " << result.seeds.size() << " flights of " << number_text(duration_s)
      << " s; the mean over the realisations +- its standard error.\n\n"
      << "## Vertical: the climbs, from the GPS altitudes\n\n"
      << intention_rows_markdown(result.rows);
  if (result.without_switch_rate > 0)
    out << "\n"
        << result.without_switch_rate << " realisations gave no switch rate (no climb seen, or the fit's "
        << "optimum at an end of its range): the switch-rate row is over the others.\n";
  out << "\n## Horizontal: the maneuvers, from the horizontal fixes (Table III's estimator)\n\n"
      << intention_rows_markdown(result.horizontal_rows);
  return out.str();
}

void run_climb_intention(const ClimbIntentionCommandOptions& options) {
  options.run.validate();
  const Config config = load_config_or_defaults(options.run.config_file);
  sim::ClimbIntentionStudyOptions study;
  study.first_seed = options.run.seed;
  study.realizations = options.run.realizations;
  study.jobs = options.run.jobs;
  study.duration_s = options.duration_s;
  try {
    study.validate();
  } catch (const InvalidArgument& error) {  // the one option of its own: name it
    if (error.field() == "climb_intention.duration_s")
      throw InvalidArgument("--duration", number_text(options.duration_s), error.what());
    throw;
  }
  std::optional<OutputDirectory> out = open_output_directory(options.run.out_dir, "climb-intention");
  if (!is_root_process())
    return;  // a fraction of a second for every seed: the root alone runs it
  const sim::ClimbIntentionStudyResult result = sim::run_climb_intention_study(config.network, study);
  out->write({{"climb_intention.md", table_markdown(result, options.duration_s)},
              {"climb_intention_table.csv", intention_rows_csv(result.rows)},
              {"climb_intention_horizontal.csv", intention_rows_csv(result.horizontal_rows)},
              {"climb_intention.csv", realizations_csv(result)}});
  out->commit();
  std::cout << table_markdown(result, options.duration_s) << "-> " << options.run.out_dir
            << "/{climb_intention.md,climb_intention_table.csv,climb_intention_horizontal.csv,"
               "climb_intention.csv}\n";
}

}  // namespace

void add_climb_intention_command(CLI::App& app) {
  auto options = std::make_shared<ClimbIntentionCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "climb-intention",
      "The remote's intention in 3-D flight, Table III in 3-D (beyond the paper): UAV 1 of the [network] "
      "swarm flown on R seeds, its climb-rate pdf, climb switch rate and GPS altitude noise estimated from "
      "its GPS altitudes, its maneuver pdfs from its horizontal fixes, beside the true values; writes "
      "climb_intention.md, climb_intention_table.csv (vertical), climb_intention_horizontal.csv and every "
      "realisation's estimates (climb_intention.csv)");
  add_study_options(*command, options->run, "out/climb-intention");
  command
      ->add_option("--duration", options->duration_s,
                   "T: each flight's duration (s, > 0; Table III's 10 min)")
      ->type_name("SECONDS")
      ->capture_default_str();
  command->callback([options] { run_climb_intention(*options); });
}

}  // namespace acda::app
