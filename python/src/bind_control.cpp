// Antenna controllers from Python: their input, one written in Python registered by name beside the
// library's, a policy optimiser written in Python registered the same way, and the learned controller's
// trace.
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
#include "acda/control/learned_controller.hpp"
#include "acda/control/optimizer_registry.hpp"
#include "acda/learning/fit_summary.hpp"
#include "acda/sim/experiment.hpp"
#include "acda/studies/table2.hpp"
#include "bindings.hpp"
#include "config_keys.hpp"
#include "python_component.hpp"
#include "study_tables.hpp"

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

/// A policy optimiser whose search is a Python object's maximize(value, rate_limit, initial_rate): it calls
/// value(u) as often as it likes; the best rate evaluated is the answer (PolicyOptimizer). The studies call
/// it from their worker threads: each search takes the interpreter's lock.
class PythonOptimizer final : public control::PolicyOptimizer {
 public:
  PythonOptimizer(std::string name, const control::PolicyOptimizerOptions& options, py::object object)
      : PolicyOptimizer(options), name_(std::move(name)), object_(std::move(object)) {}
  std::string name() const override { return name_; }

 private:
  void search(control::CountedObjective& objective, double rate_limit_radps, double initial_rate_radps,
              control::PolicyOptimizationSummary& summary) override {
    py::gil_scoped_acquire gil;
    const py::cpp_function value([&objective](double rate_radps) { return objective.value(rate_radps); });
    object_.get().attr("maximize")(value, rate_limit_radps, initial_rate_radps);
    summary.termination = control::PolicyTermination::converged;
    summary.iterations = objective.evaluations();
    summary.message = "Python optimiser " + name_;
  }

  std::string name_;
  HeldObject object_;
};

void register_optimizer(const std::string& name, const std::string& description,
                        const py::function& factory) {
  control::optimizer_registry().add(
      name, description,
      [name, make = python_factory("optimizer", name, factory, "maximize")](
          const control::PolicyOptimizerOptions& options) -> std::unique_ptr<control::PolicyOptimizer> {
        py::object made;
        {
          py::gil_scoped_acquire gil;
          py::dict given;
          given["rate_tolerance_radps"] = options.rate_tolerance_radps;
          given["max_evaluations"] = options.max_evaluations;
          made = make(given);
        }
        return std::make_unique<PythonOptimizer>(name, options, std::move(made));
      });
}

/// The learned controller's trace, step by step, as numpy columns (steps.csv's learned columns and more).
py::dict trace_arrays(const std::vector<control::LearnedControlStep>& trace) {
  py::dict d;
  d["step"] = column(trace, [](const auto& t) { return t.step; });
  d["time_s"] = column(trace, [](const auto& t) { return t.time_s; });
  d["learning"] = column(trace, [](const auto& t) { return t.learning; });
  d["initialized"] = column(trace, [](const auto& t) { return t.initialized; });
  d["gps_used"] = column(trace, [](const auto& t) { return t.gps_used; });
  d["learned_gain_max_dbi"] = column(trace, [](const auto& t) { return t.parameters.gain_max_dbi; });
  d["learned_gain_min_dbi"] = column(trace, [](const auto& t) { return t.parameters.gain_min_dbi; });
  d["learned_environment_shift_rad"] =
      column(trace, [](const auto& t) { return t.parameters.environment_shift_rad; });
  d["fit"] = column(trace, [](const auto& t) { return std::string(learning::to_string(t.fit)); });
  for (int i = 0; i < 3; ++i) {
    static const char* const kAxis[3] = {"x_m", "y_m", "heading_rad"};
    d[py::str(std::string("local_estimate_") + kAxis[i])] =
        column(trace, [i](const auto& t) { return t.local_estimate[i]; });
    d[py::str(std::string("remote_estimate_") + kAxis[i])] =
        column(trace, [i](const auto& t) { return t.remote_estimate[i]; });
  }
  d["derived_optimal_heading_rad"] =
      column(trace, [](const auto& t) { return t.derived_optimal_heading_rad; });
  d["lobe_centre_rad"] = column(trace, [](const auto& t) { return t.lobe_centre_rad; });
  d["commanded_rate_radps"] = column(trace, [](const auto& t) { return t.commanded_rate_radps; });
  d["policy"] = column(trace, [](const auto& t) { return std::string(control::to_string(t.policy)); });
  d["policy_iterations"] = column(trace, [](const auto& t) { return t.policy_iterations; });
  d["value_evaluations"] = column(trace, [](const auto& t) { return t.value_evaluations; });
  return d;
}

/// One realisation with the registered controller `name` on both UAVs: each UAV's learned trace.
py::list learned_traces(const app::Config& config, std::uint64_t seed, const std::string& name) {
  const studies::ControllerFactory make = studies::controller_registry().factory("controller", name);
  const sim::ExperimentArm arm{name, [&](const sim::Scenario& scenario, int uav) {
                                 return make({scenario, uav, config.control});
                               }};
  sim::RealizationRun run;
  {
    py::gil_scoped_release release;
    run = sim::run_realization(config.scenario, arm, seed);
  }
  py::list traces;
  for (const auto& controller : run.controllers) {
    const auto* learned = dynamic_cast<const control::LearnedController*>(controller.get());
    if (learned == nullptr)
      throw InvalidArgument("controller", name,
                            "must be a learned controller (learned-rssi, learned-fused, ...)");
    traces.append(trace_arrays(learned->trace()));
  }
  return traces;
}

}  // namespace

void bind_control(py::module_ control) {
  py::class_<model::Maneuver>(control, "Maneuver", "A maneuver: speed (m/s) and curvature (1/m).")
      .def_readonly("speed_mps", &model::Maneuver::speed_mps)
      .def_readonly("curvature_per_m", &model::Maneuver::curvature_per_m)
      .def_property_readonly("turn_rate_radps", &model::Maneuver::turn_rate_radps)
      .def("__repr__", [](const model::Maneuver& m) {
        return "Maneuver(speed_mps=" + std::to_string(m.speed_mps) +
               ", curvature_per_m=" + std::to_string(m.curvature_per_m) + ")";
      });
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
  control.def(
      "register_optimizer", &register_optimizer, py::arg("name"), py::arg("description"), py::arg("factory"),
      "Registers a policy optimiser written in Python: factory(options) (a dict: rate_tolerance_radps, "
      "max_evaluations) returns an object with maximize(value, rate_limit, initial_rate), which calls "
      "value(u) -> float (the value of eq. 25 at the antenna rate u, rad/s) at rates in [-rate_limit, "
      "rate_limit]; the best rate it evaluated is its answer. The solver comparison "
      "(acda.studies.compare_solvers) and the learned controllers (control.optimizer) can then name "
      "it.");
  control.def(
      "learned_trace", &learned_traces, py::arg("config"), py::arg("seed") = 1,
      py::arg("controller") = "learned-rssi",
      "One realisation (the flight of acda.sim.simulate with the same seed) with a learned controller "
      "on both UAVs: per UAV, the controller's trace step by step as numpy columns (learning phase, "
      "learned environment, estimates, derived optimal heading, command, policy iterations).");
}

}  // namespace acda::python
