// `acda long-flight`: one long flight (default 24 hours: 86,400 steps at the paper's 1 s) checked for
// numerical health (acda/sim/long_flight.hpp): the chosen Table II controllers fly it in closed loop, the
// chosen Table I estimators run on its observations; summary.json says the steps done, the non-finite
// steps, the covariances that were not positive definite, the smallest and largest covariance eigenvalue
// and the UKF's repairs and resets. --steps-csv streams every estimator's per-step estimate and covariance
// to estimator_steps.csv as it is computed (never held in memory). Exit status 1 when the flight is not
// healthy (the files are written).
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "acda/error.hpp"
#include "acda/sim/long_flight.hpp"
#include "acda/studies/control_settings.hpp"
#include "acda/studies/table2.hpp"
#include "commands.hpp"
#include "config_file.hpp"
#include "output_directory.hpp"
#include "output_number.hpp"
#include "seed_option.hpp"

namespace acda::app {
namespace {

std::vector<std::string> table2_arm_names() {
  std::vector<std::string> names;
  for (const sim::ExperimentArm& arm : studies::table2_arms(studies::ControlSettings{}))
    names.push_back(arm.name);
  return names;
}

struct LongFlightCommandOptions {
  std::string config_file;
  std::uint64_t seed = 1;
  double hours = 24.0;
  std::vector<std::string> controllers = table2_arm_names();
  std::vector<std::string> estimators = sim::LongFlightOptions::default_long_flight_estimators();
  bool steps_csv = false;
  std::string out_dir = "out/long-flight";
};

/// Every estimator's estimate and covariance, one row per estimator, mode and step, written as it comes
/// into `file` (in the output directory's staging directory); `shown` names it in messages. Every write is
/// checked: a full disk or a file-size limit is an error, not a file cut mid-row.
class EstimatorStepsFile {
 public:
  EstimatorStepsFile(const std::filesystem::path& file, std::filesystem::path shown)
      : out_(file, std::ios::binary), shown_(std::move(shown)) {
    out_ << "estimator,mode,step,x_m,y_m,heading_rad,cov_xx,cov_xy,cov_xh,cov_yy,cov_yh,cov_hh\n";
    check();
  }
  void operator()(const sim::EstimatorHealth& row, int step, const model::UavState& estimate,
                  const Eigen::Matrix3d& covariance) {
    out_ << row.key.estimator << ',' << sim::mode_label(row.key) << ',' << step;
    for (int i = 0; i < 3; ++i)
      out_ << ',' << number_text(estimate[i]);
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j)
        out_ << ',' << number_text(covariance(i, j));
    out_ << '\n';
    check();
  }
  /// Flushes and closes the file; throws as every write does.
  void close() {
    out_.close();
    check();
  }

