#include "acda/sim/metrics.hpp"

#include <cmath>

#include "acda/model/angles.hpp"

namespace acda::sim {

RealizationMetrics realization_metrics(const Realization& realization, int from_step) {
  RealizationMetrics metrics;
  const auto count = static_cast<int>(realization.steps.size());
  if (from_step < 0)
    from_step = 0;
  metrics.steps = std::max(count - from_step, 0);
  if (metrics.steps == 0)
    return metrics;
  const double steps = metrics.steps;
  for (int k = from_step; k < count; ++k) {
    const StepRecord& step = realization.steps[static_cast<std::size_t>(k)];
    metrics.rssi_true_mean_dbm += step.rssi_true_dbm / steps;
    for (std::size_t uav = 0; uav < kUavCount; ++uav) {
      metrics.rssi_measured_mean_dbm[uav] += step.rssi_measured_dbm[uav] / steps;
      metrics.antenna_error_mean_abs_rad[uav] +=
          std::abs(model::angle_difference(step.antenna_heading_rad[uav], step.optimal_heading_rad[uav])) /
          steps;
      metrics.gps_available_steps[uav] += step.gps_m[uav].has_value() ? 1 : 0;
    }
  }
  return metrics;
}

}  // namespace acda::sim
