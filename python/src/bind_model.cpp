// The radio models from Python, vectorised over numpy arrays: the antenna's gain pattern (eq. 11), the
// free-space term and the RSSI of the link (eq. 10), the optimal heading (eqs. 12-13); and the paper's
// mappings of the remote UAV's maneuver as built-in callables of acda.uq.expectation (no Python per point).
#include <algorithm>
#include <string>
#include <utility>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <Eigen/Core>

#include "acda/error.hpp"
#include "acda/model/antenna.hpp"
#include "acda/model/link.hpp"
#include "acda/model/paper_mappings.hpp"
#include "acda/uq/expectation.hpp"
#include "bindings.hpp"
#include "config_keys.hpp"
#include "uav_of.hpp"

namespace py = pybind11;

namespace acda::python {
namespace {

using Positions = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;
/// A numpy input as C-order float64 (a strided view, e.g. a record array's column, is copied).
using Input = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// (n, 2) positions, or one (2,) position repeated n times; `field` names it in the error.
Positions positions_of(const Input& array, py::ssize_t n, const std::string& field) {
  Positions out(n, 2);
  if (array.ndim() == 1 && array.shape(0) == 2) {
    out.col(0).setConstant(array.at(0));
    out.col(1).setConstant(array.at(1));
    return out;
  }
  if (array.ndim() != 2 || array.shape(1) != 2 || array.shape(0) != n)
    throw InvalidArgument(field,
                          "an array of shape " + py::str(py::cast(array.request().shape)).cast<std::string>(),
                          "must be (" + std::to_string(n) + ", 2) or (2,)");
  const auto view = array.unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i)
    out.row(i) << view(i, 0), view(i, 1);
  return out;
}

/// The number of rows of a link's inputs: that of the (n, 2) position arrays, 1 when both are (2,).
py::ssize_t rows_of(const Input& a, const Input& b) {
  for (const auto* array : {&a, &b})
    if (array->ndim() == 2)
      return array->shape(0);
  return 1;
}

/// eq. (10) for n pairs of link ends; headings broadcast like numpy's (n,) or scalars.
py::array_t<double> rssi_of(const model::LinkBudget& link, const model::AntennaInEnvironment& antenna_a,
                            const model::AntennaInEnvironment& antenna_b, const Input& position_a,
                            const Input& heading_a, const Input& position_b, const Input& heading_b) {
  link.validate("link.");
  antenna_a.validate("antenna_a.");
  antenna_b.validate("antenna_b.");
  const py::ssize_t n = rows_of(position_a, position_b);
  const Positions a = positions_of(position_a, n, "position_a");
  const Positions b = positions_of(position_b, n, "position_b");
  const auto headings = [n](const Input& h, const std::string& field) {
    if (h.size() != 1 && h.size() != n)
      throw InvalidArgument(field, std::to_string(h.size()) + " values",
                            "must be one, or one per position (" + std::to_string(n) + ")");
    return [h, n1 = h.size() == 1](py::ssize_t i) { return h.data()[n1 ? 0 : i]; };
  };
  const auto ha = headings(heading_a, "heading_a"), hb = headings(heading_b, "heading_b");
  py::array_t<double> out(n);
  auto values = out.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i)
    values(i) = model::rssi_dbm(link, {a.row(i).transpose(), ha(i), &antenna_a},
                                {b.row(i).transpose(), hb(i), &antenna_b});
  return out;
}

/// The mean of a built-in mapping of the maneuver (speed, curvature) over the whole set, in C++.
template <class Mapping>
py::array_t<double> mean_of(const uq::WeightedPoints& points, const Mapping& mapping) {
  if (points.dimension() != 2)
    throw InvalidArgument("expectation", std::to_string(points.dimension()) + " inputs",
                          "a maneuver mapping takes 2: speed (m/s), curvature (1/m)");
  const model::UavState mean = uq::expectation(mapping, points).mean;
  py::array_t<double> out(3);
  std::copy_n(mean.data(), 3, out.mutable_data());
  return out;
}

