// `acda climb-intention`: the vertical half of Table III in 3-D flight (beyond the paper;
// acda/sim/climb_intention_study.hpp): UAV 1 of the [network] swarm flown for --duration seconds on R seeds,
// its climb-rate pdf, climb switch rate and GPS altitude noise estimated from its GPS altitudes; writes
// climb_intention.md and climb_intention_table.csv (the table beside the true values) and
// climb_intention.csv (every realisation's estimate).
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "acda/sim/climb_intention_study.hpp"
#include "commands.hpp"
#include "config_file.hpp"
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

std::string table_csv(const sim::ClimbIntentionStudyResult& result) {
  std::ostringstream out;
  out << "quantity,symbol,unit,true_value,estimated,standard_error\n";
  for (const sim::IntentionRow& row : result.rows)
    out << row.quantity << ',' << row.symbol << ',' << row.unit << ',' << number_text(row.true_value) << ','
        << number_text(row.estimated.mean) << ',' << number_text(row.estimated.standard_error) << '\n';
  return out.str();
}

std::string realizations_csv(const sim::ClimbIntentionStudyResult& result) {
  std::ostringstream out;
  out << "seed,climb_rate_mean_mps,climb_rate_variance,switch_rate_per_s,altitude_noise_variance_m2,"
         "increments,missing_steps,implausible_altitudes\n";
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
    out << '\n';
  }
  return out.str();
}

std::string table_markdown(const sim::ClimbIntentionStudyResult& result, double duration_s) {
  std::ostringstream out;
  out << "# The remote's vertical intention (3-D flight)\n\n"
      << "UAV 1 of the [network] swarm, " << result.seeds.size() << " flights of " << number_text(duration_s)
      << " s; the mean over the realisations +- its standard error.\n\n"
      << "| quantity | symbol | true | estimated |\n|---|---|---|---|\n";
  for (const sim::IntentionRow& row : result.rows)
    out << "| " << row.quantity << " (" << row.unit << ") | " << row.symbol << " | "
        << format_text("%.4g", row.true_value) << " | "
        << format_text("%.4g +- %.2g", row.estimated.mean, row.estimated.standard_error) << " |\n";
  if (result.without_switch_rate > 0)
    out << "\n"
        << result.without_switch_rate << " realisations gave no switch rate (no climb seen, or the fit's "
        << "optimum at an end of its range): the switch-rate row is over the others.\n";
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
              {"climb_intention_table.csv", table_csv(result)},
              {"climb_intention.csv", realizations_csv(result)}});
  out->commit();
  std::cout << table_markdown(result, options.duration_s) << "-> " << options.run.out_dir
            << "/{climb_intention.md,climb_intention_table.csv,climb_intention.csv}\n";
}

}  // namespace

void add_climb_intention_command(CLI::App& app) {
  auto options = std::make_shared<ClimbIntentionCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "climb-intention",
      "The remote's vertical intention in 3-D flight (beyond the paper): UAV 1 of the [network] swarm flown "
      "on R seeds, its climb-rate pdf, climb switch rate and GPS altitude noise estimated from its GPS "
      "altitudes beside the true values; writes climb_intention.md, climb_intention_table.csv and every "
      "realisation's estimate (climb_intention.csv)");
  add_study_options(*command, options->run, "out/climb-intention");
  command
      ->add_option("--duration", options->duration_s,
                   "T: each flight's duration (s, > 0; Table III's 10 min)")
      ->type_name("SECONDS")
      ->capture_default_str();
  command->callback([options] { run_climb_intention(*options); });
}

}  // namespace acda::app
