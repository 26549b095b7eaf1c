// `acda estimate`: the estimation study of Table I (acda/sim/estimation_study.hpp) on R realisations, written
// as estimates.csv (per-step estimates of the first realisation), table1.csv and table1.md (mean distance
// error per estimator and mode with its standard error, beside the paper's Table I, and time per step).
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "acda/error.hpp"
#include "acda/sim/estimation_study.hpp"
#include "commands.hpp"
#include "config_file.hpp"
#include "output_directory.hpp"
#include "output_number.hpp"
#include "processes.hpp"
#include "published_values.hpp"
#include "study_runs.hpp"

namespace acda::app {
namespace {

using estimation::MeasurementMode;

/// The paper's Table I (UKF-based GPS, RSSI, fusion; raw GPS) and e1 (the local UAV), Section V; e2 is the
/// remote UAV's GPS-only error, the GPS column.
std::optional<double> paper_error_m(const sim::EstimationRowKey& key) {
  if (key.estimator == "mpcm-ukf paper")
    return published("I", "ukf",
                     key.mode == MeasurementMode::kGps    ? "gps"
                     : key.mode == MeasurementMode::kRssi ? "rssi"
                                                          : "fusion");
  if (key.estimator == "raw gps")
    return published("I", "raw", "gps");
  if (key.estimator == sim::kLocalFilterLabel && key.mode == MeasurementMode::kGps)
    return published("I", "e1", "local");
  return std::nullopt;
}

/// CSV cells are written unquoted: commas inside a description become semicolons.
std::string csv_cell(std::string text) {
  for (char& c : text)
    if (c == ',')
      c = ';';
  return text;
}

std::string estimates_csv(const sim::EstimationStudyResult& result) {
  std::ostringstream out;
  out << "seed,step,time_s,estimator,mode,x_m,y_m,heading_rad,true_x_m,true_y_m,true_heading_rad,error_m\n";
  const auto& rows = sim::estimation_rows();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const int uav = rows[i].estimator == sim::kLocalFilterLabel ? 0 : 1;
    for (std::size_t k = 0; k < result.traced.steps.size(); ++k) {
      const model::UavState& estimate = result.traced_estimates[i][k];
      const model::UavState& truth = result.traced.steps[k].true_state[static_cast<std::size_t>(uav)];
      out << result.traced.seed << "," << k << "," << number_text(result.traced.steps[k].time_s) << ","
          << rows[i].estimator << "," << sim::mode_label(rows[i]) << "," << number_text(estimate.x()) << ","
          << number_text(estimate.y()) << "," << number_text(estimate.z()) << "," << number_text(truth.x())
          << "," << number_text(truth.y()) << "," << number_text(truth.z()) << ","
          << number_text((estimate - truth).head<2>().norm()) << "\n";
    }
  }
  // The local UAV's own GPS fixes (Fig. 4a); the remote's are the "raw gps" rows. No heading in a fix.
  for (std::size_t k = 0; k < result.traced.steps.size(); ++k) {
    const sim::StepRecord& record = result.traced.steps[k];
    if (!record.gps_m[0])
      continue;
    const Eigen::Vector2d& fix = *record.gps_m[0];
    const model::UavState& truth = record.true_state[0];
    out << result.traced.seed << "," << k << "," << number_text(record.time_s) << ",raw gps,own gps,"
        << number_text(fix.x()) << "," << number_text(fix.y()) << ",," << number_text(truth.x()) << ","
        << number_text(truth.y()) << "," << number_text(truth.z()) << ","
        << number_text((fix - truth.head<2>()).norm()) << "\n";
  }
  return out.str();
}

std::string table_csv(const sim::EstimationStudyResult& result) {
  std::ostringstream out;
  out << "estimator,mode,description,realizations,mean_error_m,standard_error_m,worst_error_over_separation,"
         "diverged_realizations,time_per_step_us,paper_mean_error_m\n";
  for (const sim::EstimationRow& row : result.rows) {
    const auto paper = paper_error_m(row.key);
    out << row.key.estimator << "," << sim::mode_label(row.key) << "," << csv_cell(row.description) << ","
        << result.seeds.size() << "," << number_text(row.error_m.mean) << ","
        << number_text(row.error_m.standard_error) << "," << number_text(row.worst_relative_error) << ","
        << row.diverged_realizations << "," << number_text(row.seconds_per_step * 1e6) << ","
        << (paper ? number_text(*paper) : "") << "\n";
  }
  return out.str();
}

std::string table_markdown(const sim::EstimationStudyResult& result) {
  std::ostringstream out;
  out << "# Table I: mean distance error of the state estimate\n\n"
      << result.seeds.size() << " realisations (seeds " << result.seeds.front() << ".." << result.seeds.back()
      << "), both antennas on the oracle controller. Mean over realisations of each realisation's mean "
         "distance error (steps 1..K-1), +- its standard error; diverged: mean error >= mean separation of "
         "the UAVs. The paper (10 realisations, its noise unknown) beside ours: its UKF columns are the "
         "MPCM-UKF, e1 the local UAV, e2 the remote UAV's GPS-only error.\n\n"
      << "| estimator | mode | mean error (m) | standard error (m) | diverged | time per step (us) | paper "
         "(m) |\n"
      << "|---|---|---:|---:|---:|---:|---:|\n";
  for (const sim::EstimationRow& row : result.rows) {
    const auto paper = paper_error_m(row.key);
    char line[512];
    std::snprintf(line, sizeof line, "| %s | %s | %.3f | %.3f | %d | %.2f | %s |\n", row.description.c_str(),
                  sim::mode_label(row.key).c_str(), row.error_m.mean, row.error_m.standard_error,
                  row.diverged_realizations, row.seconds_per_step * 1e6,
                  paper ? number_text(*paper).c_str() : "");
    out << line;
  }
  return out.str();
}

}  // namespace

