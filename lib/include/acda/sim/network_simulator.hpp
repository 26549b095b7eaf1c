#pragma once
// Closed-loop simulation of one realisation of a swarm (network_scenario.hpp): every UAV's 3-D flight, GPS
// and antennas, every pair's link. At each step k, in order: every UAV's GPS fix is drawn and reaches every
// UAV, and each UAV's receivers measure the RSSI from every other UAV (the link's noise-free RSSI with the
// receiver's noise: N(0, rssi_noise_std_db^2), the other UAVs in order); each UAV's predictor
// (network_predictor.hpp) expects the step k+1; its antennas are assigned from that expectation
// (link_assignment.hpp) and each assigned antenna is driven (within its motors' limits) onto the best axis
// towards its neighbour's expected position, the line of sight turned by the shift the UAV believes in
// (pan_tilt.hpp); the others hold their world direction; then every UAV flies its step. A link's gain at a
// UAV is that of its best antenna towards the other end (each antenna a radio of its own, the link carried by
// the one that hears it best), so a link is served well when both ends point an antenna along it. A
// realisation is fixed by (scenario, seed): each UAV's draws have their own streams (network_stream), so
// predictors run on one seed see the same flights and the same GPS noise.
#include <cstdint>
#include <memory>
#include <vector>

#include "acda/model/pan_tilt.hpp"
#include "acda/model/vertical_mobility.hpp"
#include "acda/sim/network_predictor.hpp"
#include "acda/sim/network_scenario.hpp"

namespace acda::sim {

/// The noise-free RSSI (dBm) of the link between UAVs at `position_a` and `position_b` (m): the free-space
/// term at their distance (eq. 10) and, at each end, the gain of its best antenna (`antennas_a` with their
/// axes `axes_a`, the same size, at least one).
double network_link_rssi_dbm(const model::LinkBudget& link, const Eigen::Vector3d& position_a,
                             std::span<const model::PanTiltAntenna> antennas_a,
                             std::span<const model::Pointing> axes_a, const Eigen::Vector3d& position_b,
                             std::span<const model::PanTiltAntenna> antennas_b,
                             std::span<const model::Pointing> axes_b);

/// One network realisation in progress: step() advances it a step at a time.
class NetworkSimulation {
 public:
  /// Draws the realisation of `seed` (the schedules, the antennas' shifts), puts the swarm in its formation
  /// with each antenna pointing along the line of sight to the neighbour assigned it from the true
  /// positions (the others at azimuth 2 pi a / K, elevation 0), each tilt held within its travel, and resets
  /// a predictor per UAV made by `make_predictor`. Throws acda::InvalidArgument naming the field for an
  /// invalid scenario, or when the factory makes no predictor.
  NetworkSimulation(const NetworkScenario& scenario, std::uint64_t seed,
                    const NetworkPredictorFactory& make_predictor);
  NetworkSimulation(const NetworkSimulation&) = delete;
  NetworkSimulation& operator=(const NetworkSimulation&) = delete;
  ~NetworkSimulation();

  /// The step k whose state the accessors hold, from 0.
  int step_index() const { return step_; }
  /// Whether the last step (step_count() - 1) is reached: step() is then refused.
  bool done() const { return step_ + 1 >= scenario_.step_count(); }
  /// From step k to k+1 (see the header's comment). Throws acda::NonFiniteResult naming the step and the
  /// quantity when a state, an axis or a link's RSSI of step k+1 is not finite; std::logic_error when done().
  void step();

  /// Step k's true states, index by UAV.
  const std::vector<model::UavState3d>& states() const { return states_; }
  /// Step k's antenna axes, index [u K + a].
  const std::vector<model::Pointing>& axes() const { return axes_; }
  /// The neighbour each antenna serves at step k ([u K + a]; kNoNeighbour: none).
  const std::vector<int>& assignment() const { return assignment_; }
  /// Every antenna with its drawn shifts, index [u K + a].
  const std::vector<model::PanTiltAntenna>& antennas() const { return antennas_; }
  /// Step k's noise-free RSSI of each pair (dBm), index pair_index.
  const std::vector<double>& rssi_true_dbm() const { return rssi_; }
  /// Whether each pair is served at step k: each end has an antenna assigned to the other.
  bool served(int i, int j) const;
  /// The scenario.
  const NetworkScenario& scenario() const { return scenario_; }

 private:
  void measure_links();

  NetworkScenario scenario_;
  int step_ = 0;
  std::vector<model::UavState3d> states_;
  std::vector<model::ManeuverSchedule> maneuvers_;
  std::vector<model::ClimbSchedule> climbs_;
  std::vector<Rng> gps_streams_;
  std::vector<Rng> rssi_streams_;
  std::vector<model::PanTiltAntenna> antennas_;
  std::vector<model::Pointing> axes_;
  std::vector<model::Pointing> offsets_;  // [u K + a]: the offset each antenna was last pointed with
  std::vector<int> assignment_;
  std::vector<double> rssi_;
  std::vector<std::unique_ptr<NetworkPredictor>> predictors_;
  // Per-step scratch.
  std::vector<std::optional<Eigen::Vector3d>> gps_;
  std::vector<model::Maneuver> step_maneuvers_;
  std::vector<double> step_climbs_;
  std::vector<double> rssi_measured_;  // [i N + j]: at UAV i from UAV j
  std::vector<model::Pointing> aims_;  // [i N + j]: the aim UAV j sends UAV i
  NetworkPrediction prediction_;
  std::vector<model::Pointing> true_shifts_;
};

/// Every step of one network realisation, as NetworkSimulation's accessors gave them.
struct NetworkRealization {
  std::uint64_t seed = 0;                       ///< the seed
  int uav_count = 0;                            ///< N
  int antennas_per_uav = 0;                     ///< K
  int steps = 0;                                ///< the steps k = 0..steps-1
  double step_s = 1.0;                          ///< delta (s)
  std::vector<model::PanTiltAntenna> antennas;  ///< [u K + a], with their drawn shifts
  std::vector<model::UavState3d> states;        ///< [k N + u]
  std::vector<model::Pointing> axes;            ///< [(k N + u) K + a]
  std::vector<int> assignment;                  ///< [(k N + u) K + a]
  std::vector<double> rssi_true_dbm;            ///< [k P + pair_index], P = N (N - 1) / 2
  std::vector<char> served;                     ///< [k P + pair_index]: 1 where each end serves the other
};

/// Runs the realisation of `seed` to its end with the predictors `make_predictor` makes (throws as
/// NetworkSimulation does).
NetworkRealization simulate_network(const NetworkScenario& scenario, std::uint64_t seed,
                                    const NetworkPredictorFactory& make_predictor);

}  // namespace acda::sim
