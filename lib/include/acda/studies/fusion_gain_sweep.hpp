#pragma once
// Where fusing the RSSI with GPS can pay: the fused / GPS-only position-error ratio of the remote estimator
// and of the posterior Cramer-Rao bound (sim/position_bound.hpp), swept one parameter at a time from the
// scenario (the RSSI noise, the UAVs' starting distance, both UAVs' GPS noise), and the bound alone over a
// grid of RSSI noise and a fixed separation (the flights' bearings and aims at that distance: the UAVs drift
// apart from any start). The paper's Table I has the ratio 0.56 / 0.89 = 0.63
// (kPaperFusionRatio): a setting can reach it only where the bound's ratio is at or below it.
#include <functional>
#include <string>
#include <vector>

#include "acda/sim/position_bound.hpp"
#include "acda/sim/scenario.hpp"

namespace acda::studies {

/// The paper's Table I: fused 0.56 m over GPS only 0.89 m.
inline constexpr double kPaperFusionRatio = 0.56 / 0.89;

/// What the sweep runs.
struct FusionGainSweepSpec {
  sim::Scenario scenario;  ///< every point's scenario but the swept parameter
  /// The bound's study at every point: its seeds, realisations, jobs, and the estimators measured beside
  /// the bound (the first is the one the sweep reports).
  sim::PositionBoundOptions bound;
  std::vector<double> rssi_noise_db = {0.1, 0.25, 0.5, 1.0, 2.0, 4.0};  ///< each > 0
  /// UAV 2's start from UAV 1 (the sweep) and the grid's fixed separations, m, each > 0.
  std::vector<double> separation_m = {5.0, 10.0, 20.0, 40.0, 100.0, 300.0, 1000.0};
  std::vector<double> gps_noise_m = {0.5, 1.0, 2.0, 5.0, 10.0};  ///< each > 0 (both UAVs')
  /// The grid of the bound alone: rssi_noise_db x separation_m held fixed; false: no grid.
  bool bound_grid = true;
  /// Throws acda::InvalidArgument naming "fusion_sweep.<field>" or the bound's field.
  void validate() const;
};

/// The swept parameters.
enum class SweptParameter { kRssiNoise, kSeparation, kGpsNoise };
/// "rssi_noise_db", "separation_m", "gps_noise_m".
const char* to_string(SweptParameter parameter);

/// One point of the sweep.
struct FusionGainPoint {
  SweptParameter parameter = SweptParameter::kRssiNoise;  ///< what was swept
  double value = 0.0;                                     ///< its value here
  /// The bound's result, with the estimators' (measured) rows; none measured on the grid.
  sim::PositionBoundResult result;
};

/// The sweep's points.
struct FusionGainSweep {
  std::vector<FusionGainPoint> points;  ///< RSSI noise, then separation, then GPS noise, in the spec's order
  /// The bound alone over rssi_noise_db x fixed separation_m, [rssi noise][separation] (empty without the
  /// grid).
  std::vector<std::vector<sim::PositionBoundResult>> grid;
};

/// `scenario` with `parameter` set to `value` (the separation by with_separation; the GPS noise of both
/// UAVs).
sim::Scenario with_swept(const sim::Scenario& scenario, SweptParameter parameter, double value);

/// Runs every point (progress: (completed, total) over points and grid cells). Validates the spec first.
FusionGainSweep run_fusion_gain_sweep(const FusionGainSweepSpec& spec,
                                      const std::function<void(int, int)>& progress = {});

}  // namespace acda::studies
