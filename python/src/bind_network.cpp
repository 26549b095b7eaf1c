// The swarm from Python: its study (acda network) with the registered predictors, a network predictor
// written in Python registered by name beside the library's, and the vertical intention of its UAVs (acda
// climb-intention).
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "acda/error.hpp"
#include "acda/sim/climb_intention_study.hpp"
#include "acda/sim/network_predictor.hpp"
#include "acda/studies/network_study.hpp"
#include "bindings.hpp"
#include "config_keys.hpp"
#include "python_component.hpp"
#include "study_tables.hpp"

namespace py = pybind11;

namespace acda::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// (rows, columns) of `values` laid out row after row.
Array matrix(const std::vector<double>& values, py::ssize_t rows, py::ssize_t columns) {
  Array out({rows, columns});
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

/// The observation as a dict: 'step', 'time_s', 'gps_m' (N, 3; a row of NaN where denied), 'rssi_dbm'
/// (N,), 'own_maneuver' (speed, curvature), 'own_climb_rate_mps', 'own_axes' (K, 2: azimuth, elevation),
/// 'own_assignment' (list of K neighbours, -1: none), 'neighbour_aims' (N, 2; NaN rows where none is sent).
py::dict observation_dict(const sim::NetworkObservation& o) {
  std::vector<double> gps, axes, aims;
  for (const model::Pointing& aim : o.neighbour_aims) {
    aims.push_back(aim.azimuth_rad);
    aims.push_back(aim.elevation_rad);
  }
  for (const std::optional<Eigen::Vector3d>& fix : o.gps_m)
    for (int i = 0; i < 3; ++i)
      gps.push_back(fix ? (*fix)[i] : NAN);
  for (const model::Pointing& axis : o.own_axes) {
    axes.push_back(axis.azimuth_rad);
    axes.push_back(axis.elevation_rad);
  }
  py::dict d;
  d["step"] = o.step;
  d["time_s"] = o.time_s;
  d["gps_m"] = matrix(gps, static_cast<py::ssize_t>(o.gps_m.size()), 3);
  d["rssi_dbm"] = matrix(std::vector<double>(o.rssi_dbm.begin(), o.rssi_dbm.end()),
                         static_cast<py::ssize_t>(o.rssi_dbm.size()), 1)
                      .attr("ravel")();
  d["own_maneuver"] = py::make_tuple(o.own_maneuver.speed_mps, o.own_maneuver.curvature_per_m);
  d["own_climb_rate_mps"] = o.own_climb_rate_mps;
  d["own_axes"] = matrix(axes, static_cast<py::ssize_t>(o.own_axes.size()), 2);
  d["own_assignment"] = std::vector<int>(o.own_assignment.begin(), o.own_assignment.end());
  d["neighbour_aims"] = matrix(aims, static_cast<py::ssize_t>(o.neighbour_aims.size()), 2);
  return d;
}

/// A predictor whose expectations come from a Python object's predict(observation) -> positions (N, 3), or
/// (positions, offsets (K, 2)); reset(uav, initial_states (N, 4), step_s) when it has one. The study calls
/// it from its worker threads: each call takes the interpreter's lock.
class PythonNetworkPredictor final : public sim::NetworkPredictor {
 public:
  PythonNetworkPredictor(std::string name, py::object object)
      : name_(std::move(name)), object_(std::move(object)) {}
  std::string name() const override { return name_; }
  void reset(const sim::NetworkScenario& scenario, int uav,
             std::span<const model::UavState3d> initial_states) override {
    std::vector<double> states;
    for (const model::UavState3d& s : initial_states)
      states.insert(states.end(), s.data(), s.data() + 4);
    py::gil_scoped_acquire gil;
    if (py::hasattr(object_.get(), "reset"))
      object_.get().attr("reset")(uav, matrix(states, static_cast<py::ssize_t>(initial_states.size()), 4),
                                  scenario.step_s);
  }
  void predict(const sim::NetworkObservation& observation, const sim::NetworkTruth*,
               sim::NetworkPrediction& prediction) override {
    py::gil_scoped_acquire gil;
    const py::object result = object_.get().attr("predict")(observation_dict(observation));
    const bool pair = py::isinstance<py::tuple>(result) && py::len(result) == 2;
    const auto positions = Array::ensure(pair ? py::reinterpret_borrow<py::tuple>(result)[0] : result);
    const auto n = static_cast<py::ssize_t>(prediction.positions.size());
    const std::string where = "network predictor \"" + name_ + "\"";
    if (!positions || positions.ndim() != 2 || positions.shape(0) != n || positions.shape(1) != 3)
      throw InvalidArgument(where, "predict()'s positions",
                            "must be an (" + std::to_string(n) + ", 3) array");
    for (py::ssize_t u = 0; u < n; ++u)
      prediction.positions[static_cast<std::size_t>(u)] = {positions.at(u, 0), positions.at(u, 1),
                                                           positions.at(u, 2)};
    if (!pair)
      return;
    const auto k = static_cast<py::ssize_t>(prediction.antenna_offsets.size());
    const auto offsets = Array::ensure(py::reinterpret_borrow<py::tuple>(result)[1]);
    if (!offsets || offsets.ndim() != 2 || offsets.shape(0) != k || offsets.shape(1) != 2)
      throw InvalidArgument(where, "predict()'s offsets", "must be a (" + std::to_string(k) + ", 2) array");
    for (py::ssize_t a = 0; a < k; ++a)
      prediction.antenna_offsets[static_cast<std::size_t>(a)] = {offsets.at(a, 0), offsets.at(a, 1)};
  }

 private:
  std::string name_;
  HeldObject object_;
};

void register_network_predictor(const std::string& name, const std::string& description,
                                const py::function& factory) {
  sim::network_predictor_registry().add(
      name, description,
      [name, make = python_factory("network predictor", name, factory,
                                   "predict")]() -> std::unique_ptr<sim::NetworkPredictor> {
        return std::make_unique<PythonNetworkPredictor>(name, make());
      });
}

/// {'seeds': (R,), 'predictors': {name: {'mean_rssi_dbm', 'worst_link_rssi_dbm', 'all_links_up_fraction',
/// 'connected_fraction', 'served_fraction', 'served_mean_rssi_dbm': (R,), 'pair_mean_rssi_dbm': (R, P)}}}.
py::dict network_arrays(const studies::NetworkStudyResult& result) {
  py::dict predictors;
  for (std::size_t p = 0; p < result.predictors.size(); ++p) {
    const std::vector<sim::NetworkMetrics>& m = result.metrics[p];
    std::vector<double> pairs;
    for (const sim::NetworkMetrics& r : m)
      pairs.insert(pairs.end(), r.pair_mean_rssi_dbm.begin(), r.pair_mean_rssi_dbm.end());
    py::dict row;
    row["mean_rssi_dbm"] = column(m, [](const sim::NetworkMetrics& r) { return r.mean_rssi_dbm; });
    row["worst_link_rssi_dbm"] =
        column(m, [](const sim::NetworkMetrics& r) { return r.worst_pair_mean_rssi_dbm; });
    row["all_links_up_fraction"] =
        column(m, [](const sim::NetworkMetrics& r) { return r.all_links_up_fraction; });
    row["connected_fraction"] = column(m, [](const sim::NetworkMetrics& r) { return r.connected_fraction; });
    row["served_fraction"] = column(m, [](const sim::NetworkMetrics& r) { return r.served_fraction; });
    row["served_mean_rssi_dbm"] =
        column(m, [](const sim::NetworkMetrics& r) { return r.served_mean_rssi_dbm; });
    row["pair_mean_rssi_dbm"] =
        matrix(pairs, static_cast<py::ssize_t>(m.size()),
               m.empty() ? 0 : static_cast<py::ssize_t>(m.front().pair_mean_rssi_dbm.size()));
    predictors[py::str(result.predictors[p])] = row;
  }
  py::dict out;
  out["seeds"] = result.seeds;
  out["predictors"] = predictors;
  return out;
}

/// An intention table's columns: {'quantity', 'symbol', 'unit', 'true_value', 'estimated',
/// 'standard_error'}.
py::dict rows_table(const std::vector<sim::IntentionRow>& rows) {
  py::dict table;
  table["quantity"] = column(rows, [](const sim::IntentionRow& r) { return r.quantity; });
  table["symbol"] = column(rows, [](const sim::IntentionRow& r) { return r.symbol; });
  table["unit"] = column(rows, [](const sim::IntentionRow& r) { return r.unit; });
  table["true_value"] = column(rows, [](const sim::IntentionRow& r) { return r.true_value; });
  table["estimated"] = column(rows, [](const sim::IntentionRow& r) { return r.estimated.mean; });
  table["standard_error"] =
      column(rows, [](const sim::IntentionRow& r) { return r.estimated.standard_error; });
  return table;
}

/// {'seeds': (R,), each vertical estimate field: (R,) (NaN where a flight gave none), 'table':
/// climb_intention_table.csv's columns, 'horizontal_table': climb_intention_horizontal.csv's}.
py::dict climb_intention_arrays(const sim::ClimbIntentionStudyResult& result) {
  using Estimate = std::optional<estimation::ClimbIntentionEstimate>;
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  py::dict out;
  out["seeds"] = result.seeds;
  out["climb_rate_mean_mps"] =
      column(result.estimates, [&](const Estimate& e) { return e ? e->climb_rate_mean_mps : kNone; });
  out["climb_rate_variance"] =
      column(result.estimates, [&](const Estimate& e) { return e ? e->climb_rate_variance : kNone; });
  out["switch_rate_per_s"] = column(result.estimates, [&](const Estimate& e) {
    return e && e->switch_rate_per_s ? *e->switch_rate_per_s : kNone;
  });
  out["altitude_noise_variance_m2"] =
      column(result.estimates, [&](const Estimate& e) { return e ? e->altitude_noise_variance_m2 : kNone; });
  out["table"] = rows_table(result.rows);
  out["horizontal_table"] = rows_table(result.horizontal_rows);
  return out;
}

}  // namespace

