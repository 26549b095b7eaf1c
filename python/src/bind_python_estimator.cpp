// A remote estimator written in Python, registered by name in the estimation study's registry beside the
// library's: Table I (acda.studies.table1) runs it in its modes on the same realisations, and the swarm's
// tracking predictor can track each neighbour with it (sim::NeighbourTracking::estimator).
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <Eigen/Core>

#include "acda/choice.hpp"
#include "acda/error.hpp"
#include "acda/estimation/remote_estimator.hpp"
#include "acda/sim/estimation_study.hpp"
#include "bindings.hpp"
#include "python_component.hpp"

namespace py = pybind11;

namespace acda::python {
namespace {

/// A Python object's estimate: its `state` (3 floats) and `covariance` (3 x 3), read under the lock and
/// refused (acda::InvalidArgument naming the estimator and the attribute) when of another shape.
template <class Value>
Value read_attribute(const py::object& object, const char* attribute, const std::string& name) {
  try {
    return object.attr(attribute).cast<Value>();
  } catch (const py::cast_error&) {
    throw InvalidArgument(
        "remote estimator \"" + name + "\"", attribute,
        std::string("must be ") +
            (Value::SizeAtCompileTime == 3 ? "3 floats: [x (m), y (m), heading (rad)]" : "a (3, 3) array"));
  }
}

/// A remote estimator whose steps are a Python object's: initialize(mean, covariance),
/// step(gps_m, rssi_dbm, local_position_m, local_antenna_heading_rad, remote_antenna_heading_rad), the
/// attributes state and covariance, report() when it has one. Each call takes the interpreter's lock.
class PythonRemoteEstimator final : public estimation::RemoteEstimator {
 public:
  PythonRemoteEstimator(std::string name, py::object object)
      : name_(std::move(name)), object_(std::move(object)) {}
  std::string name() const override { return name_; }
  void initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance) override {
    py::gil_scoped_acquire gil;
    object_.get().attr("initialize")(Eigen::Vector3d(mean), covariance);
  }
  void step(const estimation::RemoteObservation& observation) override {
    py::gil_scoped_acquire gil;
    const estimation::LinkGeometry& g = observation.geometry;
    object_.get().attr("step")(observation.gps_m, observation.rssi_dbm, g.local_position_m,
                               g.local_antenna_heading_rad, g.remote_antenna_heading_rad);
  }
  model::UavState state() const override {
    py::gil_scoped_acquire gil;
    return read_attribute<Eigen::Vector3d>(object_.get(), "state", name_);
  }
  Eigen::Matrix3d covariance() const override {
    py::gil_scoped_acquire gil;
    return read_attribute<Eigen::Matrix3d>(object_.get(), "covariance", name_);
  }
  std::string report() const override {
    py::gil_scoped_acquire gil;
    return py::hasattr(object_.get(), "report") ? object_.get().attr("report")().cast<std::string>() : "";
  }

 private:
  std::string name_;
  HeldObject object_;
};

void register_remote_estimator(const std::string& name, const std::string& description,
                               const py::function& factory, const std::vector<std::string>& modes) {
  if (modes.empty())
    throw InvalidArgument(
        "modes", "[]",
        "must name at least one of " + joined_names(choice_names<estimation::MeasurementMode>()));
  std::vector<estimation::MeasurementMode> rows;
  for (std::size_t i = 0; i < modes.size(); ++i)
    rows.push_back(parse_choice<estimation::MeasurementMode>("modes[" + std::to_string(i) + "]", modes[i]));
  sim::RemoteEstimatorFactory made{
      [name, make = python_factory("remote estimator", name, factory, "step")](
          const sim::RemoteEstimatorRequest& request) -> std::unique_ptr<estimation::RemoteEstimator> {
        return std::make_unique<PythonRemoteEstimator>(name, make(request.seed));
      },
      rows};
  sim::remote_estimator_registry().add(name, description, std::move(made));
}

}  // namespace

void bind_python_estimator(py::module_ estimation) {
  estimation.def(
      "register_remote_estimator", &register_remote_estimator, py::arg("name"), py::arg("description"),
      py::arg("factory"), py::arg("modes") = std::vector<std::string>{"gps", "rssi", "fused"},
      "Registers a remote estimator of yours by name (remote_estimators() lists it; "
      "acda.studies.table1(estimators=[...]) runs it). factory(seed) is called for each row of each "
      "realisation (seed: the realisation's) and returns an object with initialize(mean, covariance), "
      "step(gps_m, rssi_dbm, local_position_m, local_antenna_heading_rad, remote_antenna_heading_rad) (gps_m "
      "and rssi_dbm None where the mode or the data has none) and the attributes state (3,) and covariance "
      "(3, 3); report() is optional. modes: its Table I rows, of gps, rssi, fused. A name already registered "
      "is refused.");
}

}  // namespace acda::python