 private:
  void check() const {
    if (!out_)
      throw std::runtime_error("cannot write " + shown_.string() + ": " + std::strerror(errno));
  }
  std::ofstream out_;
  std::filesystem::path shown_;
};

nlohmann::json summary_json(const sim::LongFlightHealth& health, const LongFlightCommandOptions& options) {
  nlohmann::json arms = nlohmann::json::array();
  for (const sim::ArmHealth& a : health.arms)
    arms.push_back({{"controller", a.arm},
                    {"steps", a.steps},
                    {"non_finite_steps", a.non_finite_steps},
                    {"rssi_true_mean_dbm", a.metrics.rssi_true_mean_dbm}});
  nlohmann::json estimators = nlohmann::json::array();
  for (const sim::EstimatorHealth& e : health.estimators)
    estimators.push_back({{"estimator", e.key.estimator},
                          {"mode", sim::mode_label(e.key)},
                          {"description", e.description},
                          {"steps", e.steps},
                          {"non_finite_steps", e.non_finite_steps},
                          {"not_positive_definite_steps", e.not_positive_definite_steps},
                          {"min_covariance_eigenvalue", e.min_eigenvalue},
                          {"max_covariance_eigenvalue", e.max_eigenvalue},
                          {"covariance_repairs", e.covariance_repairs},
                          {"covariance_resets", e.covariance_resets},
                          {"gated_measurements", e.gated_measurements},
                          {"gate_recoveries", e.gate_recoveries},
                          {"screened_rssi", e.screened_rssi},
                          {"mean_error_m", e.mean_error_m}});
  return {{"seed", health.seed},
          {"hours", options.hours},
          {"steps", health.steps},
          {"time_s", health.time_s},
          {"healthy", health.healthy()},
          {"non_finite_steps", health.non_finite_steps()},
          {"not_positive_definite_steps", health.not_positive_definite_steps()},
          {"local_filter_non_finite_steps", health.local_filter_non_finite_steps},
          {"controllers", arms},
          {"estimators", estimators}};
}

void run_long_flight(const LongFlightCommandOptions& options) {
  Config config = load_config_or_defaults(options.config_file);
  if (!std::isfinite(options.hours) || !(options.hours > 0.0))
    throw InvalidArgument("--hours", number_text(options.hours), "must be a positive number of hours");
  config.scenario.duration_s = 3600.0 * options.hours;
  if (config.scenario.duration_s < 2.0 * config.scenario.step_s)
    throw InvalidArgument(
        "--hours", number_text(options.hours),
        "must hold at least two steps of step_s = " + number_text(config.scenario.step_s) + " s");
  try {
    config.scenario.validate();
  } catch (const InvalidArgument& error) {
    if (error.field() != "duration_s")
      throw;
    throw InvalidArgument("--hours", number_text(options.hours), error.what());  // the duration it set
  }
  std::vector<sim::ExperimentArm> arms;
  for (const sim::ExperimentArm& arm : studies::table2_arms(config.control))
    if (std::find(options.controllers.begin(), options.controllers.end(), arm.name) !=
        options.controllers.end())
      arms.push_back(arm);
  sim::LongFlightOptions flight;
  flight.estimators = options.estimators;
  flight.estimation = config.estimation;

  OutputDirectory out(options.out_dir, "--out", "long-flight");
  std::optional<EstimatorStepsFile> steps;
  if (options.steps_csv)
    steps.emplace(out.staging() / "estimator_steps.csv", out.path() / "estimator_steps.csv");
  const sim::LongFlightHealth health = sim::check_long_flight(
      config.scenario, options.seed, arms, flight,
      steps ? sim::EstimatorStepObserver(std::ref(*steps)) : sim::EstimatorStepObserver());
  if (steps)
    steps->close();
  out.write({{"summary.json", summary_json(health, options).dump(2) + "\n"}});
  out.commit();
  std::cout << health.report() << "-> " << options.out_dir << "/summary.json"
            << (options.steps_csv ? ", estimator_steps.csv" : "") << "\n";
  if (!health.healthy())
    throw std::runtime_error("the flight was not healthy: " + std::to_string(health.non_finite_steps()) +
                             " non-finite steps, " + std::to_string(health.not_positive_definite_steps()) +
                             " covariances not positive definite");
}

std::vector<std::string> remote_estimator_labels() {
  std::vector<std::string> labels;
  for (const sim::EstimationRowKey& key : sim::estimation_rows())
    if (key.estimator != sim::kLocalFilterLabel &&
        std::find(labels.begin(), labels.end(), key.estimator) == labels.end())
      labels.push_back(key.estimator);
  return labels;
}

}  // namespace

void add_long_flight_command(CLI::App& app) {
  auto options = std::make_shared<LongFlightCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "long-flight",
      "One long flight (default 24 h) checked for numerical health: Table II's controllers fly it in closed "
      "loop, Table I's estimators run on its observations; summary.json counts the non-finite steps and the "
      "covariances that are not positive definite (exit status 1 if any)");
  add_config_option(*command, options->config_file);
  add_seed_option(*command, options->seed, "Seed of the flight");
  command
      ->add_option("--hours", options->hours,
                   "Length of the flight in hours (replaces the config's duration_s; 24 h at step_s = 1 s is "
                   "86,400 steps)")
      ->capture_default_str();
  command
      ->add_option("--controllers", options->controllers,
                   "Table II controllers that fly it in closed loop, comma-separated")
      ->delimiter(',')
      ->check(CLI::IsMember(table2_arm_names()))
      ->capture_default_str();
  command
      ->add_option(
          "--estimators", options->estimators,
          "Table I estimators run in every mode on the oracle flight's observations, comma-separated "
          "(the particle filter takes about 9 ms a step at 10,000 particles)")
      ->delimiter(',')
      ->check(CLI::IsMember(remote_estimator_labels()))
      ->capture_default_str();
  command->add_flag(
      "--steps-csv", options->steps_csv,
      "Also stream every estimator's estimate and covariance at every step to estimator_steps.csv");
  command->add_option("--out", options->out_dir, kOutputDirectoryHelp)
      ->type_name("DIR")
      ->capture_default_str();
  command->callback([options] { run_long_flight(*options); });
}

}  // namespace acda::app
