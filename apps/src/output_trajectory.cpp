#include "output_trajectory.hpp"

#include <functional>
#include <optional>
#include <vector>

#include "output_number.hpp"

namespace acda::app {
namespace {

using Column = TrajectoryColumn;

// A quantity of one UAV: its column name without the "uavN_" prefix, and its value at a step.
struct UavQuantity {
  std::string name;
  std::function<std::optional<double>(const sim::StepRecord&, std::size_t uav)> value;
};

// The columns "uav1_<quantity>" for every quantity, then "uav2_<quantity>" for every quantity.
void add_per_uav(std::vector<Column>& columns, const std::vector<UavQuantity>& quantities) {
  for (std::size_t uav = 0; uav < sim::kUavCount; ++uav)
    for (const UavQuantity& quantity : quantities)
      columns.push_back(
          {sim::uav_key(static_cast<int>(uav)) + "_" + quantity.name,
           [value = quantity.value, uav](const sim::StepRecord& step) { return value(step, uav); }});
}

std::vector<Column> make_trajectory_columns() {
  using sim::StepRecord;
  std::vector<Column> columns = {{"time_s", [](const StepRecord& s) { return s.time_s; }}};
  const auto state = [](int component) {
    return [component](const StepRecord& s, std::size_t uav) { return s.true_state[uav][component]; };
  };
  add_per_uav(columns,
              {{"x_m", state(model::kStateX)},
               {"y_m", state(model::kStateY)},
               {"heading_rad", state(model::kStateHeading)},
               {"speed_mps", [](const StepRecord& s, std::size_t uav) { return s.maneuver[uav].speed_mps; }},
               {"curvature_per_m",
                [](const StepRecord& s, std::size_t uav) { return s.maneuver[uav].curvature_per_m; }}});
  add_per_uav(columns, {{"antenna_heading_rad",
                         [](const StepRecord& s, std::size_t uav) { return s.antenna_heading_rad[uav]; }}});
  add_per_uav(columns, {{"optimal_heading_rad",
                         [](const StepRecord& s, std::size_t uav) { return s.optimal_heading_rad[uav]; }}});
  const auto gps = [](int axis) {
    return [axis](const StepRecord& s, std::size_t uav) -> std::optional<double> {
      if (!s.gps_m[uav])
        return std::nullopt;
      return (*s.gps_m[uav])[axis];
    };
  };
  add_per_uav(columns, {{"gps_x_m", gps(0)}, {"gps_y_m", gps(1)}});
  add_per_uav(columns, {{"rssi_measured_dbm",
                         [](const StepRecord& s, std::size_t uav) { return s.rssi_measured_dbm[uav]; }}});
  columns.push_back({"rssi_true_dbm", [](const StepRecord& s) { return s.rssi_true_dbm; }});
  add_per_uav(columns, {{"control_rate_radps",
                         [](const StepRecord& s, std::size_t uav) { return s.control_rate_radps[uav]; }}});
  return columns;
}

}  // namespace

const std::vector<TrajectoryColumn>& trajectory_columns() {
  static const std::vector<TrajectoryColumn> columns = make_trajectory_columns();
  return columns;
}

std::string trajectory_csv(const sim::Realization& realization) {
  const std::vector<Column>& columns = trajectory_columns();
  std::string out;
  for (std::size_t c = 0; c < columns.size(); ++c)
    out += (c == 0 ? "" : ",") + columns[c].name;
  out += '\n';
  for (const sim::StepRecord& step : realization.steps) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c > 0)
        out += ',';
      if (const std::optional<double> value = columns[c].value(step))
        out += number_text(*value);
    }
    out += '\n';
  }
  return out;
}

}  // namespace acda::app
