#pragma once
// summary.json and the one-line stdout summary of `acda simulate`.
#include <array>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "acda/sim/simulator.hpp"
#include "config_keys.hpp"

namespace acda::app {

/// Averages over all steps k = 0..K-1 of one realisation, index [i] for UAV i+1.
struct SimulationMetrics {
  std::array<double, sim::kUavCount> rssi_measured_mean_dbm{};
  double rssi_true_mean_dbm = 0.0;
  /// mean |antenna heading - gamma|, the difference wrapped to (-pi, pi] (Table II's angle error).
  std::array<double, sim::kUavCount> antenna_error_mean_abs_rad{};
  std::array<int, sim::kUavCount> gps_available_steps{};
};

SimulationMetrics simulation_metrics(const sim::Realization& realization);

/// What one `acda simulate` ran: its inputs and its result.
struct SimulationRun {
  const Config& config;
  std::string config_file;  ///< empty: the embedded defaults.
  std::string controller;
  const sim::Realization& realization;
};

/// seed, controller, config file, every scenario parameter (nested as in the config file), step count and
/// the metrics.
nlohmann::json simulation_summary_json(const SimulationRun& run, const SimulationMetrics& metrics);

/// One line for stdout: seed, controller, steps, mean RSSI and mean antenna error of both UAVs.
std::string simulation_summary_line(const SimulationRun& run, const SimulationMetrics& metrics);

}  // namespace acda::app
