// acda's configuration (the command line's config file: the same keys, defaults and messages) and one
// simulated realisation, from Python: a Config from TOML text, a file or a nested dict, and simulate()
// returning trajectory.csv as a numpy record array.
#include <array>
#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <toml++/toml.h>

#include "acda/error.hpp"
#include "acda/sim/simulator.hpp"
#include "acda/studies/table2.hpp"
#include "bindings.hpp"
#include "config_file.hpp"
#include "output_trajectory.hpp"

namespace py = pybind11;

namespace acda::python {
namespace {

/// A TOML node of a Python value: bool, int, float, str, a list of them, or a dict (a table).
toml::table toml_table(const py::dict& dict, const std::string& prefix);

void insert_value(toml::table& table, const std::string& key, const py::handle& value,
                  const std::string& where);

toml::array toml_array(const py::list& list, const std::string& where) {
  toml::table holder;
  toml::array array;
  for (std::size_t i = 0; i < list.size(); ++i) {
    insert_value(holder, "item", list[i], where + "[" + std::to_string(i) + "]");
    array.push_back(std::move(*holder.get("item")));
    holder.clear();
  }
  return array;
}

void insert_value(toml::table& table, const std::string& key, const py::handle& value,
                  const std::string& where) {
  if (py::isinstance<py::bool_>(value))
    table.insert_or_assign(key, value.cast<bool>());
  else if (py::isinstance<py::int_>(value))
    table.insert_or_assign(key, value.cast<std::int64_t>());
  else if (py::isinstance<py::float_>(value))
    table.insert_or_assign(key, value.cast<double>());
  else if (py::isinstance<py::str>(value))
    table.insert_or_assign(key, value.cast<std::string>());
  else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value))
    table.insert_or_assign(key, toml_array(py::list(py::reinterpret_borrow<py::object>(value)), where));
  else if (py::isinstance<py::dict>(value))
    table.insert_or_assign(key, toml_table(value.cast<py::dict>(), where + "."));
  else
    throw InvalidArgument(where, py::str(py::repr(value)).cast<std::string>(),
                          "must be a bool, int, float, str, list or dict");
}

toml::table toml_table(const py::dict& dict, const std::string& prefix) {
  toml::table table;
  for (const auto& [key, value] : dict) {
    if (!py::isinstance<py::str>(key))
      throw InvalidArgument(prefix + "<key>", py::str(py::repr(key)).cast<std::string>(), "must be a str");
    const std::string name = key.cast<std::string>();
    insert_value(table, name, value, prefix + name);
  }
  return table;
}

app::Config config_from_dict(const py::dict& dict, const std::string& source) {
  std::ostringstream text;
  text << toml_table(dict, "");
  return app::parse_config(text.str(), source);
}

/// A Python value of a TOML node (the inverse of insert_value).
py::object python_value(const toml::node& node) {
  if (const auto* table = node.as_table()) {
    py::dict dict;
    for (const auto& [key, value] : *table)
      dict[py::str(std::string(key.str()))] = python_value(value);
    return dict;
  }
  if (const auto* array = node.as_array()) {
    py::list list;
    for (const toml::node& item : *array)
      list.append(python_value(item));
    return list;
  }
  if (const auto* b = node.as_boolean())
    return py::bool_(b->get());
  if (const auto* i = node.as_integer())
    return py::int_(i->get());
  if (const auto* f = node.as_floating_point())
    return py::float_(f->get());
  return py::str(node.value_or(std::string()));
}

/// Every key of the config as a nested dict of its tables (what config_from_dict reads back).
py::dict config_to_dict(const app::Config& config) {
  return python_value(toml::parse(app::format_config(config))).cast<py::dict>();
}

void save_config(const app::Config& config, const std::string& path) {
  std::ofstream file(path);
  file << app::format_config(config);
  file.close();
  if (!file)
    throw InvalidArgument("path", path, "must be a file that can be written");
}

