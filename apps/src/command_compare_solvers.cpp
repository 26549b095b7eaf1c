// `acda compare-solvers`: the same data through every solver, written as fitters.csv, optimizers.csv and
// compare_solvers.md.
// - Fitters (Newton; Ceres with each loss): a stream of synthetic samples of UAV 1's link (its antenna in
//   the config is the truth; the own antenna sweeps +-0.5 rad across its beam,
//   learning/synthetic_samples.hpp) at RSSI noise 0..4 dB and at 2 dB with 10 % outliers of +-15 dB; per
//   setting the same seeds for all fitters. Error against truth of the final estimate, iterations per update,
//   time per update, failures.
// - Policy optimisers (every NLopt algorithm; golden section, dense grid): the value function of eq. (25)
//   (MPCM 3x3) on random geometries, against a reference maximiser (a 20001-point grid refined by golden
//   section); rate error, value shortfall, evaluations and time per call, failures.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_real_distribution.hpp>

#include "acda/control/dense_grid_optimizer.hpp"
#include "acda/control/value_function.hpp"
#include "acda/error.hpp"
#include "acda/learning/synthetic_samples.hpp"
#include "acda/model/angles.hpp"
#include "commands.hpp"
#include "config_file.hpp"
#include "control_arms.hpp"
#include "output_files.hpp"
#include "output_number.hpp"

