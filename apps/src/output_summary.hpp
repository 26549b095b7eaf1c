#pragma once
// summary.json and the one-line stdout summary of `acda simulate`.
#include <array>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "acda/sim/metrics.hpp"
#include "acda/sim/simulator.hpp"
#include "config_keys.hpp"

namespace acda::app {

/// The metrics of one realisation, over all its steps (lib/sim/metrics.hpp: shared with `acda control`).
using SimulationMetrics = sim::RealizationMetrics;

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
