#pragma once
// The interface through which a UAV drives its antenna, and the two trivial controllers (hold, oracle).
// Decentralised: each UAV has its own controller and sees only its own observation. The truth (the UAVs'
// true states, the remote's true maneuver) is not part of that observation: the simulator hands it to
// reference controllers only, those derived from TruthfulController (the oracle).
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "acda/model/link.hpp"
#include "acda/model/mobility.hpp"

namespace acda::control {

/// What one UAV has at step k when it chooses its antenna's rate for the step k -> k+1.
struct ControllerInput {
  int step = 0;         ///< k, from 0.
  double time_s = 0.0;  ///< t_k = k step_s (s).
  double step_s = 1.0;  ///< the sampling period (s).
  // Measurements this UAV has (remote GPS arrives over the link).
  /// This UAV's own GPS fix (m); nullopt when denied or not received.
  std::optional<Eigen::Vector2d> own_gps_m;
  /// The remote UAV's GPS fix received over the link (m); nullopt when none.
  std::optional<Eigen::Vector2d> remote_gps_m;
  /// RSSI at this UAV's receiver (dBm), with its noise; may be non-finite in a bad stream.
  double rssi_measured_dbm = 0.0;
  // What this UAV knows of itself: its own maneuver (Section III-A1) and its antenna heading.
  model::Maneuver own_maneuver;      ///< this UAV's own maneuver for the step k -> k+1 (Section III-A1).
  double antenna_heading_rad = 0.0;  ///< this UAV's antenna heading in the world frame (rad).
  /// The remote UAV's antenna aim at this step, sent over the link as the remote's controller gives it
  /// (AntennaController::antenna_aim_rad; NaN: none sent).
  double remote_antenna_aim_rad = std::numeric_limits<double>::quiet_NaN();
};

/// The truth of one step as a reference controller sees it.
struct TruthView {
  model::UavState own_state = model::UavState::Zero();     ///< this UAV's true state.
  model::UavState remote_state = model::UavState::Zero();  ///< the remote UAV's true state.
  model::Maneuver remote_maneuver;  ///< the remote UAV's true maneuver for the step k -> k+1.
};

/// The interface through which a UAV drives its antenna: one command (a rate) per step, from the UAV's own
/// observation (ControllerInput) alone.
class AntennaController {
 public:
  virtual ~AntennaController() = default;
  /// The controller's name as studies and tables print it ("oracle", "learned-fused").
  virtual std::string name() const = 0;
  /// Called once before step 0 of each realisation.
  virtual void reset() {}
  /// The commanded antenna rate omega' (rad/s) for the coming step; the motor limit is applied by the plant.
  virtual double command(const ControllerInput& input) = 0;
  /// What this UAV sends over the link of its antenna at `antenna_heading_rad` (beyond the paper): the
  /// heading less the environment shift it believes in, i.e. the line of sight it aims along. NaN (the
  /// default): nothing.
  virtual double antenna_aim_rad(double antenna_heading_rad) const;
};

/// A reference controller, which is given the truth of each step beside the UAV's observation (the
/// simulator calls command_with_truth). Called without the truth (command), it holds its world heading.
class TruthfulController : public AntennaController {
 public:
  /// The commanded antenna rate (rad/s) for the coming step, given the step's truth beside the observation.
  virtual double command_with_truth(const ControllerInput& input, const TruthView& truth) = 0;
  double command(const ControllerInput& input) final;
};

/// The motor rate that brings an antenna at `heading_rad` onto `target_heading_rad` one step later while its
/// UAV turns at `uav_turn_rate_radps`: eq. (8) solved for omega' (before the motor limit).
double rate_towards(double target_heading_rad, double heading_rad, double uav_turn_rate_radps, double step_s);
/// The rate that keeps the antenna's world heading while its UAV turns (eq. 8): minus the UAV's turn rate, or
/// 0 when that is not finite. What a controller commands when it has nothing to aim with.
double hold_world_heading_rate(const ControllerInput& input);

/// Keeps the antenna's rate at zero: its heading then turns with the UAV (eq. 8).
class HoldHeadingController final : public AntennaController {
 public:
  std::string name() const override { return "hold"; }
  double command(const ControllerInput&) override { return 0.0; }
};

/// The upper limit: from the true states and true current maneuvers it computes both UAVs' positions at k+1
/// (eq. 4) and commands the rate that brings the antenna onto the true optimal heading gamma[k+1]
/// (eqs. 12-13, with the true environment shift of its own antenna). A non-finite input (a NaN truth or
/// heading) holds the world heading instead, counted.
class OracleController final : public TruthfulController {
 public:
  /// `environment_shift_rad`: the true theta_env of this UAV's own antenna (rad).
  explicit OracleController(double environment_shift_rad) : environment_shift_rad_(environment_shift_rad) {}
  std::string name() const override { return "oracle"; }
  double command_with_truth(const ControllerInput& input, const TruthView& truth) override;
  /// Steps with a non-finite input, on which the world heading was held.
  long non_finite_inputs() const { return non_finite_inputs_; }

 private:
  double environment_shift_rad_;
  long non_finite_inputs_ = 0;
};

}  // namespace acda::control
