#pragma once
// Closed-loop simulation of one realisation of both UAVs, both antennas and all measurements (Section V).
// A realisation is fixed by (scenario, seed): each random purpose has its own stream (see RandomStream), so
// two controllers run on the same seed see the same flight and the same noise (paired comparisons).
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "acda/control/antenna_controller.hpp"
#include "acda/sim/scenario.hpp"

namespace acda::sim {

/// Stream ids for make_stream(seed, id): one per purpose, fixed forever (changing one changes every result).
enum class RandomStream : std::uint64_t {
  kUav1Maneuvers = 1,
  kUav2Maneuvers = 2,
  kUav1Gps = 3,
  kUav2Gps = 4,
  kRssiAtUav1 = 5,
  kRssiAtUav2 = 6,
};

/// Everything of one time step k (at time k * step_s), index [i] for UAV i+1.
struct StepRecord {
  double time_s = 0.0;                                  ///< k * step_s (s)
  std::array<model::UavState, kUavCount> true_state;    ///< each UAV's true state
  std::array<model::Maneuver, kUavCount> maneuver;      ///< in force from step k to k+1.
  std::array<double, kUavCount> antenna_heading_rad{};  ///< each antenna's heading (rad)
  std::array<double, kUavCount> optimal_heading_rad{};  ///< gamma of eqs. (12)-(13), true shifts.
  /// Each UAV's GPS fix (m); nullopt when denied.
  std::array<std::optional<Eigen::Vector2d>, kUavCount> gps_m;
  std::array<double, kUavCount> rssi_measured_dbm{};   ///< at UAV i's receiver, with its own noise.
  double rssi_true_dbm = 0.0;                          ///< noise-free, the same at both ends.
  std::array<double, kUavCount> control_rate_radps{};  ///< applied (after the motor limit).
};

/// One simulated realisation: its seed and every step.
struct Realization {
  std::uint64_t seed = 0;         ///< the seed
  std::vector<StepRecord> steps;  ///< k = 0..K-1
};

/// Runs one realisation. `controllers[i]` drives UAV i+1's antenna; both are reset first. The scenario must
/// be valid (Scenario::validate). Every quantity of every step is finite: a step with one that is not throws
/// acda::NonFiniteResult naming the step and the quantity (e.g. "step 12 (t = 12 s): rssi_true_dbm = inf").
Realization simulate(const Scenario& scenario, std::uint64_t seed,
                     const std::array<control::AntennaController*, kUavCount>& controllers);

}  // namespace acda::sim