namespace acda::app {
namespace {

struct CompareSolversOptions {
  std::string config_file;
  std::string out_dir = "out/compare-solvers";
  int samples = 60;      // per fitter run
  int repetitions = 20;  // seeds per setting (fitters) / value functions (optimisers)
};

struct DataSetting {
  std::string name;
  double noise_db;
  double outlier_probability;
};

std::vector<DataSetting> data_settings() {
  std::vector<DataSetting> settings;
  for (double noise : {0.0, 1.0, 2.0, 3.0, 4.0})
    settings.push_back({"noise " + number_text(noise) + " dB", noise, 0.0});
  settings.push_back({"noise 2 dB + 10% outliers", 2.0, 0.1});
  return settings;
}

struct FitterRow {
  std::string fitter, data;
  double gain_max_error_dbi = 0.0, gain_min_error_dbi = 0.0,
         shift_error_rad = 0.0;  // mean |estimate - truth|
  double iterations_per_update = 0.0, time_per_update_us = 0.0;
  long updates = 0, failures = 0, ill_conditioned_steps = 0;
};

FitterRow compare_fitter(const std::string& name, const DataSetting& data, const sim::Scenario& scenario,
                         const CompareSolversOptions& options, int ceres_window) {
  FitterRow row{name, data.name};
  const model::AntennaInEnvironment& own = scenario.uavs[0].antenna;
  const learning::EnvironmentParameters truth{own.pattern.gain_max_dbi, own.pattern.gain_min_dbi,
                                              own.environment_shift_rad};
  learning::SyntheticLinkOptions link =
      learning::same_type_link(truth, scenario.uavs[1].antenna.environment_shift_rad);
  link.link = scenario.link;
  link.rssi_noise_sigma_db = data.noise_db;
  link.outlier_probability = data.outlier_probability;
  learning::FitSetup setup;
  setup.model = learning::rssi_model_of(link, learning::RemoteAntennaModel::same_type);
  setup.rssi_noise_sigma_db = std::max(data.noise_db, 0.5);
  double seconds = 0.0;
  long iterations = 0;
  for (int r = 0; r < options.repetitions; ++r) {
    Rng rng = make_stream(static_cast<std::uint64_t>(r + 1), 77);
    const std::vector<learning::RssiSample> samples = learning::synthetic_samples(link, options.samples, rng);
    auto fitter = make_fitter(name, setup, ceres_window);
    for (const learning::RssiSample& sample : samples) {
      const auto start = std::chrono::steady_clock::now();
      const learning::FitSummary summary = fitter->update(sample);
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      iterations += summary.iterations;
      row.ill_conditioned_steps += summary.ill_conditioned_steps;
    }
    const learning::EnvironmentParameters& p = fitter->parameters();
    row.gain_max_error_dbi += std::abs(p.gain_max_dbi - truth.gain_max_dbi) / options.repetitions;
    row.gain_min_error_dbi += std::abs(p.gain_min_dbi - truth.gain_min_dbi) / options.repetitions;
    row.shift_error_rad +=
        std::abs(model::angle_difference(p.environment_shift_rad, truth.environment_shift_rad)) /
        options.repetitions;
    row.updates += fitter->totals().fits;
    row.failures += fitter->totals().failures;
  }
  const long calls = static_cast<long>(options.repetitions) * options.samples;
  row.iterations_per_update = row.updates > 0 ? static_cast<double>(iterations) / row.updates : 0.0;
  row.time_per_update_us = 1e6 * seconds / calls;
  return row;
}

struct OptimizerRow {
  std::string optimizer;
  double mean_rate_error_radps = 0.0, max_rate_error_radps = 0.0, mean_value_shortfall = 0.0;
  double evaluations_per_call = 0.0, time_per_call_us = 0.0;
  int failures = 0, calls = 0;
};

/// Random geometries of the two UAVs and the antenna (seeded): the value functions every optimiser sees.
std::vector<control::ValueInputs> value_inputs(int count) {
  Rng rng = make_stream(2020, 5);
  boost::random::uniform_real_distribution<double> angle(-model::kPi, model::kPi), range(20.0, 300.0),
      speed(10.0, 15.0);
  boost::random::normal_distribution<double> curvature(0.0, 0.01);
  std::vector<control::ValueInputs> inputs;
  for (int i = 0; i < count; ++i) {
    control::ValueInputs in;
    const double bearing = angle(rng), distance = range(rng);
    in.local_state = model::UavState(0.0, 0.0, angle(rng));
    in.local_maneuver = {speed(rng), curvature(rng)};
    in.remote_state = model::UavState(distance * std::cos(bearing), distance * std::sin(bearing), angle(rng));
    in.remote_maneuver = {speed(rng), curvature(rng)};
    in.own_parameters = {13.0, -10.0, 0.3};
    in.local_antenna_heading_rad = bearing + 0.3 + 0.4 * angle(rng) / model::kPi;  // within 0.4 rad of gamma
    inputs.push_back(in);
  }
  return inputs;
}

std::vector<OptimizerRow> compare_optimizers(const sim::Scenario& scenario,
                                             const CompareSolversOptions& options) {
  const double limit = scenario.uavs[0].antenna_max_rate_radps;
  const control::LookAheadValueFunction value(control::ValueFunctionOptions{}, fit_setup(scenario, 0).model,
                                              scenario.uavs[1].mobility);
  std::vector<control::PreparedValue> values;
  std::vector<control::PolicyOptimizationSummary> references;
  control::DenseGridOptimizer reference(control::PolicyOptimizerOptions{1e-9, 30000},
                                        control::DenseGridOptions{20001, true});
  for (const control::ValueInputs& in : value_inputs(options.repetitions)) {
    values.push_back(value.prepare(in));
    references.push_back(reference.maximize(values.back().objective(), limit));
  }
  std::vector<OptimizerRow> rows;
  for (const std::string& name : optimizer_names()) {
    OptimizerRow row{name};
    auto optimizer = make_optimizer(name);
    double seconds = 0.0;
    long evaluations = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
      const auto start = std::chrono::steady_clock::now();
      const control::PolicyOptimizationSummary s = optimizer->maximize(values[i].objective(), limit, 0.0);
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      evaluations += s.evaluations;
      const double error = std::abs(s.rate_radps - references[i].rate_radps);
      row.mean_rate_error_radps += error / static_cast<double>(values.size());
      row.max_rate_error_radps = std::max(row.max_rate_error_radps, error);
      row.mean_value_shortfall +=
          std::max(references[i].value - s.value, 0.0) / static_cast<double>(values.size());
      row.failures += s.termination == control::PolicyTermination::failed ? 1 : 0;
      ++row.calls;
    }
    row.evaluations_per_call = static_cast<double>(evaluations) / row.calls;
    row.time_per_call_us = 1e6 * seconds / row.calls;
    rows.push_back(row);
  }
  return rows;
}

std::string fitters_csv(const std::vector<FitterRow>& rows) {
  std::ostringstream csv;
  csv << "fitter,data,gain_max_error_dbi,gain_min_error_dbi,environment_shift_error_rad,iterations_per_"
         "update,"
         "time_per_update_us,updates,failures,ill_conditioned_steps\n";
  for (const FitterRow& r : rows)
    csv << r.fitter << ',' << r.data << ',' << number_text(r.gain_max_error_dbi) << ','
        << number_text(r.gain_min_error_dbi) << ',' << number_text(r.shift_error_rad) << ','
        << number_text(r.iterations_per_update) << ',' << number_text(r.time_per_update_us) << ','
        << r.updates << ',' << r.failures << ',' << r.ill_conditioned_steps << '\n';
  return csv.str();
}

std::string optimizers_csv(const std::vector<OptimizerRow>& rows) {
  std::ostringstream csv;
  csv << "optimizer,calls,mean_rate_error_radps,max_rate_error_radps,mean_value_shortfall,evaluations_per_"
         "call,"
         "time_per_call_us,failures\n";
  for (const OptimizerRow& r : rows)
    csv << r.optimizer << ',' << r.calls << ',' << number_text(r.mean_rate_error_radps) << ','
        << number_text(r.max_rate_error_radps) << ',' << number_text(r.mean_value_shortfall) << ','
        << number_text(r.evaluations_per_call) << ',' << number_text(r.time_per_call_us) << ',' << r.failures
        << '\n';
  return csv.str();
}

std::string markdown(const std::vector<FitterRow>& fitters, const std::vector<OptimizerRow>& optimizers,
                     const CompareSolversOptions& options) {
  std::ostringstream md;
  char line[256];
  md << "# Solver comparison\n\n## Environment fitters\n\n"
     << options.repetitions << " seeds x " << options.samples
     << " samples per setting (UAV 1's antenna as the truth; the antenna sweeps across its beam). Errors: "
        "mean "
        "|final estimate - truth|.\n\n| fitter | data | G_max (dB) | G_min (dB) | theta_env (rad) | "
        "iterations / "
        "update | us / update | failures |\n|---|---|---|---|---|---|---|---|\n";
  for (const FitterRow& r : fitters) {
    std::snprintf(line, sizeof line, "| %s | %s | %.3g | %.3g | %.3g | %.2f | %.1f | %ld |\n",
                  r.fitter.c_str(), r.data.c_str(), r.gain_max_error_dbi, r.gain_min_error_dbi,
                  r.shift_error_rad, r.iterations_per_update, r.time_per_update_us, r.failures);
    md << line;
  }
  md << "\n## Policy optimisers\n\n"
     << options.repetitions
     << " value functions of eq. (25) (MPCM 3x3, N = 5) on random geometries, against a 20001-point grid "
        "refined "
        "by golden section.\n\n| optimiser | mean rate error (rad/s) | max rate error (rad/s) | mean value "
        "shortfall | evaluations / call | us / call | failures |\n|---|---|---|---|---|---|---|\n";
  for (const OptimizerRow& r : optimizers) {
    std::snprintf(line, sizeof line, "| %s | %.2e | %.2e | %.2e | %.1f | %.1f | %d |\n", r.optimizer.c_str(),
                  r.mean_rate_error_radps, r.max_rate_error_radps, r.mean_value_shortfall,
                  r.evaluations_per_call, r.time_per_call_us, r.failures);
    md << line;
  }
  return md.str();
}

void run_compare_solvers(const CompareSolversOptions& options) {
  if (options.samples < 3)
    throw InvalidArgument("--samples", std::to_string(options.samples), "must be >= 3");
  if (options.repetitions < 1)
    throw InvalidArgument("--repetitions", std::to_string(options.repetitions), "must be >= 1");
  const Config config = load_config_or_defaults(options.config_file);
  std::vector<FitterRow> fitters;
  for (const DataSetting& data : data_settings())
    for (const std::string& name : fitter_names())
      fitters.push_back(compare_fitter(name, data, config.scenario, options, config.control.ceres_window));
  const std::vector<OptimizerRow> optimizers = compare_optimizers(config.scenario, options);
  const std::string md = markdown(fitters, optimizers, options);
  write_output_files(options.out_dir, "--out",
                     {{"fitters.csv", fitters_csv(fitters)},
                      {"optimizers.csv", optimizers_csv(optimizers)},
                      {"compare_solvers.md", md}});
  std::cout << md << "-> " << options.out_dir << "/{fitters.csv,optimizers.csv,compare_solvers.md}\n";
}

}  // namespace

void add_compare_solvers_command(CLI::App& app) {
  auto options = std::make_shared<CompareSolversOptions>();
  CLI::App* command = app.add_subcommand(
      "compare-solvers",
      "Every environment fitter at RSSI noise 0-4 dB and with outliers, every policy optimiser on the value "
      "function of eq. (25); write fitters.csv, optimizers.csv and compare_solvers.md");
  add_config_option(*command, options->config_file);
  command->add_option("--samples", options->samples, "Samples per fitter run, >= 3")->capture_default_str();
  command
      ->add_option("--repetitions", options->repetitions, "Seeds per data setting and value functions, >= 1")
      ->capture_default_str();
  command->add_option("--out", options->out_dir, "Output directory (created if missing)")
      ->type_name("DIR")
      ->capture_default_str();
  command->callback([options] { run_compare_solvers(*options); });
}

}  // namespace acda::app
