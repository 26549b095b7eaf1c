#pragma once
// trajectory.csv of `acda simulate`: one row per step, a header naming each column with its unit.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "acda/sim/simulator.hpp"

namespace acda::app {

/// One column of trajectory.csv: its name and its value at a step (nothing: an empty cell, GPS denied).
struct TrajectoryColumn {
  std::string name;
  std::function<std::optional<double>(const sim::StepRecord&)> value;
};

/// The columns of trajectory.csv, in order (as trajectory_csv documents them).
const std::vector<TrajectoryColumn>& trajectory_columns();

/// The realisation as CSV, one row per step. Columns: time_s; for uav1, then uav2: x_m, y_m, heading_rad
/// (true state), speed_mps, curvature_per_m (the maneuver in force); then for both UAVs in turn (uav1_...,
/// uav2_...): antenna_heading_rad; optimal_heading_rad (gamma); gps_x_m, gps_y_m (empty where GPS is denied);
/// rssi_measured_dbm; then rssi_true_dbm (noise-free, the same at both ends); then control_rate_radps (as
/// applied). Every number has as many digits as reading it back to the same double takes.
std::string trajectory_csv(const sim::Realization& realization);

}  // namespace acda::app
