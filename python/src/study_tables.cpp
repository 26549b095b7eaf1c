#include "study_tables.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include <pybind11/stl.h>

#include "table3_output.hpp"

namespace py = pybind11;

namespace acda::python {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

py::array_t<std::uint64_t> seeds_of(const std::vector<std::uint64_t>& seeds) {
  return py::array_t<std::uint64_t>(static_cast<py::ssize_t>(seeds.size()), seeds.data());
}

py::dict mobility_dict(const model::MobilityModel& m) {
  py::dict d;
  d["speed_pdf"] = m.maneuver_distribution().marginal(0).describe();
  d["curvature_pdf"] = m.maneuver_distribution().marginal(1).describe();
  d["switch_rate_per_s"] = m.switch_rate_per_s;
  return d;
}

py::dict sweep_arrays(const std::vector<studies::ThresholdSweepRow>& rows) {
  py::dict d;
  d["threshold_radps"] = column(rows, [](const auto& r) { return r.threshold_radps; });
  d["switch_rate_per_s"] = column(rows, [](const auto& r) { return r.rate.estimated.mean; });
  d["switch_rate_standard_error"] =
      column(rows, [](const auto& r) { return r.rate.estimated.standard_error; });
  d["mean_duration_s"] = column(rows, [](const auto& r) { return r.duration.estimated.mean; });
  d["mean_duration_standard_error"] =
      column(rows, [](const auto& r) { return r.duration.estimated.standard_error; });
  return d;
}

}  // namespace

py::array_t<double> state_rows(const std::vector<model::UavState>& states) {
  py::array_t<double> rows({static_cast<py::ssize_t>(states.size()), py::ssize_t{3}});
  for (std::size_t k = 0; k < states.size(); ++k)
    for (py::ssize_t i = 0; i < 3; ++i)
      rows.mutable_at(static_cast<py::ssize_t>(k), i) = states[k][i];
  return rows;
}

py::dict table1_arrays(const sim::EstimationStudyResult& result) {
  py::list rows;
  for (std::size_t r = 0; r < result.rows.size(); ++r) {
    const sim::EstimationRow& row = result.rows[r];
    py::dict columns;
    columns["estimator"] = row.key.estimator;
    columns["mode"] = sim::mode_label(row.key);
    columns["description"] = row.description;
    columns["mean_error_m"] = row.error_m.mean;
    columns["standard_error_m"] = row.error_m.standard_error;
    columns["worst_error_over_separation"] = row.worst_relative_error;
    columns["diverged_realizations"] = row.diverged_realizations;
    columns["errors_m"] =
        py::array_t<double>(static_cast<py::ssize_t>(result.errors_m[r].size()), result.errors_m[r].data());
    columns["traced_estimates"] = state_rows(
        r < result.traced_estimates.size() ? result.traced_estimates[r] : std::vector<model::UavState>{});
    rows.append(columns);
  }
  py::dict table;
  table["seeds"] = seeds_of(result.seeds);
  table["rows"] = rows;
  return table;
}

py::dict table2_arrays(const sim::ExperimentResult& result) {
  py::dict arms;
  const auto count = static_cast<py::ssize_t>(result.seeds.size());
  for (std::size_t a = 0; a < result.arms.size(); ++a) {
    py::array_t<double> rssi(count), measured({count, py::ssize_t{2}}), error({count, py::ssize_t{2}});
    for (py::ssize_t r = 0; r < count; ++r) {
      const sim::RealizationMetrics& m = result.metrics[a][static_cast<std::size_t>(r)];
      rssi.mutable_at(r) = m.rssi_true_mean_dbm;
      for (py::ssize_t uav = 0; uav < 2; ++uav) {
        measured.mutable_at(r, uav) = m.rssi_measured_mean_dbm[static_cast<std::size_t>(uav)];
        error.mutable_at(r, uav) = m.antenna_error_mean_abs_rad[static_cast<std::size_t>(uav)];
      }
    }
    py::dict columns;
    columns["rssi_true_mean_dbm"] = rssi;
    columns["rssi_measured_mean_dbm"] = measured;
    columns["angle_error_rad"] = error;
    arms[py::str(result.arms[a])] = columns;
  }
  py::dict table;
  table["seeds"] = seeds_of(result.seeds);
  table["arms"] = arms;
  return table;
}