void bind_network(py::module_ sim, py::module_ studies) {
  sim.def(
      "register_network_predictor", &register_network_predictor, py::arg("name"), py::arg("description"),
      py::arg("factory"),
      "Registers a network predictor written in Python: factory() returns an object with "
      "predict(observation: dict) -> positions (N, 3), every UAV's expected position one step on (its own "
      "included; NaN: not served), or (positions, offsets (K, 2): where off the line of sight each "
      "antenna points, azimuth and elevation in rad), and optionally reset(uav: int, initial_states "
      "(N, 4): x, y, heading, altitude, step_s: float). observation: 'step', 'time_s', 'gps_m' (N, 3; "
      "NaN rows where denied), 'rssi_dbm' (N,), 'own_maneuver' (speed, curvature), "
      "'own_climb_rate_mps', 'own_axes' (K, 2), 'own_assignment' (K neighbours, -1: none), "
      "'neighbour_aims' (N, 2: where each UAV's antenna serving this one aims; NaN rows: none). "
      "acda.studies.network and acda network --predictors then name it.");
  sim.def(
      "network_predictors",
      [] {
        std::vector<py::tuple> rows;
        for (const auto& entry : sim::network_predictor_registry().entries())
          rows.push_back(py::make_tuple(entry.name, entry.description));
        return rows;
      },
      "Every registered network predictor: (name, description).");
  studies.def(
      "network",
      [](const app::Config& config, int realizations, std::uint64_t seed,
         std::optional<std::vector<std::string>> names, int jobs, int estimated_pdfs) {
        studies::NetworkStudySpec spec;
        spec.first_seed = seed;
        spec.realizations = realizations;
        spec.jobs = jobs;
        if (names)
          spec.predictors = *names;
        if (estimated_pdfs == 0)
          return network_arrays(unlocked([&] { return studies::run_network_study(config.network, spec); }));
        spec.validate();
        studies::EstimatedPdfScenario believed =
            unlocked([&] { return studies::with_pdfs_estimated(config.network, spec, estimated_pdfs); });
        py::dict out =
            network_arrays(unlocked([&] { return studies::run_network_study(believed.scenario, spec); }));
        std::vector<sim::IntentionRow> rows = believed.estimate.horizontal_rows;
        rows.insert(rows.end(), believed.estimate.rows.begin(), believed.estimate.rows.end());
        out["estimated_pdfs"] = rows_table(rows);
        return out;
      },
      py::arg("config"), py::arg("realizations") = 10, py::arg("seed") = 1,
      py::arg("predictors") = py::none(), py::arg("jobs") = 1, py::arg("estimated_pdfs") = 0,
      "The swarm's study (acda network) on the config's [network] table: every predictor (the default "
      "ones, or the registered names given) on the same seeds; estimated_pdfs > 0: the tracking and learned "
      "predictors assume the pdfs Table III in 3-D estimates from that many 10-min flights on the seeds "
      "after (acda network --estimated-pdfs). Returns {'seeds': (R,), 'predictors': {name: "
      "{'mean_rssi_dbm', 'worst_link_rssi_dbm', 'all_links_up_fraction', 'connected_fraction', "
      "'served_fraction', 'served_mean_rssi_dbm': (R,), 'pair_mean_rssi_dbm': (R, P)}}} "
      "(network_realizations.csv and network_pairs.csv), and with estimated_pdfs 'estimated_pdfs': the "
      "table of acda.studies.climb_intention's 'horizontal_table' and 'table' rows in one.");
  studies.def(
      "climb_intention",
      [](const app::Config& config, int realizations, std::uint64_t seed, double duration_s, int jobs) {
        sim::ClimbIntentionStudyOptions options;
        options.first_seed = seed;
        options.realizations = realizations;
        options.duration_s = duration_s;
        options.jobs = jobs;
        return climb_intention_arrays(
            unlocked([&] { return sim::run_climb_intention_study(config.network, options); }));
      },
      py::arg("config"), py::arg("realizations") = 40, py::arg("seed") = 1, py::arg("duration_s") = 600.0,
      py::arg("jobs") = 1,
      "The remote's vertical intention in 3-D flight (acda climb-intention) on the config's [network] table: "
      "UAV 1 flown for duration_s on each seed. Returns {'seeds': (R,), 'climb_rate_mean_mps', "
      "'climb_rate_variance', 'switch_rate_per_s', 'altitude_noise_variance_m2': (R,) (NaN where a flight "
      "gave none), 'table': {'quantity', 'symbol', 'unit', 'true_value', 'estimated', 'standard_error'}} "
      "(climb_intention.csv and climb_intention_table.csv).");
}

}  // namespace acda::python