void write_table1_files(const OutputDirectory& out, const sim::EstimationStudyResult& result) {
  out.write({{"estimates.csv", estimates_csv(result)},
             {"table1.csv", table_csv(result)},
             {"table1.md", table_markdown(result)}});
}

namespace {

void run_estimate(const StudyRunOptions& options) {
  options.validate();
  const Config config = load_config_or_defaults(options.config_file);
  sim::EstimationStudyOptions study = config.estimation;
  study.first_seed = options.seed;
  study.realizations = options.realizations;
  study.traced_realization = 0;
  std::optional<OutputDirectory> out = open_output_directory(options.out_dir, "estimate");
  const sim::EstimationStudyResult result =
      spread_estimation_study(config.scenario, study, options, "acda estimate");
  if (!is_root_process())
    return;
  write_table1_files(*out, result);
  out->commit();
  const auto error = [&](const char* estimator, MeasurementMode mode) {
    return result.row({estimator, mode}).error_m.mean;
  };
  char line[256];
  std::snprintf(
      line, sizeof line,
      "estimate: %zu realisations from seed %llu: mpcm-ukf moment-matched fused %.3f m, gps %.3f m, "
      "rssi %.3f m; raw gps %.3f m; particle filter gps %.3f m",
      result.seeds.size(), static_cast<unsigned long long>(options.seed),
      error("mpcm-ukf moment-matched", MeasurementMode::kFused),
      error("mpcm-ukf moment-matched", MeasurementMode::kGps),
      error("mpcm-ukf moment-matched", MeasurementMode::kRssi), error("raw gps", MeasurementMode::kGps),
      error("particle filter", MeasurementMode::kGps));
  std::cout << line << " -> " << options.out_dir << "/{estimates.csv,table1.csv,table1.md}\n";
}

}  // namespace

void add_estimate_command(CLI::App& app) {
  auto options = std::make_shared<StudyRunOptions>();
  CLI::App* command = app.add_subcommand("estimate",
                                         "Run every estimator of the remote UAV in every measurement mode on "
                                         "R simulated realisations (Table I); "
                                         "write estimates.csv, table1.csv and table1.md");
  add_study_options(*command, *options, "out/estimate");
  command->callback([options] { run_estimate(*options); });
}

}  // namespace acda::app
