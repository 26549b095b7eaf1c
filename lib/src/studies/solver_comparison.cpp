#include "acda/studies/solver_comparison.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "acda/control/optimizer_registry.hpp"
#include "acda/error.hpp"
#include "acda/learning/fitter_registry.hpp"
#include "acda/learning/identifiability.hpp"
#include "acda/learning/least_squares_minimum.hpp"
#include "acda/learning/synthetic_samples.hpp"
#include "acda/model/angles.hpp"
#include "acda/sim/parallel.hpp"
#include "acda/studies/control_settings.hpp"
#include "acda/uq/backend_registry.hpp"

namespace acda::studies {

void SolverComparisonSettings::validate(const std::string& prefix) const {
  // The command line's options are spelled with '-', the fields elsewhere with '_'.
  const auto name = [&](std::string field) {
    if (prefix == "--")
      std::replace(field.begin(), field.end(), '_', '-');
    return prefix + field;
  };
  if (samples < 3)
    throw InvalidArgument(name("samples"), std::to_string(samples), "must be >= 3");
  if (repetitions < 1)
    throw InvalidArgument(name("repetitions"), std::to_string(repetitions), "must be >= 1");
  sim::resolve_jobs(jobs, name("jobs"));
  if (!(value_tolerance > 0.0 && value_tolerance < 1.0))
    throw InvalidArgument(name("value_tolerance"), std::to_string(value_tolerance), "must be in (0, 1)");
  if (!(fit_tolerance_db > 0.0 && std::isfinite(fit_tolerance_db)))
    throw InvalidArgument(name("fit_tolerance_db"), std::to_string(fit_tolerance_db), "must be > 0");
  if (look_ahead_steps.empty() || backends.empty() || start_fractions.empty())
    throw InvalidArgument(name(look_ahead_steps.empty() ? "look_ahead_steps"
                               : backends.empty()       ? "backends"
                                                        : "start_fractions"),
                          "empty", "must name at least one");
  for (int steps : look_ahead_steps)
    if (steps < 1 || steps > 50)
      throw InvalidArgument(name("look_ahead_steps"), std::to_string(steps), "each must be in [1, 50]");
  for (const std::string& backend : backends)
    uq::make_backend(backend, {.size = 3, .seed = 1, .dimension = 2}, name("backends"));
  for (double fraction : start_fractions)
    if (!(fraction >= -1.0 && fraction <= 1.0))
      throw InvalidArgument(name("start_fractions"), std::to_string(fraction), "each must be in [-1, 1]");
  if (!reference_check.empty())
    control::make_optimizer(reference_check, {}, name("reference_check"));
}

std::vector<PolicyProblemSet> SolverComparisonSettings::problem_sets() const {
  return policy_problem_sets(look_ahead_steps, backends);
}

std::vector<DataSetting> data_settings() {
  std::vector<DataSetting> settings;
  for (double noise : {0.0, 1.0, 2.0, 3.0, 4.0})
    settings.push_back({"noise " + std::to_string(static_cast<int>(noise)) + " dB", noise, 0.0});
  settings.push_back({"noise 2 dB + 10% outliers", 2.0, 0.1});
  settings.push_back({"noise 2 dB; sweep 0.1 rad", 2.0, 0.0, 0.1, true});
  settings.push_back({"noise 2 dB; steady at the line of sight", 2.0, 0.0, 0.0, false});
  settings.push_back({"noise 2 dB; steady at the optimum", 2.0, 0.0, 0.0, true});
  return settings;
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

ParameterErrors errors_between(const learning::EnvironmentParameters& a,
                               const learning::EnvironmentParameters& b) {
  return {std::abs(a.gain_max_dbi - b.gain_max_dbi), std::abs(a.gain_min_dbi - b.gain_min_dbi),
          std::abs(model::angle_difference(a.environment_shift_rad, b.environment_shift_rad))};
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
  link.sweep_amplitude_rad = data.sweep_amplitude_rad;
  link.aim_offset_rad = data.aim_at_optimum ? truth.environment_shift_rad : 0.0;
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
  run.error = errors_between(p, truth);
  run.updates = fitter->totals().fits;
  run.failures = fitter->totals().failures;
  // The last window's own problem: its global least-squares minimum, and how well the data identify.
  const std::span<const learning::PreparedSample> window = fitter->window();
  const learning::LeastSquaresMinimum minimum =
      learning::least_squares_minimum(setup.model, window, setup.bounds);
  run.estimator_error = errors_between(minimum.parameters, truth);
  run.solver_error = errors_between(p, minimum.parameters);
  run.solved = learning::rms_residual_db(setup.model, p, window) <=
               minimum.rms_residual_db + settings.fit_tolerance_db;
  const double runner_up_rms = std::sqrt(minimum.runner_up_cost_db2 / static_cast<double>(window.size()));
  run.ambiguous = runner_up_rms <= minimum.rms_residual_db + settings.fit_tolerance_db;
  run.reciprocal_condition =
      learning::assess_identifiability(setup.model, truth, window, setup.rssi_noise_sigma_db)
          .reciprocal_condition;
  return run;
}

/// The value functions of every problem set for problems [first, first + count), with their references,
/// on `jobs` threads. A prepared value refers to its set's value function, which must outlive it.
struct ReferencedProblems {
  std::vector<control::LookAheadValueFunction> functions;   ///< [set]
  std::vector<std::vector<control::PreparedValue>> values;  ///< [set][problem]
  std::vector<std::vector<PolicyReference>> references;     ///< [set][problem]
};
ReferencedProblems referenced_problems(const sim::Scenario& scenario,
                                       const SolverComparisonSettings& settings,
                                       const std::vector<PolicyProblemSet>& sets, int first, int count) {
  ReferencedProblems problems;
  problems.functions.reserve(sets.size());  // the prepared values refer to them: no reallocation
  std::vector<std::vector<control::ValueInputs>> inputs;
  for (const PolicyProblemSource source :
       {PolicyProblemSource::kRandomGeometry, PolicyProblemSource::kStudyFlight})
    inputs.push_back(policy_problem_inputs(scenario, source, first, count));
  for (const PolicyProblemSet& set : sets) {
    problems.functions.push_back(policy_value_function(scenario, set));
    std::vector<control::PreparedValue>& values = problems.values.emplace_back();
    for (const control::ValueInputs& in : inputs[static_cast<std::size_t>(set.source)])
      values.push_back(problems.functions.back().prepare(in));
  }
  problems.references.assign(sets.size(), std::vector<PolicyReference>(static_cast<std::size_t>(count)));
  const double limit = scenario.uavs[0].antenna_max_rate_radps;
  const ReferenceOptions options{.check_optimizer = settings.reference_check,
                                 .tolerance = settings.value_tolerance};
  sim::for_each_index(static_cast<int>(sets.size()) * count, settings.jobs, [&](int i) {
    const auto s = static_cast<std::size_t>(i / count), r = static_cast<std::size_t>(i % count);
    problems.references[s][r] = verified_reference(problems.values[s][r].objective(), limit, options);
  });
  return problems;
}

OptimizerCall call_optimizer(const std::string& name, const control::PreparedValue& value,
                             const PolicyReference& reference, double limit, double start,
                             double value_tolerance) {
  auto optimizer = control::make_optimizer(name);
  const auto clock = std::chrono::steady_clock::now();
  const control::PolicyOptimizationSummary s = optimizer->maximize(value.objective(), limit, start);
  OptimizerCall call;
  call.seconds = seconds_since(clock);
  call.evaluations = s.evaluations;
  call.rate_error_radps = std::abs(s.rate_radps - reference.rate_radps);
  call.value_shortfall = std::max(reference.value - s.value, 0.0);
  call.failed = s.termination == control::PolicyTermination::failed;
  call.wrong_answer =
      !call.failed && call.value_shortfall > value_tolerance * std::max(std::abs(reference.value), 1.0);
  return call;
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
  const std::vector<PolicyProblemSet> sets = settings.problem_sets();
  for (const PolicyProblemSet& set : sets)
    runs.problem_sets.push_back(set.name());
  runs.starts = static_cast<int>(settings.start_fractions.size());
  runs.optimizers.assign(optimizers.size() * sets.size() * settings.start_fractions.size(),
                         std::vector<OptimizerCall>(static_cast<std::size_t>(count)));
  const int fitter_tasks = static_cast<int>(runs.fitters.size()) * count;
  const int total = fitter_tasks + static_cast<int>(runs.optimizers.size()) * count;
  const auto told = [&](int offset) -> sim::IndexProgress {
    if (!progress)
      return {};
    return [&progress, offset, total](int completed, int) { progress(offset + completed, total); };
  };
  // Task i: fitter row i / count on repetition first_repetition + i % count, each writing its own slot.
  sim::for_each_index(
      fitter_tasks, settings.jobs,
      [&](int i) {
        const auto row = static_cast<std::size_t>(i / count);
        const int r = i % count;
        runs.fitters[row][static_cast<std::size_t>(r)] =
            run_fitter(fitters[row % fitters.size()], settings_of_data[row / fitters.size()], scenario,
                       settings, first_repetition + r);
      },
      told(0));

  const double limit = scenario.uavs[0].antenna_max_rate_radps;
  const ReferencedProblems problems = referenced_problems(scenario, settings, sets, first_repetition, count);
  runs.references = problems.references;
  // Task i: row i / count of runs.optimizers (optimiser, set, start), problem i % count.
  sim::for_each_index(
      static_cast<int>(runs.optimizers.size()) * count, settings.jobs,
      [&](int i) {
        const auto row = static_cast<std::size_t>(i / count), r = static_cast<std::size_t>(i % count);
        const std::size_t t = row % settings.start_fractions.size();
        const std::size_t s = (row / settings.start_fractions.size()) % sets.size();
        const std::size_t o = row / (settings.start_fractions.size() * sets.size());
        runs.optimizers[row][r] =
            call_optimizer(optimizers[o], problems.values[s][r], problems.references[s][r], limit,
                           settings.start_fractions[t] * limit, settings.value_tolerance);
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
    if (parts[p].problem_sets != merged.problem_sets || parts[p].starts != merged.starts)
      throw std::invalid_argument("merge_solver_comparison_runs: parts of different problem sets");
    append(merged.fitters, parts[p].fitters);
    append(merged.references, parts[p].references);
    append(merged.optimizers, parts[p].optimizers);
  }
  return merged;
}

namespace {

void add_errors(ParameterErrors& into, const ParameterErrors& e, double weight) {
  into.gain_max_dbi += e.gain_max_dbi * weight;
  into.gain_min_dbi += e.gain_min_dbi * weight;
  into.shift_rad += e.shift_rad * weight;
}

double median(std::vector<double> values) {
  if (values.empty())
    return 0.0;
  const std::size_t half = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(half), values.end());
  if (values.size() % 2 == 1)
    return values[half];
  const double upper = values[half];
  return 0.5 *
         (upper + *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(half)));
}

/// One optimiser's row over `calls`.
OptimizerRow optimizer_row(std::string optimizer, std::string problems,
                           const std::vector<const OptimizerCall*>& calls) {
  OptimizerRow row;
  row.optimizer = std::move(optimizer);
  row.problems = std::move(problems);
  const double n = static_cast<double>(calls.size());
  double seconds = 0.0;
  long evaluations = 0;
  for (const OptimizerCall* call : calls) {
    row.mean_rate_error_radps += call->rate_error_radps / n;
    row.max_rate_error_radps = std::max(row.max_rate_error_radps, call->rate_error_radps);
    row.mean_value_shortfall += call->value_shortfall / n;
    seconds += call->seconds;
    evaluations += call->evaluations;
    row.failures += call->failed ? 1 : 0;
    row.wrong_answers += call->wrong_answer ? 1 : 0;
    ++row.calls;
  }
  row.evaluations_per_call = row.calls > 0 ? static_cast<double>(evaluations) / row.calls : 0.0;
  row.time_per_call_us = row.calls > 0 ? 1e6 * seconds / row.calls : 0.0;
  return row;
}

/// The calls of optimiser o over the problem sets `sets` (every start, every problem), in order.
std::vector<const OptimizerCall*> calls_of(const SolverComparisonRuns& runs, std::size_t o,
                                           const std::vector<std::size_t>& sets) {
  std::vector<const OptimizerCall*> calls;
  for (std::size_t s : sets)
    for (std::size_t t = 0; t < static_cast<std::size_t>(runs.starts); ++t)
      for (const OptimizerCall& call : runs.optimizers[runs.optimizer_call_index(o, s, t)])
        calls.push_back(&call);
  return calls;
}

std::vector<std::size_t> every_set(const SolverComparisonRuns& runs) {
  std::vector<std::size_t> sets(runs.problem_sets.size());
  for (std::size_t s = 0; s < sets.size(); ++s)
    sets[s] = s;
  return sets;
}

std::size_t optimizer_count(const SolverComparisonRuns& runs) {
  const std::size_t per_optimizer = runs.problem_sets.size() * static_cast<std::size_t>(runs.starts);
  return per_optimizer > 0 ? runs.optimizers.size() / per_optimizer : 0;
}

/// [optimiser][call]: the evaluations of each call that solved its problem, +inf for the others.
std::vector<std::vector<double>> optimizer_costs(const SolverComparisonRuns& runs) {
  std::vector<std::vector<double>> costs;
  for (std::size_t o = 0; o < optimizer_count(runs); ++o) {
    std::vector<double>& cost = costs.emplace_back();
    for (const OptimizerCall* call : calls_of(runs, o, every_set(runs)))
      cost.push_back(call->failed || call->wrong_answer || call->evaluations < 1
                         ? std::numeric_limits<double>::infinity()
                         : static_cast<double>(call->evaluations));
  }
  return costs;
}

/// [fitter][data setting x repetition]: the back-end iterations of each run that solved, +inf otherwise.
std::vector<std::vector<double>> fitter_costs(const SolverComparisonRuns& runs) {
  const std::size_t fitters = learning::fitter_registry().names().size();
  std::vector<std::vector<double>> costs(fitters);
  for (std::size_t i = 0; i < runs.fitters.size(); ++i)
    for (const FitterRun& run : runs.fitters[i])
      costs[i % fitters].push_back(run.solved ? std::max(static_cast<double>(run.iterations), 1.0)
                                              : std::numeric_limits<double>::infinity());
  return costs;
}

}  // namespace

std::vector<FitterRow> fitter_rows(const SolverComparisonRuns& runs, int samples) {
  const std::vector<DataSetting> settings_of_data = data_settings();
  const std::vector<std::string> fitters = learning::fitter_registry().names();
  std::vector<FitterRow> rows;
  for (std::size_t i = 0; i < runs.fitters.size(); ++i) {
    FitterRow row;
    row.fitter = fitters[i % fitters.size()];
    row.data = settings_of_data[i / fitters.size()].name;
    const double repetitions = static_cast<double>(runs.fitters[i].size());
    double seconds = 0.0;
    long iterations = 0;
    std::vector<double> conditions;
    for (const FitterRun& run : runs.fitters[i]) {
      row.gain_max_error_dbi += run.error.gain_max_dbi / repetitions;
      row.gain_min_error_dbi += run.error.gain_min_dbi / repetitions;
      row.shift_error_rad += run.error.shift_rad / repetitions;
      add_errors(row.estimator_error, run.estimator_error, 1.0 / repetitions);
      add_errors(row.solver_error, run.solver_error, 1.0 / repetitions);
      conditions.push_back(run.reciprocal_condition);
      seconds += run.seconds;
      iterations += run.iterations;
      row.updates += run.updates;
      row.failures += run.failures;
      row.ill_conditioned_steps += run.ill_conditioned_steps;
      ++row.runs;
      row.solved += run.solved ? 1 : 0;
      row.ambiguous += run.ambiguous ? 1 : 0;
    }
    row.median_reciprocal_condition = median(conditions);
    row.iterations_per_update = row.updates > 0 ? static_cast<double>(iterations) / row.updates : 0.0;
    row.time_per_update_us = 1e6 * seconds / (repetitions * samples);
    rows.push_back(row);
  }
  return rows;
}

std::vector<OptimizerRow> optimizer_rows(const SolverComparisonRuns& runs) {
  const std::vector<std::string> optimizers = control::optimizer_registry().names();
  std::vector<OptimizerRow> rows;
  for (std::size_t o = 0; o < optimizer_count(runs); ++o)
    rows.push_back(optimizer_row(optimizers[o], "all", calls_of(runs, o, every_set(runs))));
  return rows;
}

std::vector<OptimizerRow> optimizer_rows_by_set(const SolverComparisonRuns& runs) {
  const std::vector<std::string> optimizers = control::optimizer_registry().names();
  std::vector<OptimizerRow> rows;
  for (std::size_t s = 0; s < runs.problem_sets.size(); ++s)
    for (std::size_t o = 0; o < optimizer_count(runs); ++o)
      rows.push_back(optimizer_row(optimizers[o], runs.problem_sets[s], calls_of(runs, o, {s})));
  return rows;
}

PerformanceProfile optimizer_profile(const SolverComparisonRuns& runs) {
  return performance_profile(optimizer_costs(runs));
}

DataProfile optimizer_data_profile(const SolverComparisonRuns& runs) {
  const std::vector<std::vector<double>> costs = optimizer_costs(runs);
  return data_profile(costs, std::vector<int>(costs.front().size(), 1));
}

PerformanceProfile fitter_profile(const SolverComparisonRuns& runs) {
  return performance_profile(fitter_costs(runs));
}

DataProfile fitter_data_profile(const SolverComparisonRuns& runs) {
  const std::vector<std::vector<double>> costs = fitter_costs(runs);
  return data_profile(costs, std::vector<int>(costs.front().size(), 3));
}

}  // namespace acda::studies