py::dict table3_arrays(const sim::IntentionStudyResult& result) {
  const auto& rows = result.rows;
  const auto paper = [](const std::optional<double>& v) { return v.value_or(kNaN); };
  py::dict table;
  table["seeds"] = seeds_of(result.seeds);
  table["quantity"] = column(rows, [](const auto& r) { return r.quantity; });
  table["symbol"] = column(rows, [](const auto& r) { return r.symbol; });
  table["unit"] = column(rows, [](const auto& r) { return r.unit; });
  table["true_value"] = column(rows, [](const auto& r) { return r.true_value; });
  table["estimated_value"] = column(rows, [](const auto& r) { return r.estimated.mean; });
  table["standard_error"] = column(rows, [](const auto& r) { return r.estimated.standard_error; });
  table["relative_error"] = column(rows, [](const auto& r) { return app::relative_error(r); });
  table["paper_estimated"] =
      column(rows, [&](const auto& r) { return paper(app::paper_table3(r).estimated); });
  table["paper_real"] = column(rows, [&](const auto& r) { return paper(app::paper_table3(r).real); });
  const auto& e = result.estimates;
  py::dict per;
  per["speed_mean_mps"] = column(e, [](const auto& x) { return x.speed_mean_mps; });
  per["speed_variance"] = column(e, [](const auto& x) { return x.speed_variance; });
  per["curvature_mean_per_m"] = column(e, [](const auto& x) { return x.curvature_mean_per_m; });
  per["curvature_variance"] = column(e, [](const auto& x) { return x.curvature_variance; });
  per["switch_rate_per_s"] = column(e, [](const auto& x) { return x.switch_rate_per_s; });
  per["mean_duration_s"] = column(e, [](const auto& x) { return x.mean_duration_s; });
  per["completed_maneuvers"] = column(e, [](const auto& x) { return x.completed_maneuvers; });
  table["per_realization"] = per;
  return table;
}

py::dict comparison_rows_arrays(const std::vector<uq::ComparisonRow>& rows,
                                const std::vector<studies::BackendChoice>& backends) {
  py::dict d;
  d["backend"] = column(rows, [](const auto& r) { return r.backend; });
  d["size"] = column(backends, [](const auto& b) { return static_cast<std::int64_t>(b.size); });
  d["evaluations"] = column(rows, [](const auto& r) { return static_cast<std::int64_t>(r.evaluations); });
  d["absolute_error"] = column(rows, [](const auto& r) { return r.absolute_error; });
  d["seconds"] = column(rows, [](const auto& r) { return r.seconds; });
  d["replicates"] = column(rows, [](const auto& r) { return r.replicates; });
  d["absolute_error_std"] = column(rows, [](const auto& r) { return r.absolute_error_std; });
  return d;
}

py::dict backend_comparison_arrays(const std::vector<studies::MappingResult>& results,
                                   const std::vector<studies::BackendChoice>& backends) {
  py::dict d;
  for (const studies::MappingResult& r : results) {
    py::dict rows = comparison_rows_arrays(r.rows, backends);
    rows["largest_std"] = r.largest_std;
    rows["mpcm_points_for"] = py::make_tuple(r.mpcm_points_for[0], r.mpcm_points_for[1]);
    rows["inputs"] = r.inputs;
    d[py::str(r.mapping)] = rows;
  }
  return d;
}

namespace {

py::dict optimizer_arrays(const std::vector<studies::OptimizerRow>& optimizers) {
  py::dict o;
  o["problems"] = column(optimizers, [](const auto& r) { return r.problems; });
  o["optimizer"] = column(optimizers, [](const auto& r) { return r.optimizer; });
  o["calls"] = column(optimizers, [](const auto& r) { return r.calls; });
  o["mean_rate_error_radps"] = column(optimizers, [](const auto& r) { return r.mean_rate_error_radps; });
  o["max_rate_error_radps"] = column(optimizers, [](const auto& r) { return r.max_rate_error_radps; });
  o["mean_value_shortfall"] = column(optimizers, [](const auto& r) { return r.mean_value_shortfall; });
  o["evaluations_per_call"] = column(optimizers, [](const auto& r) { return r.evaluations_per_call; });
  o["time_per_call_us"] = column(optimizers, [](const auto& r) { return r.time_per_call_us; });
  o["failures"] = column(optimizers, [](const auto& r) { return r.failures; });
  o["wrong_answers"] = column(optimizers, [](const auto& r) { return r.wrong_answers; });
  return o;
}

}  // namespace

