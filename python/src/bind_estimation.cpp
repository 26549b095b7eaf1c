// The estimators from Python, stepped with numpy inputs: the local UAV's UKF, every registered remote
// estimator (the MPCM-UKF variants, the IMM, the particle filter, raw GPS, a user's own) as Table I builds
// it, the intention estimator of Section IV; and the inputs Table I runs them on, for one seed.
#include <memory>
#include <optional>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <Eigen/Core>

#include "acda/error.hpp"
#include "acda/estimation/intention_estimator.hpp"
#include "acda/estimation/local_filter.hpp"
#include "acda/estimation/remote_estimator.hpp"
#include "acda/sim/estimation_study.hpp"
#include "bindings.hpp"
#include "config_keys.hpp"
#include "study_tables.hpp"

namespace py = pybind11;

namespace acda::python {
namespace {

/// The covariance a user gives an estimator: finite, symmetric, positive semi-definite (checked here, so
/// that the message names the argument).
Eigen::Matrix3d checked_covariance(const Eigen::Matrix3d& covariance) {
  if (!covariance.allFinite() || (covariance - covariance.transpose()).cwiseAbs().maxCoeff() > 1e-12 ||
      covariance.ldlt().vectorD().minCoeff() < 0.0)
    throw InvalidArgument("covariance", "the (3, 3) matrix given",
                          "must be finite, symmetric and positive semi-definite");
  return covariance;
}

model::UavState checked_state(const Eigen::Vector3d& state, const std::string& field) {
  if (!state.allFinite())
    throw InvalidArgument(field, "a non-finite entry", "must be finite: [x (m), y (m), heading (rad)]");
  return state;
}

/// Table I's inputs for one seed: the remote's observations over steps 1..K-1 (the RSSI geometry from the
/// local filter's track with or without its GPS), the initial estimate, the truth.
py::dict study_inputs(const app::Config& config, std::uint64_t seed, bool local_gps) {
  const sim::EstimationInputs inputs = [&] {
    py::gil_scoped_release release;
    return sim::make_estimation_inputs(config.scenario, config.estimation, seed);
  }();
  const auto& observations = inputs.observations[local_gps ? 1 : 0];
  const auto n = static_cast<py::ssize_t>(observations.size());
  py::array_t<double> gps({n, py::ssize_t{2}}), rssi(n), local({n, py::ssize_t{2}}), local_heading(n),
      remote_heading(n);
  for (py::ssize_t k = 0; k < n; ++k) {
    const estimation::RemoteObservation& o = observations[static_cast<std::size_t>(k)];
    const double nan = std::numeric_limits<double>::quiet_NaN();
    gps.mutable_at(k, 0) = o.gps_m ? o.gps_m->x() : nan;
    gps.mutable_at(k, 1) = o.gps_m ? o.gps_m->y() : nan;
    rssi.mutable_at(k) = o.rssi_dbm.value_or(nan);
    local.mutable_at(k, 0) = o.geometry.local_position_m.x();
    local.mutable_at(k, 1) = o.geometry.local_position_m.y();
    local_heading.mutable_at(k) = o.geometry.local_antenna_heading_rad;
    remote_heading.mutable_at(k) = o.geometry.remote_antenna_heading_rad;
  }
  py::dict d;
  d["gps_m"] = gps;
  d["rssi_dbm"] = rssi;
  d["local_position_m"] = local;
  d["local_antenna_heading_rad"] = local_heading;
  d["remote_antenna_heading_rad"] = remote_heading;
  d["initial_mean"] = Eigen::Vector3d(inputs.initial_mean);
  d["initial_covariance"] = inputs.initial_covariance;
  d["remote_truth"] = state_rows(inputs.remote_truth);
  d["local_truth"] = state_rows(inputs.local_truth);
  d["local_track"] = state_rows(inputs.local_track[local_gps ? 1 : 0]);
  d["mean_separation_m"] = inputs.mean_separation_m;
  return d;
}

void bind_local_filter(py::module_ estimation) {
  py::class_<estimation::LocalUavFilter>(
      estimation, "LocalFilter",
      "The local UAV's UKF on [x, y, heading] (Section III-A1): the smooth turn under its own, known "
      "maneuver, updated by its own GPS (eq. 9); steps without GPS predict only.")
      .def(py::init([](double step_s, double gps_noise_std_m) {
             estimation::LocalFilterOptions options;
             options.step_s = step_s;
             options.gps_noise_std_m = gps_noise_std_m;
             options.validate();
             return std::make_unique<estimation::LocalUavFilter>(options);
           }),
           py::arg("step_s") = 1.0, py::arg("gps_noise_std_m") = 1.0)
      .def(
          "initialize",
          [](estimation::LocalUavFilter& f, const Eigen::Vector3d& mean, const Eigen::Matrix3d& covariance) {
            f.initialize(checked_state(mean, "mean"), checked_covariance(covariance));
          },
          py::arg("mean"), py::arg("covariance"), "The estimate at step 0.")
      .def(
          "step",
          [](estimation::LocalUavFilter& f, double speed, double curvature,
             const std::optional<Eigen::Vector2d>& gps) {
            f.step(model::Maneuver{speed, curvature}, gps);
          },
          py::arg("speed_mps"), py::arg("curvature_per_m"), py::arg("gps_m") = py::none(),
          "From step k-1 to k: predicts under the own maneuver in force from k-1 to k, then updates with the "
          "GPS fix (x, y) of step k when one is given.")
      .def("update", &estimation::LocalUavFilter::update, py::arg("gps_m"), "The GPS update alone.")
      .def_property_readonly("state",
                             [](const estimation::LocalUavFilter& f) { return Eigen::Vector3d(f.state()); })
      .def_property_readonly("covariance", &estimation::LocalUavFilter::covariance)
      .def("report", [](const estimation::LocalUavFilter& f) { return f.summary().report(); });
}

void bind_remote_estimators(py::module_ estimation) {
  py::class_<estimation::RemoteEstimator>(
      estimation, "RemoteEstimator",
      "An estimator of the remote UAV's [x, y, heading] from its GPS fixes (over the link) and the RSSI: "
      "what it is given at a step it uses (both: the fused update; one: that update; none: predict only).")
      .def_property_readonly("name", &estimation::RemoteEstimator::name)
      .def(
          "initialize",
          [](estimation::RemoteEstimator& e, const Eigen::Vector3d& mean, const Eigen::Matrix3d& covariance) {
            e.initialize(checked_state(mean, "mean"), checked_covariance(covariance));
          },
          py::arg("mean"), py::arg("covariance"), "The estimate at step 0 (before any measurement).")
      .def(
          "step",
          [](estimation::RemoteEstimator& e, const std::optional<Eigen::Vector2d>& gps,
             const std::optional<double>& rssi, const Eigen::Vector2d& local_position, double local_heading,
             double remote_heading) {
            e.step({gps, rssi, {local_position, local_heading, remote_heading}});
          },
          py::arg("gps_m") = py::none(), py::arg("rssi_dbm") = py::none(),
          py::arg("local_position_m") = Eigen::Vector2d::Zero(), py::arg("local_antenna_heading_rad") = 0.0,
          py::arg("remote_antenna_heading_rad") = 0.0,
          "From step k-1 to k with the step-k observation: the remote's GPS fix (x, y) and the RSSI at the "
          "local UAV, each None when absent (a non-finite value is dropped and counted); the RSSI's "
          "geometry: "
          "the local UAV's position and both antennas' headings.")
      .def_property_readonly("state",
                             [](const estimation::RemoteEstimator& e) { return Eigen::Vector3d(e.state()); })
      .def_property_readonly("covariance", &estimation::RemoteEstimator::covariance)
      .def("maneuver_estimate", &estimation::RemoteEstimator::maneuver_estimate,
           "The remote's maneuver the estimator takes to be in force, or None when it tracks none.")
      .def("report", &estimation::RemoteEstimator::report, "What it did, one 'name: value' per line.");
  estimation.def(
      "remote_estimator",
      [](const std::string& name, const app::Config& config, std::uint64_t seed) {
        return sim::make_study_estimator(name, config.scenario, config.estimation, seed);
      },
      py::arg("name"), py::arg("config"), py::arg("seed") = 1,
      "The registered remote estimator `name` (remote_estimators()) as Table I makes it for the realisation "
      "of `seed`: its models from the config's UAV 2 and [estimation] keys.");
  estimation.def(
      "remote_estimators", [] { return sim::remote_estimator_registry().names(); },
      "The registered remote estimators' names.");
  estimation.def("study_inputs", &study_inputs, py::arg("config"), py::arg("seed") = 1,
                 py::arg("local_gps") = true,
                 "Table I's data for one seed: {'gps_m': (K-1, 2) NaN where denied, 'rssi_dbm': (K-1,), "
                 "'local_position_m': (K-1, 2), 'local_antenna_heading_rad', 'remote_antenna_heading_rad': "
                 "(K-1,), 'initial_mean': (3,), 'initial_covariance': (3, 3), 'remote_truth', "
                 "'local_truth', 'local_track': (K, 3), 'mean_separation_m'}; the geometry from the local "
                 "filter's track with its GPS (local_gps) or without.");
}

py::dict estimate_dict(const estimation::IntentionEstimate& e) {
  py::dict d;
  d["speed_mean_mps"] = e.speed_mean_mps;
  d["speed_variance"] = e.speed_variance;
  d["speed_min_mps"] = e.speed_min_mps;
  d["speed_max_mps"] = e.speed_max_mps;
  d["curvature_mean_per_m"] = e.curvature_mean_per_m;
  d["curvature_variance"] = e.curvature_variance;
  d["switch_rate_per_s"] = e.switch_rate_per_s;
  d["mean_duration_s"] = e.mean_duration_s;
  d["grid_corrected_switch_rate_per_s"] = e.grid_corrected_switch_rate_per_s;
  d["speed_samples"] = e.speed_samples;
  d["curvature_samples"] = e.curvature_samples;
  d["completed_maneuvers"] = e.completed_maneuvers;
  d["rejected_samples"] = e.rejected_samples;
  d["missing_steps"] = e.missing_steps;
  d["implausible_samples"] = e.implausible_samples;
  return d;
}

void bind_intention(py::module_ estimation) {
  py::class_<estimation::IntentionEstimator>(
      estimation, "IntentionEstimator",
      "Section IV (eqs. 28-34): from consecutive estimated states or positions, the speed, turn rate and "
      "curvature at each step, the maneuver switches, and the statistics of the pdfs of eqs. (1)-(3).")
      .def(py::init([](double step_s, int window, double threshold, double min_speed, double max_speed) {
             if (!(step_s > 0.0) || !std::isfinite(step_s))
               throw InvalidArgument("step_s", std::to_string(step_s), "must be finite and > 0");
             const estimation::IntentionOptions options{window, threshold, min_speed, max_speed};
             options.validate();
             return std::make_unique<estimation::IntentionEstimator>(step_s, options);
           }),
           py::arg("step_s") = 1.0, py::arg("smoothing_window") = 1,
           py::arg("turn_rate_threshold_radps") = 0.05, py::arg("min_speed_mps") = 0.5,
           py::arg("max_speed_mps") = 100.0)
      .def(
          "add_state", [](estimation::IntentionEstimator& e, const Eigen::Vector3d& s) { e.add_state(s); },
          py::arg("state"), "The estimated [x, y, heading] at the next step.")
      .def(
          "add_position",
          [](estimation::IntentionEstimator& e, const Eigen::Vector2d& p) { e.add_position(p); },
          py::arg("position_m"), "An estimated (x, y) at the next step; the heading is the displacement's.")
      .def(
          "add_positions",
          [](estimation::IntentionEstimator& e,
             const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>>& positions) {
            for (Eigen::Index k = 0; k < positions.rows(); ++k) {
              if (std::isnan(positions(k, 0)) && std::isnan(positions(k, 1)))
                e.add_missing();
              else
                e.add_position(positions.row(k).transpose());
            }
          },
          py::arg("positions_m"),
          "add_position for each row of an (n, 2) array in turn; a row of two NaN is a step with no "
          "measurement (add_missing), as study_inputs writes a denied fix.")
      .def("add_missing", &estimation::IntentionEstimator::add_missing,
           "A step with no measurement: the maneuver in force is dropped unfinished.")
      .def(
          "estimate", [](const estimation::IntentionEstimator& e) { return estimate_dict(e.estimate()); },
          "The estimated pdf parameters (Table III) and the sample counts they rest on, as a dict.")
      .def_property_readonly("detected_switch_steps", &estimation::IntentionEstimator::detected_switch_steps);
}

}  // namespace

void bind_estimation(py::module_ estimation) {
  bind_local_filter(estimation);
  bind_remote_estimators(estimation);
  bind_intention(estimation);
}

}  // namespace acda::python