void bind_patterns(py::module_ model) {
  py::class_<model::AntennaPattern>(
      model, "AntennaPattern",
      "The Hansen-Woodyard end-fire gain pattern of eq. (11), normalised so the "
      "gain is gain_max_dbi on the beam axis.")
      .def(py::init([](int elements, double spacing, double gain_max, double gain_min) {
             model::AntennaPattern p{elements, spacing, gain_max, gain_min};
             p.validate("pattern.");
             return p;
           }),
           py::arg("element_count") = 8, py::arg("element_spacing_wavelengths") = 0.1,
           py::arg("gain_max_dbi") = 13.0, py::arg("gain_min_dbi") = -10.0)
      .def_readonly("element_count", &model::AntennaPattern::element_count)
      .def_readonly("element_spacing_wavelengths", &model::AntennaPattern::element_spacing_wavelengths)
      .def_readonly("gain_max_dbi", &model::AntennaPattern::gain_max_dbi)
      .def_readonly("gain_min_dbi", &model::AntennaPattern::gain_min_dbi)
      .def("array_factor", py::vectorize(&model::AntennaPattern::array_factor), py::arg("offset_rad"),
           "AF(offset), offset = gamma - theta in rad (numpy arrays elementwise); AF(0) = 1.")
      .def("gain_dbi", py::vectorize(&model::AntennaPattern::gain_dbi), py::arg("offset_rad"),
           "The gain (dBi) at offset_rad from the beam axis (numpy arrays elementwise).");
  py::class_<model::AntennaInEnvironment>(
      model, "AntennaInEnvironment",
      "An antenna in its environment: its pattern and theta_env, the shift of its best direction away from "
      "the line of sight (eqs. 12-13).")
      .def(py::init([](const model::AntennaPattern& pattern, double shift) {
             model::AntennaInEnvironment a{pattern, shift};
             a.validate("antenna.");
             return a;
           }),
           py::arg("pattern") = model::AntennaPattern{}, py::arg("environment_shift_rad") = 0.0)
      .def_readonly("pattern", &model::AntennaInEnvironment::pattern)
      .def_readonly("environment_shift_rad", &model::AntennaInEnvironment::environment_shift_rad);
  py::class_<model::LinkBudget>(model, "LinkBudget",
                                "The radio of both ends: P_t, the carrier, Friis's near limit.")
      .def(py::init([](double power, double frequency, double min_distance) {
             model::LinkBudget l{power, frequency, min_distance};
             l.validate("link.");
             return l;
           }),
           py::arg("tx_power_dbm") = 20.0, py::arg("carrier_frequency_hz") = 5.8e9,
           py::arg("min_distance_m") = 1.0)
      .def_readonly("tx_power_dbm", &model::LinkBudget::tx_power_dbm)
      .def_readonly("carrier_frequency_hz", &model::LinkBudget::carrier_frequency_hz)
      .def_readonly("min_distance_m", &model::LinkBudget::min_distance_m)
      .def_property_readonly("wavelength_m", &model::LinkBudget::wavelength_m)
      .def("free_space_gain_db", py::vectorize(&model::LinkBudget::free_space_gain_db), py::arg("distance_m"),
           "20 log10(lambda / (4 pi d)), d clamped below at min_distance_m (numpy arrays elementwise).");
}

void bind_link(py::module_ model) {
  model.def("rssi_dbm", &rssi_of, py::arg("link"), py::arg("antenna_a"), py::arg("antenna_b"),
            py::arg("position_a"), py::arg("heading_a"), py::arg("position_b"), py::arg("heading_b"),
            "Noise-free RSSI (dBm) of eq. (10) for n link ends at once: positions (n, 2) or (2,), antenna "
            "headings (n,) or scalars (rad). Returns (n,).");
  model.def(
      "optimal_antenna_heading",
      [](const Input& own, const Input& other, double shift) {
        const py::ssize_t n = rows_of(own, other);
        const Positions a = positions_of(own, n, "own_position"),
                        b = positions_of(other, n, "other_position");
        py::array_t<double> out(n);
        for (py::ssize_t i = 0; i < n; ++i)
          out.mutable_at(i) =
              model::optimal_antenna_heading(a.row(i).transpose(), b.row(i).transpose(), shift);
        return out;
      },
      py::arg("own_position"), py::arg("other_position"), py::arg("environment_shift_rad"),
      "gamma of eqs. (12)-(13) for n positions at once: atan2(dy, dx) + shift, wrapped to (-pi, pi].");
  model.def(
      "link_of", [](const app::Config& c) { return c.scenario.link; }, py::arg("config"),
      "The config's link budget ([link]).");
  model.def(
      "antenna_of", [](const app::Config& c, int uav) { return uav_of(c, uav).antenna; }, py::arg("config"),
      py::arg("uav"), "UAV 1's or 2's antenna in its environment, as the config has it.");
}

void bind_mappings(py::module_ model, py::module_ uq) {
  py::class_<model::OneStepPrediction>(
      model, "OneStepPrediction",
      "eq. (18): the remote UAV's state [x, y, heading] one step after a switch to the maneuver (speed, "
      "curvature); a built-in mapping of acda.uq.expectation.")
      .def(py::init([](const Eigen::Vector3d& state, double step_s) {
             if (!(step_s > 0.0))
               throw InvalidArgument("step_s", std::to_string(step_s), "must be > 0");
             return model::OneStepPrediction{state, step_s};
           }),
           py::arg("state"), py::arg("step_s") = 1.0)
      .def_readonly("state", &model::OneStepPrediction::state)
      .def_readonly("step_s", &model::OneStepPrediction::step_s);
  py::class_<model::MultiStepPrediction>(
      model, "MultiStepPrediction", "The state after `steps` steps of the same maneuver (speed, curvature).")
      .def(py::init([](const Eigen::Vector3d& state, double step_s, int steps) {
             if (!(step_s > 0.0))
               throw InvalidArgument("step_s", std::to_string(step_s), "must be > 0");
             if (steps < 0)
               throw InvalidArgument("steps", std::to_string(steps), "must be >= 0");
             return model::MultiStepPrediction{state, step_s, steps};
           }),
           py::arg("state"), py::arg("step_s") = 1.0, py::arg("steps") = 5)
      .def_readonly("state", &model::MultiStepPrediction::state)
      .def_readonly("steps", &model::MultiStepPrediction::steps);
  // Overloads of acda.uq.expectation after the one of a Python callable (these are not callable).
  const char* doc =
      "sum_j w_j g(x_j) of a built-in mapping over the set's (speed, curvature) points, in C++.";
  uq.def("expectation", &mean_of<model::OneStepPrediction>, py::arg("points"), py::arg("f"), doc);
  uq.def("expectation", &mean_of<model::MultiStepPrediction>, py::arg("points"), py::arg("f"), doc);
}

}  // namespace

void bind_model(py::module_ model, py::module_ uq) {
  bind_patterns(model);
  bind_link(model);
  bind_mappings(model, uq);
}

}  // namespace acda::python
