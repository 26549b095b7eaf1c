#include "acda/studies/solver_comparison.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_real_distribution.hpp>

#include "acda/control/dense_grid_optimizer.hpp"
#include "acda/control/optimizer_registry.hpp"
#include "acda/control/value_function.hpp"
#include "acda/error.hpp"
#include "acda/learning/fitter_registry.hpp"
#include "acda/learning/synthetic_samples.hpp"
#include "acda/model/angles.hpp"
#include "acda/sim/parallel.hpp"
#include "acda/studies/control_settings.hpp"

namespace acda::studies {

void SolverComparisonSettings::validate(const std::string& prefix) const {
  if (samples < 3)
    throw InvalidArgument(prefix + "samples", std::to_string(samples), "must be >= 3");
  if (repetitions < 1)
    throw InvalidArgument(prefix + "repetitions", std::to_string(repetitions), "must be >= 1");
  sim::resolve_jobs(jobs, prefix + "jobs");
  if (!(value_tolerance > 0.0 && value_tolerance < 1.0))
    // The command line's option is --value-tolerance; the field elsewhere is value_tolerance.
    throw InvalidArgument(prefix + (prefix == "--" ? "value-tolerance" : "value_tolerance"),
                          std::to_string(value_tolerance), "must be in (0, 1)");
}

std::vector<DataSetting> data_settings() {
  std::vector<DataSetting> settings;
  for (double noise : {0.0, 1.0, 2.0, 3.0, 4.0})
    settings.push_back({"noise " + std::to_string(static_cast<int>(noise)) + " dB", noise, 0.0});
  settings.push_back({"noise 2 dB + 10% outliers", 2.0, 0.1});
  return settings;
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

FitterRun run_fitter(const std::string& name, const DataSetting& data, const sim::Scenario& scenario,
                     const SolverComparisonSettings& settings, int repetition) {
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
  Rng rng = make_stream(static_cast<std::uint64_t>(repetition + 1), 77);
  const std::vector<learning::RssiSample> samples = learning::synthetic_samples(link, settings.samples, rng);
  learning::FitterRequest request;  // the fitters' own least squares: no prior
  request.setup = setup;
  request.window_length = static_cast<std::size_t>(std::max(settings.ceres_window, 3));
  auto fitter = learning::make_fitter(name, request, "fitter");
  FitterRun run;
  for (const learning::RssiSample& sample : samples) {
    const auto start = std::chrono::steady_clock::now();
    const learning::FitSummary summary = fitter->update(sample);
    run.seconds += seconds_since(start);
    run.iterations += summary.iterations;
    run.ill_conditioned_steps += summary.ill_conditioned_steps;
  }
  const learning::EnvironmentParameters& p = fitter->parameters();
  run.gain_max_error_dbi = std::abs(p.gain_max_dbi - truth.gain_max_dbi);
  run.gain_min_error_dbi = std::abs(p.gain_min_dbi - truth.gain_min_dbi);
  run.shift_error_rad =
      std::abs(model::angle_difference(p.environment_shift_rad, truth.environment_shift_rad));
  run.updates = fitter->totals().fits;
  run.failures = fitter->totals().failures;
  return run;
}

/// Random geometries of the two UAVs and the antenna (seeded): the value functions every optimiser sees,
/// drawn in one sequence so that value function r is the same whatever block of them a process runs.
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

/// Value functions [first, first + count) with their reference maxima, on `jobs` threads. A prepared value
/// refers to the RSSI model of `value`, which must outlive it.
struct ReferencedValues {
  std::vector<control::PreparedValue> values;
  std::vector<control::PolicyOptimizationSummary> references;
};
ReferencedValues referenced_values(const control::LookAheadValueFunction& value, double limit, int first,
                                   int count, int jobs) {
  const std::vector<control::ValueInputs> inputs = value_inputs(first + count);
  ReferencedValues referenced;
  for (int i = first; i < first + count; ++i)
    referenced.values.push_back(value.prepare(inputs[static_cast<std::size_t>(i)]));
  referenced.references.resize(static_cast<std::size_t>(count));
  sim::for_each_index(count, jobs, [&](int i) {
    control::DenseGridOptimizer reference(control::PolicyOptimizerOptions{1e-9, 30000},
                                          control::DenseGridOptions{20001, true});
    referenced.references[static_cast<std::size_t>(i)] =
        reference.maximize(referenced.values[static_cast<std::size_t>(i)].objective(), limit);
  });
  return referenced;
}

}  // namespace

SolverComparisonRuns run_solver_comparison(const sim::Scenario& scenario,
                                           const SolverComparisonSettings& settings, int first_repetition,
                                           int count, const sim::IndexProgress& progress) {
  SolverComparisonRuns runs;
  const std::vector<DataSetting> settings_of_data = data_settings();
  const std::vector<std::string> fitters = learning::fitter_registry().names();
  runs.fitters.assign(settings_of_data.size() * fitters.size(),
                      std::vector<FitterRun>(static_cast<std::size_t>(count)));
  const std::vector<std::string> optimizers = control::optimizer_registry().names();
  const int fitter_tasks = static_cast<int>(runs.fitters.size()) * count;
  const int total = fitter_tasks + static_cast<int>(optimizers.size()) * count;
  const auto told = [&](int offset) -> sim::IndexProgress {
    if (!progress)
      return {};
    return [&progress, offset, total](int completed, int) { progress(offset + completed, total); };
  };
  // Task i: fitter row i / count on repetition first_repetition + i % count, each writing its own slot.
  sim::for_each_index(
      static_cast<int>(runs.fitters.size()) * count, settings.jobs,
      [&](int i) {
        const auto row = static_cast<std::size_t>(i / count);
        const int r = i % count;
        runs.fitters[row][static_cast<std::size_t>(r)] =
            run_fitter(fitters[row % fitters.size()], settings_of_data[row / fitters.size()], scenario,
                       settings, first_repetition + r);
      },
      told(0));

  const double limit = scenario.uavs[0].antenna_max_rate_radps;
  const control::LookAheadValueFunction value(control::ValueFunctionOptions{}, fit_setup(scenario, 0).model,
                                              scenario.uavs[1].mobility);
  const ReferencedValues referenced = referenced_values(value, limit, first_repetition, count, settings.jobs);
  runs.optimizers.assign(optimizers.size(), std::vector<OptimizerCall>(static_cast<std::size_t>(count)));
  sim::for_each_index(
      static_cast<int>(optimizers.size()) * count, settings.jobs,
      [&](int i) {
        const auto o = static_cast<std::size_t>(i / count);
        const auto r = static_cast<std::size_t>(i % count);
        auto optimizer = control::make_optimizer(optimizers[o]);
        const auto start = std::chrono::steady_clock::now();
        const control::PolicyOptimizationSummary s =
            optimizer->maximize(referenced.values[r].objective(), limit, 0.0);
        OptimizerCall& call = runs.optimizers[o][r];
        call.seconds = seconds_since(start);
        call.evaluations = s.evaluations;
        call.rate_error_radps = std::abs(s.rate_radps - referenced.references[r].rate_radps);
        call.value_shortfall = std::max(referenced.references[r].value - s.value, 0.0);
        call.failed = s.termination == control::PolicyTermination::failed;
        const double reference = referenced.references[r].value;
        call.wrong_answer = !call.failed && call.value_shortfall >
                                                settings.value_tolerance * std::max(std::abs(reference), 1.0);
      },
      told(fitter_tasks));
  return runs;
}

SolverComparisonRuns merge_solver_comparison_runs(std::vector<SolverComparisonRuns> parts) {
  if (parts.empty())
    throw std::invalid_argument("merge_solver_comparison_runs: no parts");
  SolverComparisonRuns merged = std::move(parts.front());
  const auto append = [](auto& into, const auto& from) {
    if (into.size() != from.size())
      throw std::invalid_argument("merge_solver_comparison_runs: parts of different solvers");
    for (std::size_t row = 0; row < into.size(); ++row)
      into[row].insert(into[row].end(), from[row].begin(), from[row].end());
  };
  for (std::size_t p = 1; p < parts.size(); ++p) {
    append(merged.fitters, parts[p].fitters);
    append(merged.optimizers, parts[p].optimizers);
  }
  return merged;
}

std::vector<FitterRow> fitter_rows(const SolverComparisonRuns& runs, int samples) {
  const std::vector<DataSetting> settings_of_data = data_settings();
  const std::vector<std::string> fitters = learning::fitter_registry().names();
  std::vector<FitterRow> rows;
  for (std::size_t i = 0; i < runs.fitters.size(); ++i) {
    FitterRow row{fitters[i % fitters.size()], settings_of_data[i / fitters.size()].name};
    const double repetitions = static_cast<double>(runs.fitters[i].size());
    double seconds = 0.0;
    long iterations = 0;
    for (const FitterRun& run : runs.fitters[i]) {
      row.gain_max_error_dbi += run.gain_max_error_dbi / repetitions;
      row.gain_min_error_dbi += run.gain_min_error_dbi / repetitions;
      row.shift_error_rad += run.shift_error_rad / repetitions;
      seconds += run.seconds;
      iterations += run.iterations;
      row.updates += run.updates;
      row.failures += run.failures;
      row.ill_conditioned_steps += run.ill_conditioned_steps;
    }
    row.iterations_per_update = row.updates > 0 ? static_cast<double>(iterations) / row.updates : 0.0;
    row.time_per_update_us = 1e6 * seconds / (repetitions * samples);
    rows.push_back(row);
  }
  return rows;
}

std::vector<OptimizerRow> optimizer_rows(const SolverComparisonRuns& runs) {
  const std::vector<std::string> optimizers = control::optimizer_registry().names();
  std::vector<OptimizerRow> rows;
  for (std::size_t o = 0; o < runs.optimizers.size(); ++o) {
    OptimizerRow row{optimizers[o]};
    const double calls = static_cast<double>(runs.optimizers[o].size());
    double seconds = 0.0;
    long evaluations = 0;
    for (const OptimizerCall& call : runs.optimizers[o]) {
      row.mean_rate_error_radps += call.rate_error_radps / calls;
      row.max_rate_error_radps = std::max(row.max_rate_error_radps, call.rate_error_radps);
      row.mean_value_shortfall += call.value_shortfall / calls;
      seconds += call.seconds;
      evaluations += call.evaluations;
      row.failures += call.failed ? 1 : 0;
      row.wrong_answers += call.wrong_answer ? 1 : 0;
      ++row.calls;
    }
    row.evaluations_per_call = static_cast<double>(evaluations) / row.calls;
    row.time_per_call_us = 1e6 * seconds / row.calls;
    rows.push_back(row);
  }
  return rows;
}

PerformanceProfile optimizer_profile(const SolverComparisonRuns& runs) {
  std::vector<std::vector<double>> costs;
  for (const std::vector<OptimizerCall>& calls : runs.optimizers) {
    std::vector<double>& cost = costs.emplace_back();
    for (const OptimizerCall& call : calls)
      cost.push_back(call.failed || call.wrong_answer || call.evaluations < 1
                         ? std::numeric_limits<double>::infinity()
                         : static_cast<double>(call.evaluations));
  }
  return performance_profile(costs);
}

}  // namespace acda::studies
