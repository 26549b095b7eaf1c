#pragma once
// The metrics of one realisation (Table II): averages over its steps k = from_step..K-1, index [i] for
// UAV i+1.
#include <array>

#include "acda/sim/simulator.hpp"

namespace acda::sim {

/// The metrics of one realisation (Table II).
struct RealizationMetrics {
  double rssi_true_mean_dbm = 0.0;  ///< noise-free RSSI of the link (the same at both ends).
  std::array<double, kUavCount> rssi_measured_mean_dbm{};  ///< at each receiver, with its noise.
  /// mean |antenna heading - gamma|, the difference wrapped to (-pi, pi] (Table II's angle error).
  std::array<double, kUavCount> antenna_error_mean_abs_rad{};
  std::array<int, kUavCount> gps_available_steps{};  ///< steps with a GPS fix, per UAV
  int steps = 0;                                     ///< averaged over.
};

/// The averages over steps [from_step, K) (from_step >= 0; none when from_step >= K: all zero, steps 0).
RealizationMetrics realization_metrics(const Realization& realization, int from_step = 0);

}  // namespace acda::sim
