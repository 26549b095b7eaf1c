#include "output_summary.hpp"

#include <sstream>
#include <type_traits>

#include "acda/require.hpp"

#include "config_file.hpp"

namespace acda::app {
namespace {

// The parameters as JSON, nested like the config file's tables (toml++ writes the JSON).
nlohmann::json parameters_json(const Config& config) {
  std::ostringstream json;
  json << toml::json_formatter{config_table(config)};
  return nlohmann::json::parse(json.str());
}

// `value` as JSON, which would write inf or NaN as null: throws NonFiniteResult naming `quantity` instead.
template <class T>
nlohmann::json finite_json(const std::string& quantity, T value) {
  if constexpr (std::is_floating_point_v<T>)
    require_finite_result("summary.json", quantity, value);
  return value;
}

// {"uav1": values[0], "uav2": values[1]}, `quantity` of each
template <class T>
nlohmann::json per_uav(const std::string& quantity, const std::array<T, sim::kUavCount>& values) {
  nlohmann::json object = nlohmann::json::object();
  for (int uav = 0; uav < sim::kUavCount; ++uav)
    object[sim::uav_key(uav)] =
        finite_json(quantity + "." + sim::uav_key(uav), values[static_cast<std::size_t>(uav)]);
  return object;
}

}  // namespace

nlohmann::json simulation_summary_json(const SimulationRun& run, const SimulationMetrics& metrics) {
  return {
      {"command", "simulate"},
      {"seed", run.realization.seed},
      {"controller", run.controller},
      {"config_file", run.config_file.empty() ? nlohmann::json(nullptr) : nlohmann::json(run.config_file)},
      {"parameters", parameters_json(run.config)},
      {"step_count", run.realization.steps.size()},
      {"rssi_measured_mean_dbm", per_uav("rssi_measured_mean_dbm", metrics.rssi_measured_mean_dbm)},
      {"rssi_true_mean_dbm", finite_json("rssi_true_mean_dbm", metrics.rssi_true_mean_dbm)},
      {"antenna_error_mean_abs_rad",
       per_uav("antenna_error_mean_abs_rad", metrics.antenna_error_mean_abs_rad)},
      {"gps_available_steps", per_uav("gps_available_steps", metrics.gps_available_steps)},
  };
}

std::string simulation_summary_line(const SimulationRun& run, const SimulationMetrics& metrics) {
  std::ostringstream line;
  line.setf(std::ios::fixed);
  line.precision(3);
  line << "simulate: seed " << run.realization.seed << ", controller " << run.controller << ", "
       << run.realization.steps.size() << " steps; mean RSSI " << metrics.rssi_true_mean_dbm
       << " dBm (noise-free); mean |antenna - gamma| " << metrics.antenna_error_mean_abs_rad[0]
       << " rad (uav1), " << metrics.antenna_error_mean_abs_rad[1] << " rad (uav2)";
  return line.str();
}

}  // namespace acda::app
