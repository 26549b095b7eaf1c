// A UAV's maneuver process written in Python (how its maneuvers unfold in the simulated flight), registered
// by name in the library's registry, so that a config names it (uavN.mobility.process) and every study flies
// it; and the mobility model it is given.
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "acda/error.hpp"
#include "acda/model/maneuver_process.hpp"
#include "acda/model/mobility.hpp"
#include "bindings.hpp"
#include "config_keys.hpp"
#include "python_component.hpp"
#include "uav_of.hpp"

namespace py = pybind11;

namespace acda::python {
namespace {

using Column = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// The process of a Python object's sample(mobility, steps, step_s, seed) -> (speed (steps,), curvature
/// (steps,)) or (speed, curvature, switched (steps,)); seed is one draw of the UAV's stream, so the flight
/// depends on the realisation's seed alone. Without `switched`, a step switches where its maneuver differs
/// from the previous one's.
class PythonManeuverProcess final : public model::ManeuverProcess {
 public:
  PythonManeuverProcess(std::string name, py::object object)
      : name_(std::move(name)), object_(std::move(object)) {}
  std::string name() const override { return name_; }
  model::ManeuverSchedule sample(const model::MobilityModel& mobility, int steps, double step_s,
                                 Rng& rng) const override {
    const std::uint64_t seed = rng();
    py::gil_scoped_acquire gil;
    const py::object result = object_.get().attr("sample")(mobility, steps, step_s, seed);
    const std::string where = "maneuver process \"" + name_ + "\"";
    const auto tuple = py::reinterpret_borrow<py::tuple>(result);
    if (!py::isinstance<py::tuple>(result) || (tuple.size() != 2 && tuple.size() != 3))
      throw InvalidArgument(where, "sample()'s result",
                            "must be (speed, curvature) or (speed, curvature, switched)");
    const auto column = [&](std::size_t i, const char* what) {
      const auto array = Column::ensure(tuple[i]);
      if (!array || array.ndim() != 1 || array.shape(0) != steps)
        throw InvalidArgument(where, std::string("sample()'s ") + what,
                              "must be an array of " + std::to_string(steps) + " values, one per step");
      return array;
    };
    const Column speed = column(0, "speed"), curvature = column(1, "curvature");
    model::ManeuverSchedule schedule;
    for (int k = 0; k < steps; ++k) {
      const model::Maneuver m{speed.at(k), curvature.at(k)};
      if (!std::isfinite(m.speed_mps) || m.speed_mps < 0.0 || !std::isfinite(m.curvature_per_m))
        throw InvalidArgument(where, "step " + std::to_string(k) + "'s maneuver",
                              "must have a finite speed >= 0 and a finite curvature");
      schedule.maneuvers.push_back(m);
    }
    const std::optional<Column> switched =
        tuple.size() == 3 ? std::optional<Column>(column(2, "switched")) : std::nullopt;
    for (int k = 0; k < steps; ++k) {
      const bool changed =
          k > 0 && (schedule.maneuvers[k].speed_mps != schedule.maneuvers[k - 1].speed_mps ||
                    schedule.maneuvers[k].curvature_per_m != schedule.maneuvers[k - 1].curvature_per_m);
      schedule.switched.push_back(k > 0 && (switched ? switched->at(k) != 0.0 : changed) ? 1 : 0);
    }
    return schedule;
  }

 private:
  std::string name_;
  HeldObject object_;
};

void register_maneuver_process(const std::string& name, const std::string& description,
                               const py::function& factory) {
  model::maneuver_process_registry().add(
      name, description,
      [name, make = python_factory("maneuver process", name, factory,
                                   "sample")]() -> std::shared_ptr<const model::ManeuverProcess> {
        return std::make_shared<const PythonManeuverProcess>(name, make());
      });
}

}  // namespace

void bind_maneuver_process(py::module_ model) {
  py::class_<model::MobilityModel>(
      model, "MobilityModel",
      "One UAV's maneuver pdfs (eqs. 1-3): a new maneuver's speed and curvature, switches at rate lambda.")
      .def_property_readonly("maneuver_distribution", &model::MobilityModel::maneuver_distribution,
                             "The new maneuver's joint pdf: speed (m/s), curvature (1/m).")
      .def_readonly("switch_rate_per_s", &model::MobilityModel::switch_rate_per_s)
      .def_property_readonly("mean_duration_s", &model::MobilityModel::mean_duration_s)
      .def_property_readonly("mean_speed_mps", &model::MobilityModel::mean_speed_mps)
      .def_property_readonly("mean_curvature_per_m", &model::MobilityModel::mean_curvature_per_m);
  model.def(
      "mobility_of", [](const app::Config& c, int uav) { return uav_of(c, uav).mobility; }, py::arg("config"),
      py::arg("uav"), "UAV 1's or 2's maneuver pdfs, as the config has them.");
  model.def(
      "register_maneuver_process", &register_maneuver_process, py::arg("name"), py::arg("description"),
      py::arg("factory"),
      "Registers a maneuver process written in Python: factory() returns an object with "
      "sample(mobility: MobilityModel, steps: int, step_s: float, seed: int) -> (speed, curvature) or "
      "(speed, curvature, switched), arrays of one value per step (the maneuver in force from step k); "
      "seed is drawn from the realisation's stream (seed numpy's generator with it). A config then names "
      "it (uavN.mobility.process) and every study flies it.");
  model.def(
      "maneuver_processes",
      [] {
        std::vector<py::tuple> rows;
        for (const auto& entry : model::maneuver_process_registry().entries())
          rows.push_back(py::make_tuple(entry.name, entry.description));
        return rows;
      },
      "Every registered maneuver process: (name, description).");
}

}  // namespace acda::python
