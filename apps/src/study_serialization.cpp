#include "study_serialization.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

#include <nlohmann/json.hpp>

namespace acda::app {

namespace {

using nlohmann::json;

std::uint64_t bits(double value) {
  return std::bit_cast<std::uint64_t>(value);
}

double from_bits(const json& value) {
  return std::bit_cast<double>(value.get<std::uint64_t>());
}

json doubles(const std::vector<double>& values) {
  json array = json::array();
  for (double v : values)
    array.push_back(bits(v));
  return array;
}

std::vector<double> doubles_from(const json& array) {
  std::vector<double> values;
  for (const json& v : array)
    values.push_back(from_bits(v));
  return values;
}

json metrics_json(const sim::RealizationMetrics& m) {
  return {bits(m.rssi_true_mean_dbm),
          bits(m.rssi_measured_mean_dbm[0]),
          bits(m.rssi_measured_mean_dbm[1]),
          bits(m.antenna_error_mean_abs_rad[0]),
          bits(m.antenna_error_mean_abs_rad[1]),
          m.gps_available_steps[0],
          m.gps_available_steps[1],
          m.steps};
}

sim::RealizationMetrics metrics_from(const json& j) {
  sim::RealizationMetrics m;
  m.rssi_true_mean_dbm = from_bits(j[0]);
  m.rssi_measured_mean_dbm = {from_bits(j[1]), from_bits(j[2])};
  m.antenna_error_mean_abs_rad = {from_bits(j[3]), from_bits(j[4])};
  m.gps_available_steps = {j[5].get<int>(), j[6].get<int>()};
  m.steps = j[7].get<int>();
  return m;
}

/// The doubles of an IntentionEstimate, in one order for writing and reading (the optional as NaN).
template <class Estimate, class Visit>
void visit_doubles(Estimate& e, Visit&& visit) {
  visit(e.speed_mean_mps);
  visit(e.speed_variance);
  visit(e.speed_min_mps);
  visit(e.speed_max_mps);
  visit(e.curvature_mean_per_m);
  visit(e.curvature_variance);
  visit(e.switch_rate_per_s);
  visit(e.mean_duration_s);
}

template <class Estimate, class Visit>
void visit_counts(Estimate& e, Visit&& visit) {
  visit(e.speed_samples);
  visit(e.curvature_samples);
  visit(e.completed_maneuvers);
  visit(e.rejected_samples);
  visit(e.missing_steps);
}

/// The doubles of a FitterRun, in one order for writing and reading.
template <class Run, class Visit>
void visit_fitter_doubles(Run& r, Visit&& visit) {
  for (auto* errors : {&r.error, &r.estimator_error, &r.solver_error}) {
    visit(errors->gain_max_dbi);
    visit(errors->gain_min_dbi);
    visit(errors->shift_rad);
  }
  visit(r.reciprocal_condition);
  visit(r.seconds);
}

json fitter_run_json(const studies::FitterRun& r) {
  json values = json::array();
  visit_fitter_doubles(r, [&](double v) { values.push_back(bits(v)); });
  for (long n : {r.iterations, r.updates, r.failures, r.ill_conditioned_steps})
    values.push_back(n);
  values.push_back(r.solved);
  values.push_back(r.ambiguous);
  return values;
}

studies::FitterRun fitter_run_from(const json& j) {
  studies::FitterRun r;
  std::size_t i = 0;
  visit_fitter_doubles(r, [&](double& v) { v = from_bits(j[i++]); });
  for (long* n : {&r.iterations, &r.updates, &r.failures, &r.ill_conditioned_steps})
    *n = j[i++].get<long>();
  r.solved = j[i++].get<bool>();
  r.ambiguous = j[i].get<bool>();
  return r;
}

json reference_json(const studies::PolicyReference& r) {
  return {bits(r.rate_radps),       bits(r.value),       bits(r.grid_rate_radps), bits(r.grid_value),
          bits(r.check_rate_radps), bits(r.check_value), r.local_maxima,          r.verified};
}

studies::PolicyReference reference_from(const json& j) {
  return {from_bits(j[0]), from_bits(j[1]), from_bits(j[2]), from_bits(j[3]),
          from_bits(j[4]), from_bits(j[5]), j[6].get<int>(), j[7].get<bool>()};
}

json optimizer_call_json(const studies::OptimizerCall& c) {
  return {bits(c.rate_error_radps),
          bits(c.value_shortfall),
          bits(c.seconds),
          c.evaluations,
          c.failed,
          c.wrong_answer};
}

studies::OptimizerCall optimizer_call_from(const json& j) {
  return {from_bits(j[0]),  from_bits(j[1]),  from_bits(j[2]),
          j[3].get<long>(), j[4].get<bool>(), j[5].get<bool>()};
}

/// A table [row][repetition] of runs, each run through `run_json` / `run_from`.
template <class Run, class RunJson>
json runs_json(const std::vector<std::vector<Run>>& table, RunJson run_json) {
  json rows = json::array();
  for (const std::vector<Run>& row : table) {
    json runs = json::array();
    for (const Run& run : row)
      runs.push_back(run_json(run));
    rows.push_back(runs);
  }
  return rows;
}

template <class Run, class RunFrom>
std::vector<std::vector<Run>> runs_from(const json& rows, RunFrom run_from) {
  std::vector<std::vector<Run>> table;
  for (const json& runs : rows) {
    table.emplace_back();
    for (const json& run : runs)
      table.back().push_back(run_from(run));
  }
  return table;
}

}  // namespace

std::string to_text(const sim::EstimationStudyResult& result) {
  json rows = json::array();
  for (const sim::EstimationRow& row : result.rows)
    rows.push_back({row.key.estimator, static_cast<int>(row.key.mode), row.description,
                    bits(row.worst_relative_error), row.diverged_realizations, bits(row.seconds_per_step)});
  json errors = json::array();
  for (const auto& row_errors : result.errors_m)
    errors.push_back(doubles(row_errors));
  return json{{"seeds", result.seeds}, {"rows", rows}, {"errors", errors}, {"time", bits(result.time_s)}}
      .dump();
}

sim::EstimationStudyResult estimation_from_text(const std::string& text) {
  const json j = json::parse(text);
  sim::EstimationStudyResult result;
  result.seeds = j["seeds"].get<std::vector<std::uint64_t>>();
  for (const json& row : j["rows"]) {
    sim::EstimationRow r;
    r.key = {row[0].get<std::string>(), static_cast<estimation::MeasurementMode>(row[1].get<int>())};
    r.description = row[2].get<std::string>();
    r.worst_relative_error = from_bits(row[3]);
    r.diverged_realizations = row[4].get<int>();
    r.seconds_per_step = from_bits(row[5]);
    result.rows.push_back(r);
  }
  for (const json& row_errors : j["errors"])
    result.errors_m.push_back(doubles_from(row_errors));
  result.time_s = from_bits(j["time"]);
  return result;
}

std::string to_text(const sim::ExperimentResult& result) {
  json metrics = json::array();
  for (const auto& arm : result.metrics) {
    json realisations = json::array();
    for (const sim::RealizationMetrics& m : arm)
      realisations.push_back(metrics_json(m));
    metrics.push_back(realisations);
  }
  return json{
      {"arms", result.arms}, {"seeds", result.seeds}, {"metrics", metrics}, {"time", bits(result.time_s)}}
      .dump();
}

sim::ExperimentResult experiment_from_text(const std::string& text) {
  const json j = json::parse(text);
  sim::ExperimentResult result;
  result.arms = j["arms"].get<std::vector<std::string>>();
  result.seeds = j["seeds"].get<std::vector<std::uint64_t>>();
  for (const json& arm : j["metrics"]) {
    result.metrics.emplace_back();
    for (const json& m : arm)
      result.metrics.back().push_back(metrics_from(m));
  }
  result.time_s = from_bits(j["time"]);
  return result;
}

std::string to_text(const sim::IntentionStudyResult& result) {
  json estimates = json::array();
  for (const estimation::IntentionEstimate& e : result.estimates) {
    json values = json::array();
    visit_doubles(e, [&](double v) { values.push_back(bits(v)); });
    values.push_back(bits(e.grid_corrected_switch_rate_per_s.value_or(std::nan(""))));
    visit_counts(e, [&](std::int64_t n) { values.push_back(n); });
    estimates.push_back(values);
  }
  json rows = json::array();
  for (const sim::IntentionRow& row : result.rows)
    rows.push_back({row.quantity, row.symbol, row.unit, bits(row.true_value)});
  return json{
      {"seeds", result.seeds}, {"estimates", estimates}, {"rows", rows}, {"time", bits(result.time_s)}}
      .dump();
}

sim::IntentionStudyResult intention_from_text(const std::string& text) {
  const json j = json::parse(text);
  sim::IntentionStudyResult result;
  result.seeds = j["seeds"].get<std::vector<std::uint64_t>>();
  for (const json& values : j["estimates"]) {
    estimation::IntentionEstimate e;
    std::size_t i = 0;
    visit_doubles(e, [&](double& v) { v = from_bits(values[i++]); });
    const double corrected = from_bits(values[i++]);
    if (!std::isnan(corrected))
      e.grid_corrected_switch_rate_per_s = corrected;
    visit_counts(e, [&](std::int64_t& n) { n = values[i++].get<std::int64_t>(); });
    result.estimates.push_back(e);
  }
  for (const json& row : j["rows"])
    result.rows.push_back({row[0].get<std::string>(),
                           row[1].get<std::string>(),
                           row[2].get<std::string>(),
                           from_bits(row[3]),
                           {}});
  result.time_s = from_bits(j["time"]);
  return result;
}

std::string to_text(const studies::SolverComparisonRuns& runs) {
  return json{{"problem_sets", runs.problem_sets},
              {"starts", runs.starts},
              {"fitters", runs_json(runs.fitters, fitter_run_json)},
              {"references", runs_json(runs.references, reference_json)},
              {"optimizers", runs_json(runs.optimizers, optimizer_call_json)}}
      .dump();
}

studies::SolverComparisonRuns solver_comparison_from_text(const std::string& text) {
  const json j = json::parse(text);
  return {j["problem_sets"].get<std::vector<std::string>>(), j["starts"].get<int>(),
          runs_from<studies::FitterRun>(j["fitters"], fitter_run_from),
          runs_from<studies::PolicyReference>(j["references"], reference_from),
          runs_from<studies::OptimizerCall>(j["optimizers"], optimizer_call_from)};
}

}  // namespace acda::app
