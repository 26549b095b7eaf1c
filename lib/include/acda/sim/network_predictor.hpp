#pragma once
// What a UAV of a swarm (network_scenario.hpp) expects of the coming step, from which its antennas are
// assigned (link_assignment.hpp) and pointed: where every UAV will be one step on, itself included, and
// the environment shift it believes each of its antennas has. Each UAV has its own predictor and sees only
// its own observation; a reference predictor (uses_truth()) is also handed the truth. The library's,
// in network_predictor_registry():
//   "oracle"         the true states and maneuvers stepped on (eq. 4 and the climb), the true shifts;
//   "learned"        "tracking", and each antenna's shift learned from its link's RSSI while it probes
//                    around it (learned_network_predictor.hpp);
//   "gps-alignment"  every UAV where its last GPS fix put it, no shift (an AntennaTracker's pointing),
//                    scanning for a UAV whose fix has been missing too long;
//   "gps-alignment-hold"  the same, holding the last fix's line of sight instead of scanning;
//   "tracking"       a filter per UAV: its own track (the local UKF under its known maneuver, the climb
//                    filter under its known climb rate) and one per neighbour (the paper's MPCM-UKF on the
//                    GPS fixes, the climb filter), each stepped on by its maneuver; no shift;
//   "tracking-pf", "learned-pf"  the same with a 3-D particle filter per neighbour, on its GPS fixes and,
//                    without one, on the RSSI from it (tracking_network_predictor.hpp);
//   "learned-rssi"   learned-pf on the RSSI alone after 15 s (the neighbours' fixes unused from then).
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "acda/model/mobility.hpp"
#include "acda/model/pan_tilt.hpp"
#include "acda/model/vertical_mobility.hpp"
#include "acda/registry.hpp"
#include "acda/sim/network_scenario.hpp"

namespace acda::sim {

/// Marks an antenna that serves no neighbour.
inline constexpr int kNoNeighbour = -1;

/// What one UAV has at step k of a network realisation.
struct NetworkObservation {
  int step = 0;         ///< k
  double time_s = 0.0;  ///< k step_s (s)
  /// Every UAV's GPS fix of step k (m, [x, y, altitude]) as this UAV has it: its own from its receiver,
  /// the others' over the links; nullopt where denied.
  std::span<const std::optional<Eigen::Vector3d>> gps_m;
  model::Maneuver own_maneuver;     ///< its own maneuver over the step k -> k+1
  double own_climb_rate_mps = 0.0;  ///< its own climb rate over the step k -> k+1 (m/s)
  /// The RSSI of step k at this UAV's receivers from every UAV (dBm, with the receiver's noise; its own
  /// entry NaN), index by UAV.
  std::span<const double> rssi_dbm;
  std::span<const model::Pointing> own_axes;  ///< its antennas' axes at step k
  std::span<const int> own_assignment;        ///< the neighbour each served at step k (kNoNeighbour: none)
  /// The aim each UAV sends over the link, index by UAV: the axis at step k of its antenna that serves this
  /// UAV, less the offset it was pointed with (where it believes that antenna's best gain points); NaN
  /// where none serves this UAV, and at its own entry. Empty: not sent.
  std::span<const model::Pointing> neighbour_aims;
};

/// The truth of step k as a reference predictor sees it, index by UAV.
struct NetworkTruth {
  std::span<const model::UavState3d> states;            ///< every UAV's true state
  std::span<const model::Maneuver> maneuvers;           ///< every UAV's maneuver over k -> k+1
  std::span<const double> climb_rates_mps;              ///< every UAV's climb rate over k -> k+1
  std::span<const model::Pointing> own_antenna_shifts;  ///< the true shifts of the UAV's own antennas
};

/// What a predictor expects of step k+1; the simulator sizes both before each call.
struct NetworkPrediction {
  /// Every UAV's position at step k+1 (m), its own included; non-finite: unknown (not served).
  std::vector<Eigen::Vector3d> positions;
  /// The offset from the line of sight each of its antennas is to point along (azimuth, elevation; rad):
  /// the environment shift it believes in, and any probing; set to 0 before each call.
  std::vector<model::Pointing> antenna_offsets;
};

/// One UAV's expectation of the coming step (see the header's comment).
class NetworkPredictor {
 public:
  virtual ~NetworkPredictor() = default;
  /// The name tables print.
  virtual std::string name() const = 0;
  /// Whether the simulator hands it the truth (a reference, never a UAV's own means).
  virtual bool uses_truth() const { return false; }
  /// Before step 0 of a realisation: it is UAV `uav` of the valid `scenario`, whose formation (every UAV's
  /// state at step 0, `initial_states`) is known to all.
  virtual void reset(const NetworkScenario& scenario, int uav,
                     std::span<const model::UavState3d> initial_states) = 0;
  /// Step k: fills `prediction` from `observation` (and `truth`, non-null for a reference).
  virtual void predict(const NetworkObservation& observation, const NetworkTruth* truth,
                       NetworkPrediction& prediction) = 0;
};

/// The true states stepped on, the true shifts.
class OracleNetworkPredictor final : public NetworkPredictor {
 public:
  std::string name() const override { return "oracle"; }
  bool uses_truth() const override { return true; }
  void reset(const NetworkScenario& scenario, int uav, std::span<const model::UavState3d>) override;
  /// Throws acda::InvalidArgument when `truth` is null.
  void predict(const NetworkObservation& observation, const NetworkTruth* truth,
               NetworkPrediction& prediction) override;

 private:
  model::VerticalMobility vertical_;
  double step_s_ = 1.0;
};

/// Every UAV at its last GPS fix (the formation's start before any), no shift. A neighbour whose fix has
/// been missing for more than `scan_after_steps` steps is scanned for, as ArduPilot's AntennaTracker scans
/// for a target whose telemetry is lost: the antenna that served it sweeps the azimuth at its pan motor's
/// rate, the offset from the last fix's line of sight growing by max_pan_rate step_s a step (the motor at
/// its limit where the UAV's own turn takes from the sweep), the tilt level.
class GpsAlignmentNetworkPredictor final : public NetworkPredictor {
 public:
  /// scan_after_steps >= 0 (nullopt: never scan, "gps-alignment-hold"); throws acda::InvalidArgument
  /// otherwise.
  explicit GpsAlignmentNetworkPredictor(std::optional<int> scan_after_steps = 3);
  std::string name() const override { return scan_after_steps_ ? "gps-alignment" : "gps-alignment-hold"; }
  void reset(const NetworkScenario& scenario, int uav,
             std::span<const model::UavState3d> initial_states) override;
  void predict(const NetworkObservation& observation, const NetworkTruth* truth,
               NetworkPrediction& prediction) override;

 private:
  std::optional<int> scan_after_steps_;
  double scan_step_rad_ = 0.0;  // max_pan_rate step_s
  std::vector<Eigen::Vector3d> last_fix_;
  std::vector<int> steps_without_fix_;
};

/// Makes one UAV's predictor.
using NetworkPredictorFactory = std::function<std::unique_ptr<NetworkPredictor>()>;
/// The registry of network predictors.
using NetworkPredictorRegistry = Registry<NetworkPredictorFactory>;
/// The registry, the library's registered on first use.
NetworkPredictorRegistry& network_predictor_registry();
/// A predictor registered as `name`; throws acda::InvalidArgument naming `field` for an unknown name.
std::unique_ptr<NetworkPredictor> make_network_predictor(const std::string& field, const std::string& name);

}  // namespace acda::sim
