// Antenna controllers written in Python, registered by name beside the library's, and Table II from Python
// with its per-realisation metrics as numpy arrays.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "acda/control/antenna_controller.hpp"
#include "acda/sim/estimation_study.hpp"
#include "acda/studies/table2.hpp"
#include "bindings.hpp"
#include "config_keys.hpp"
#include "python_component.hpp"

namespace py = pybind11;

namespace acda::python {
namespace {

/// A controller whose commands come from a Python object's command(input) (and reset(), when it has one).
/// The studies call it from their worker threads: each call takes the interpreter's lock.
class PythonController final : public control::AntennaController {
 public:
  PythonController(std::string name, py::object object)
      : name_(std::move(name)), object_(std::move(object)) {}
  std::string name() const override { return name_; }
  void reset() override {
    py::gil_scoped_acquire gil;
    if (py::hasattr(object_.get(), "reset"))
      object_.get().attr("reset")();
  }
  double command(const control::ControllerInput& input) override {
    py::gil_scoped_acquire gil;
    return object_.get().attr("command")(input).cast<double>();
  }

 private:
  std::string name_;
  HeldObject object_;
};

void register_controller(const std::string& name, const std::string& description,
                         const py::function& factory) {
  studies::controller_registry().add(
      name, description,
      [name, make = python_factory("controller", name, factory, "command")](
          const studies::ControllerRequest& request) -> std::unique_ptr<control::AntennaController> {
        return std::make_unique<PythonController>(name, make(request.uav));
      });
}

/// Per arm, per realisation: the metrics of realizations.csv as numpy arrays.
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
  table["seeds"] = py::array_t<std::uint64_t>(count, result.seeds.data());
  table["arms"] = arms;
  return table;
}

/// Per row (estimator and mode): table1.csv's columns, and the per-realisation mean errors (paired across
/// rows on the seeds).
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
    rows.append(columns);
  }
  py::dict table;
  table["seeds"] =
      py::array_t<std::uint64_t>(static_cast<py::ssize_t>(result.seeds.size()), result.seeds.data());
  table["rows"] = rows;
  return table;
}

}  // namespace

void bind_control(py::module_ control) {
  py::class_<model::Maneuver>(control, "Maneuver", "A maneuver: speed (m/s) and curvature (1/m).")
      .def_readonly("speed_mps", &model::Maneuver::speed_mps)
      .def_readonly("curvature_per_m", &model::Maneuver::curvature_per_m)
      .def_property_readonly("turn_rate_radps", &model::Maneuver::turn_rate_radps);
  py::class_<control::ControllerInput>(control, "ControllerInput",
                                       "What one UAV has at step k when it commands its antenna's rate.")
      .def_readonly("step", &control::ControllerInput::step)
      .def_readonly("time_s", &control::ControllerInput::time_s)
      .def_readonly("step_s", &control::ControllerInput::step_s)
      .def_readonly("own_gps_m", &control::ControllerInput::own_gps_m, "(x, y) array, or None when denied")
      .def_readonly("remote_gps_m", &control::ControllerInput::remote_gps_m,
                    "(x, y) array, or None when denied")
      .def_readonly("rssi_measured_dbm", &control::ControllerInput::rssi_measured_dbm)
      .def_readonly("own_maneuver", &control::ControllerInput::own_maneuver)
      .def_readonly("antenna_heading_rad", &control::ControllerInput::antenna_heading_rad)
      .def_readonly("remote_antenna_aim_rad", &control::ControllerInput::remote_antenna_aim_rad);
  control.def("register_controller", &register_controller, py::arg("name"), py::arg("description"),
              py::arg("factory"),
              "Registers a controller written in Python: factory(uav) (uav 0 or 1) returns an object with "
              "command(input: ControllerInput) -> float, the commanded antenna rate (rad/s), and optionally "
              "reset(). Every study can then name it (acda.studies.table2).");
}

void bind_studies(py::module_ studies) {
  studies.def(
      "table1",
      [](const app::Config& config, int realizations, std::uint64_t seed, int jobs) {
        sim::EstimationStudyOptions study = config.estimation;
        study.first_seed = seed;
        study.realizations = realizations;
        study.jobs = jobs;
        sim::EstimationStudyResult result;
        {
          py::gil_scoped_release release;
          result = sim::run_estimation_study(config.scenario, study);
        }
        return table1_arrays(result);
      },
      py::arg("config"), py::arg("realizations") = 10, py::arg("seed") = 1, py::arg("jobs") = 1,
      "Table I (acda estimate): every remote estimator in each of its modes, and the local filter, on the "
      "same "
      "seeds. Returns {'seeds': (R,), 'rows': [{'estimator', 'mode', 'description', 'mean_error_m', "
      "'standard_error_m', 'worst_error_over_separation', 'diverged_realizations', 'errors_m': (R,)}]} "
      "(table1.csv's columns, and the per-realisation errors).");
  studies.def(
      "table2",
      [](const app::Config& config, int realizations, std::uint64_t seed,
         std::optional<std::vector<std::string>> names, int jobs) {
        studies::Table2Spec spec;
        spec.control = config.control;
        spec.first_seed = seed;
        spec.realizations = realizations;
        spec.jobs = jobs;
        if (names)
          spec.controllers = *names;
        sim::ExperimentResult result;
        {
          py::gil_scoped_release release;
          result = studies::run_table2(config.scenario, spec);
        }
        return table2_arrays(result);
      },
      py::arg("config"), py::arg("realizations") = 10, py::arg("seed") = 1,
      py::arg("controllers") = py::none(), py::arg("jobs") = 1,
      "Table II (acda control): every controller (Table II's, or the registered names given) on the same "
      "seeds. "
      "Returns {'seeds': (R,), 'arms': {name: {'rssi_true_mean_dbm': (R,), 'rssi_measured_mean_dbm': (R, 2), "
      "'angle_error_rad': (R, 2)}}}, realisation by realisation (realizations.csv).");
}

}  // namespace acda::python
