// `acda control`: Table II -- the oracle, the learned controllers (RSSI only, GPS-denied; fusion) and GPS
// alignment on the same R seeds -- beside the paper's numbers, as table2.csv and table2.md; the metrics of
// every realisation (realizations.csv); and the per-step traces of the first seed for Figs. 5, 6 and 8
// (steps.csv: learned against true G_max, G_min, theta_env; derived against optimal headings).
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "acda/control/learned_controller.hpp"
#include "acda/error.hpp"
#include "acda/model/angles.hpp"
#include "acda/sim/experiment.hpp"
#include "acda/studies/control_settings.hpp"
#include "acda/studies/table2.hpp"
#include "commands.hpp"
#include "config_file.hpp"
#include "output_directory.hpp"
#include "output_number.hpp"
#include "processes.hpp"
#include "published_values.hpp"
#include "study_runs.hpp"

namespace acda::app {
namespace {

/// Table II of the paper, by arm name (RL-RSSI, RL-fusion, GPS alignment; none for the oracle).
struct PaperRow {
  std::optional<double> rssi_dbm, angle_error_rad;
};
PaperRow paper_row(const std::string& arm) {
  const char* row = table2_published_row(arm);
  if (row == nullptr)
    return {};
  return {published("II", row, "mean_rssi"), published("II", row, "angle_error")};
}

std::string cell(const std::optional<double>& value) {
  return value ? number_text(*value) : "";
}

std::string table2_csv(const sim::ExperimentResult& result) {
  std::ostringstream csv;
  csv << "controller,realizations,rssi_mean_dbm,rssi_se_db,angle_error_uav1_rad,angle_error_uav1_se_rad,"
         "angle_error_uav2_rad,angle_error_uav2_se_rad,angle_error_rad,angle_error_se_rad,paper_rssi_dbm,"
         "paper_angle_error_rad\n";
  for (const sim::ArmSummary& s : result.summaries) {
    const PaperRow paper = paper_row(s.name);
    csv << s.name << ',' << result.seeds.size() << ',' << number_text(s.rssi_true_dbm.mean) << ','
        << number_text(s.rssi_true_dbm.standard_error);
    for (const sim::MeanWithError& e :
         {s.antenna_error_rad[0], s.antenna_error_rad[1], s.antenna_error_both_rad})
      csv << ',' << number_text(e.mean) << ',' << number_text(e.standard_error);
    csv << ',' << cell(paper.rssi_dbm) << ',' << cell(paper.angle_error_rad) << '\n';
  }
  return csv.str();
}

std::string format(const char* pattern, double a, double b) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

std::string table2_markdown(const sim::ExperimentResult& result, const StudyRunOptions& options,
                            const studies::ControlSettings& settings) {
  std::ostringstream md;
  md << "# Table II: control performance\n\n"
     << result.seeds.size() << " realisations, seeds " << options.seed << ".." << result.seeds.back()
     << " (every controller on the same seeds); fitter " << settings.fitter
     << (settings.environment_parameters == studies::EnvironmentSource::kTrue
             ? " (not used: the true environment parameters given)"
             : "")
     << ", policy optimiser " << settings.optimizer << ", new-maneuver points " << settings.backend << " "
     << settings.backend_points << ", learning phase " << settings.learning_duration_s
     << " s. Mean over steps " << settings.metrics_from_step
     << "..K-1 of each realisation, then over realisations (+- one standard error). RSSI: noise-free link "
        "RSSI; "
        "angle error: |antenna heading - gamma| (mean of both UAVs, then per UAV).\n\n"
     << "| controller | mean RSSI (dBm) | mean angle error (rad) | uav1 | uav2 | paper RSSI (dBm) | paper "
        "angle "
        "error (rad) |\n|---|---|---|---|---|---|---|\n";
  for (const sim::ArmSummary& s : result.summaries) {
    const PaperRow paper = paper_row(s.name);
    md << "| " << s.name << " | "
       << format("%.2f +- %.2f", s.rssi_true_dbm.mean, s.rssi_true_dbm.standard_error) << " | "
       << format("%.3f +- %.3f", s.antenna_error_both_rad.mean, s.antenna_error_both_rad.standard_error)
       << " | " << format("%.3f +- %.3f", s.antenna_error_rad[0].mean, s.antenna_error_rad[0].standard_error)
       << " | " << format("%.3f +- %.3f", s.antenna_error_rad[1].mean, s.antenna_error_rad[1].standard_error)
       << " | " << cell(paper.rssi_dbm) << " | " << cell(paper.angle_error_rad) << " |\n";
  }
  md << "\nPaired differences of mean RSSI (dB, realisation by realisation, +- one standard error):\n\n";
  for (std::size_t a = 0; a < result.arms.size(); ++a)
    for (std::size_t b = 0; b < result.arms.size(); ++b)
      if ((result.arms[b] == "oracle" || result.arms[b] == "gps-alignment") && a != b &&
          result.arms[a].rfind("learned", 0) == 0) {
        const sim::MeanWithError d = result.paired_rssi_difference(a, b);
        md << "- " << result.arms[a] << " - " << result.arms[b] << ": "
           << format("%.2f +- %.2f", d.mean, d.standard_error) << "\n";
      }
  return md.str();
}

std::string realizations_csv(const sim::ExperimentResult& result) {
  std::ostringstream csv;
  csv << "controller,seed,steps,rssi_true_mean_dbm,uav1_rssi_measured_mean_dbm,uav2_rssi_measured_mean_dbm,"
         "uav1_angle_error_rad,uav2_angle_error_rad,uav1_gps_steps,uav2_gps_steps\n";
  for (std::size_t a = 0; a < result.arms.size(); ++a)
    for (std::size_t r = 0; r < result.seeds.size(); ++r) {
      const sim::RealizationMetrics& m = result.metrics[a][r];
      csv << result.arms[a] << ',' << result.seeds[r] << ',' << m.steps << ','
          << number_text(m.rssi_true_mean_dbm) << ',' << number_text(m.rssi_measured_mean_dbm[0]) << ','
          << number_text(m.rssi_measured_mean_dbm[1]) << ',' << number_text(m.antenna_error_mean_abs_rad[0])
          << ',' << number_text(m.antenna_error_mean_abs_rad[1]) << ',' << m.gps_available_steps[0] << ','
          << m.gps_available_steps[1] << '\n';
    }
  return csv.str();
}

/// Every arm on `count` seeds from `first_seed`, one row per step and UAV (each row led by its seed when
/// `seed_column`); the learned columns are empty for the arms that do not learn.
std::string steps_csv(const sim::Scenario& scenario, const std::vector<sim::ExperimentArm>& arms,
                      std::uint64_t first_seed, int count, bool seed_column) {
  std::ostringstream csv;
  csv << (seed_column ? "seed," : "")
      << "controller,uav,step,time_s,true_optimal_heading_rad,antenna_heading_rad,antenna_error_rad,rssi_"
         "true_dbm,"
         "rssi_measured_dbm,learning,gps_used,derived_optimal_heading_rad,learned_gain_max_dbi,"
         "learned_gain_min_dbi,learned_environment_shift_rad,true_gain_max_dbi,true_gain_min_dbi,"
         "true_environment_shift_rad,remote_estimate_error_m,policy_iterations,value_evaluations,remote_true_"
         "x_m,"
         "remote_true_y_m,remote_estimated_x_m,remote_estimated_y_m\n";
  for (std::uint64_t seed = first_seed; seed < first_seed + static_cast<std::uint64_t>(count); ++seed)
    for (const sim::ExperimentArm& arm : arms) {
      const sim::RealizationRun run = sim::run_realization(scenario, arm, seed);
      for (std::size_t uav = 0; uav < sim::kUavCount; ++uav) {
        const auto* learned = dynamic_cast<const control::LearnedController*>(run.controllers[uav].get());
        const model::AntennaInEnvironment& truth = scenario.uavs[uav].antenna;
        for (std::size_t k = 0; k < run.realization.steps.size(); ++k) {
          const sim::StepRecord& s = run.realization.steps[k];
          const model::UavState& remote_truth = s.true_state[1 - uav];
          if (seed_column)
            csv << seed << ',';
          csv << arm.name << ',' << sim::uav_key(static_cast<int>(uav)) << ',' << k << ','
              << number_text(s.time_s) << ',' << number_text(s.optimal_heading_rad[uav]) << ','
              << number_text(s.antenna_heading_rad[uav]) << ','
              << number_text(model::angle_difference(s.antenna_heading_rad[uav], s.optimal_heading_rad[uav]))
              << ',' << number_text(s.rssi_true_dbm) << ',' << number_text(s.rssi_measured_dbm[uav]) << ',';
          if (learned != nullptr && k < learned->trace().size()) {
            const control::LearnedControlStep& t = learned->trace()[k];
            const double remote_error = (t.remote_estimate.head<2>() - remote_truth.head<2>()).norm();
            csv << t.learning << ',' << t.gps_used << ','
                << (t.initialized ? number_text(t.derived_optimal_heading_rad) : "") << ','
                << number_text(t.parameters.gain_max_dbi) << ',' << number_text(t.parameters.gain_min_dbi)
                << ',' << number_text(t.parameters.environment_shift_rad) << ',';
            csv << number_text(truth.pattern.gain_max_dbi) << ',' << number_text(truth.pattern.gain_min_dbi)
                << ',' << number_text(truth.environment_shift_rad) << ','
                << (t.initialized ? number_text(remote_error) : "") << ',' << t.policy_iterations << ','
                << t.value_evaluations << ',' << number_text(remote_truth.x()) << ','
                << number_text(remote_truth.y()) << ','
                << (t.initialized
                        ? number_text(t.remote_estimate.x()) + ',' + number_text(t.remote_estimate.y())
                        : ",")
                << '\n';
          } else {
            csv << ",,,,,," << number_text(truth.pattern.gain_max_dbi) << ','
                << number_text(truth.pattern.gain_min_dbi) << ',' << number_text(truth.environment_shift_rad)
                << ",,,," << number_text(remote_truth.x()) << ',' << number_text(remote_truth.y()) << ",,\n";
          }
        }
      }
    }
  return csv.str();
}

}  // namespace

void write_table2_files(const OutputDirectory& out, const Config& config, const StudyRunOptions& options,
                        const sim::ExperimentResult& result, int traced_realizations) {
  const std::vector<sim::ExperimentArm> arms = studies::table2_arms(config.control);
  std::vector<OutputFile> files{{"table2.csv", table2_csv(result)},
                                {"table2.md", table2_markdown(result, options, config.control)},
                                {"realizations.csv", realizations_csv(result)},
                                {"steps.csv", steps_csv(config.scenario, arms, options.seed, 1, false)}};
  if (traced_realizations > 0)
    files.push_back(
        {"traces.csv", steps_csv(config.scenario, arms, options.seed, traced_realizations, true)});
  out.write(files);
}

namespace {

void run_control(const StudyRunOptions& options, int traced_realizations) {
  options.validate();
  const Config config = load_config_or_defaults(options.config_file);
  if (traced_realizations < 0 || traced_realizations > options.realizations)
    throw InvalidArgument("--traces", std::to_string(traced_realizations),
                          "must be in [0, --realizations = " + std::to_string(options.realizations) + "]");
  studies::require_metrics_window(config.control, config.scenario);
  sim::ExperimentOptions experiment;
  experiment.first_seed = options.seed;
  experiment.realizations = options.realizations;
  experiment.metrics_from_step = config.control.metrics_from_step;
  std::optional<OutputDirectory> out = open_output_directory(options.out_dir, "control");
  const sim::ExperimentResult result = spread_experiment(
      config.scenario, studies::table2_arms(config.control), experiment, options, "acda control");
  if (!is_root_process())
    return;
  write_table2_files(*out, config, options, result, traced_realizations);
  out->commit();
  std::cout << result.report() << "-> " << options.out_dir
            << "/{table2.csv,table2.md,realizations.csv,steps.csv"
            << (traced_realizations > 0 ? ",traces.csv" : "") << "}\n";
}

}  // namespace

void add_control_command(CLI::App& app) {
  auto options = std::make_shared<StudyRunOptions>();
  CLI::App* command =
      app.add_subcommand("control",
                         "Table II: the oracle, the learned controllers (RSSI only and fused) and GPS "
                         "alignment on the same seeds; "
                         "write table2.csv, table2.md, realizations.csv and steps.csv (Figs. 5, 6, 8)");
  add_study_options(*command, *options, "out/control");
  auto traced = std::make_shared<int>(0);
  command
      ->add_option("--traces", *traced,
                   "N: also write traces.csv, steps.csv's rows (with a seed column) for the first N "
                   "realisations, to average per step over seeds (0: none)")
      ->type_name("N")
      ->capture_default_str();
  command->callback([options, traced] { run_control(*options, *traced); });
}

}  // namespace acda::app