py::dict solver_comparison_arrays(const std::vector<studies::FitterRow>& fitters,
                                  const std::vector<studies::OptimizerRow>& optimizers,
                                  const std::vector<studies::OptimizerRow>& optimizers_by_set) {
  py::dict f;
  f["fitter"] = column(fitters, [](const auto& r) { return r.fitter; });
  f["data"] = column(fitters, [](const auto& r) { return r.data; });
  f["gain_max_error_dbi"] = column(fitters, [](const auto& r) { return r.gain_max_error_dbi; });
  f["gain_min_error_dbi"] = column(fitters, [](const auto& r) { return r.gain_min_error_dbi; });
  f["environment_shift_error_rad"] = column(fitters, [](const auto& r) { return r.shift_error_rad; });
  f["iterations_per_update"] = column(fitters, [](const auto& r) { return r.iterations_per_update; });
  f["time_per_update_us"] = column(fitters, [](const auto& r) { return r.time_per_update_us; });
  f["updates"] = column(fitters, [](const auto& r) { return std::int64_t{r.updates}; });
  f["failures"] = column(fitters, [](const auto& r) { return std::int64_t{r.failures}; });
  f["ill_conditioned_steps"] =
      column(fitters, [](const auto& r) { return std::int64_t{r.ill_conditioned_steps}; });
  f["estimator_gain_max_error_dbi"] =
      column(fitters, [](const auto& r) { return r.estimator_error.gain_max_dbi; });
  f["estimator_gain_min_error_dbi"] =
      column(fitters, [](const auto& r) { return r.estimator_error.gain_min_dbi; });
  f["estimator_shift_error_rad"] = column(fitters, [](const auto& r) { return r.estimator_error.shift_rad; });
  f["solver_gain_max_error_dbi"] = column(fitters, [](const auto& r) { return r.solver_error.gain_max_dbi; });
  f["solver_gain_min_error_dbi"] = column(fitters, [](const auto& r) { return r.solver_error.gain_min_dbi; });
  f["solver_shift_error_rad"] = column(fitters, [](const auto& r) { return r.solver_error.shift_rad; });
  f["runs"] = column(fitters, [](const auto& r) { return r.runs; });
  f["solved"] = column(fitters, [](const auto& r) { return r.solved; });
  f["ambiguous"] = column(fitters, [](const auto& r) { return r.ambiguous; });
  f["median_reciprocal_condition"] =
      column(fitters, [](const auto& r) { return r.median_reciprocal_condition; });
  py::dict d;
  d["fitters"] = f;
  d["optimizers"] = optimizer_arrays(optimizers);
  d["optimizers_by_set"] = optimizer_arrays(optimizers_by_set);
  return d;
}

template <class T>
py::array_t<T> array_of(const std::vector<T>& values) {
  return py::array_t<T>(static_cast<py::ssize_t>(values.size()), values.data());
}

py::dict verdict_arrays(const std::vector<studies::OrderingVerdict>& verdicts) {
  py::list table, claim, metric, verdict;
  std::vector<int> realizations;
  std::vector<long long> to_resolve;
  std::vector<double> mean, deviation, low, high;
  for (const studies::OrderingVerdict& o : verdicts) {
    table.append(o.table);
    claim.append(o.claim);
    metric.append(o.metric);
    verdict.append(sim::to_string(o.verdict.verdict));
    realizations.push_back(o.verdict.realizations);
    mean.push_back(o.verdict.mean_difference);
    deviation.push_back(o.verdict.standard_deviation);
    low.push_back(o.verdict.interval_low);
    high.push_back(o.verdict.interval_high);
    to_resolve.push_back(o.verdict.realizations_to_resolve);
  }
  py::dict d;
  d["table"] = table;
  d["claim"] = claim;
  d["metric"] = metric;
  d["realizations"] = array_of(realizations);
  d["mean_difference"] = array_of(mean);
  d["standard_deviation"] = array_of(deviation);
  d["interval_low"] = array_of(low);
  d["interval_high"] = array_of(high);
  d["verdict"] = verdict;
  d["realizations_to_resolve"] = array_of(to_resolve);
  return d;
}

py::dict reproduce_arrays(const studies::ReproduceResult& result, const studies::ReproduceSpec& spec) {
  py::dict d;
  d["table1"] = table1_arrays(result.table1);
  d["table2"] = table2_arrays(result.table2);
  d["table3"] = table3_arrays(result.table3);
  d["threshold_sweep"] = sweep_arrays(result.threshold_sweep);
  d["backends"] = backend_comparison_arrays(result.backends, studies::compared_backends(spec.backends));
  d["estimated_mobility"] = mobility_dict(result.estimated_mobility);
  d["table1_estimated_pdfs"] = table1_arrays(result.table1_estimated_pdfs);
  d["table2_estimated_pdfs"] = table2_arrays(result.table2_estimated_pdfs);
  d["table2_backends"] = table2_arrays(result.table2_backends);
  d["table2_long_link"] = table2_arrays(result.table2_long_link);
  d["verdicts"] = verdict_arrays(result.verdicts);
  return d;
}

}  // namespace acda::python