/// The record dtype of trajectory.csv's rows: a float64 field per column, in its order. Made once and never
/// released (a static is destroyed after the interpreter).
const py::dtype& trajectory_dtype() {
  static const py::dtype* dtype = [] {
    py::list fields;
    for (const app::TrajectoryColumn& column : app::trajectory_columns())
      fields.append(py::make_tuple(column.name, "f8"));
    return new py::dtype(py::dtype::from_args(fields));
  }();
  return *dtype;
}

/// trajectory.csv as a numpy record array, a record per step, a float64 field per column (NaN where the CSV
/// has an empty cell): one array made per realisation.
py::array trajectory_records(const sim::Realization& realization) {
  const auto& columns = app::trajectory_columns();
  const auto steps = static_cast<py::ssize_t>(realization.steps.size());
  py::array records(trajectory_dtype(), std::vector<py::ssize_t>{steps});
  auto* out = static_cast<double*>(records.mutable_data());
  for (py::ssize_t k = 0; k < steps; ++k)
    for (const app::TrajectoryColumn& column : columns)
      *out++ = column.value(realization.steps[static_cast<std::size_t>(k)]).value_or(std::nan(""));
  return records;
}

sim::Realization simulate(const app::Config& config, std::uint64_t seed, const std::string& controller) {
  const studies::ControllerFactory make = studies::controller_registry().factory("controller", controller);
  std::array<std::unique_ptr<control::AntennaController>, sim::kUavCount> controllers;
  std::array<control::AntennaController*, sim::kUavCount> driving{};
  for (std::size_t uav = 0; uav < sim::kUavCount; ++uav) {
    controllers[uav] = make({config.scenario, static_cast<int>(uav), config.control});
    driving[uav] = controllers[uav].get();
  }
  return sim::simulate(config.scenario, seed, driving);
}

}  // namespace

void bind_config(py::module_ acda) {
  py::class_<app::Config>(acda, "Config",
                          "A configuration: every key of acda's config file (acda config prints them all).")
      .def(py::init<>(), "The embedded defaults: the paper's study (validated).")
      .def("to_toml", &app::format_config, "The complete config file, every key with its doc line.")
      .def("to_dict", &config_to_dict,
           "Every key as a nested dict of the config file's tables (config_from_dict reads it back).")
      .def("save", &save_config, py::arg("path"), "Writes to_toml() to a file (load_config reads it back).")
      .def_property_readonly("duration_s", [](const app::Config& c) { return c.scenario.duration_s; })
      .def_property_readonly("step_s", [](const app::Config& c) { return c.scenario.step_s; })
      .def_property_readonly("step_count", [](const app::Config& c) { return c.scenario.step_count(); });
  acda.def(
      "parse_config", &app::parse_config, py::arg("text"), py::arg("source") = "<string>",
      "The defaults overlaid with a TOML document's keys, validated; InvalidArgument names the source, line, "
      "key, value and what is allowed.");
  acda.def("load_config", &app::load_config_file, py::arg("path"), "parse_config of a file.");
  acda.def("config_from_dict", &config_from_dict, py::arg("keys"), py::arg("source") = "<dict>",
           "The defaults overlaid with a nested dict of the config file's tables and keys, e.g. "
           "{'uav2': {'mobility': {'speed_min_mps': 20.0}}}; validated as a file is (lines in messages are "
           "those of the dict written as TOML).");
}

void bind_sim(py::module_ sim) {
  sim.def(
      "simulate",
      [](const app::Config& config, std::uint64_t seed, const std::string& controller) {
        sim::Realization realization;
        {
          py::gil_scoped_release release;
          realization = simulate(config, seed, controller);
        }
        return trajectory_records(realization);
      },
      py::arg("config"), py::arg("seed") = 1, py::arg("controller") = "oracle",
      "One realisation (acda simulate): both UAVs' antennas driven by the registered controller (acda list "
      "controllers). Returns trajectory.csv as a numpy record array: flight[\"uav1_x_m\"] is that column "
      "over the "
      "steps (float64, NaN where GPS is denied), flight.dtype.names every column in its order.");
  sim.def(
      "controllers", [] { return studies::controller_registry().names(); },
      "The registered antenna controllers' names.");
}

}  // namespace acda::python
