#include "acda/sim/network_predictor.hpp"

#include "acda/error.hpp"
#include "acda/model/angles.hpp"
#include "acda/sim/learned_network_predictor.hpp"
#include "acda/sim/tracking_network_predictor.hpp"

namespace acda::sim {

void OracleNetworkPredictor::reset(const NetworkScenario& scenario, int, std::span<const model::UavState3d>) {
  vertical_ = scenario.vertical;
  step_s_ = scenario.step_s;
}

void OracleNetworkPredictor::predict(const NetworkObservation&, const NetworkTruth* truth,
                                     NetworkPrediction& prediction) {
  if (truth == nullptr)
    throw InvalidArgument("oracle", "no truth", "a reference predictor must be handed the truth");
  for (std::size_t u = 0; u < prediction.positions.size(); ++u)
    prediction.positions[u] = model::position_of(model::step_flight_3d(
        truth->states[u], truth->maneuvers[u], truth->climb_rates_mps[u], vertical_, step_s_));
  for (std::size_t a = 0; a < prediction.antenna_offsets.size(); ++a)
    prediction.antenna_offsets[a] = truth->own_antenna_shifts[a];
}

GpsAlignmentNetworkPredictor::GpsAlignmentNetworkPredictor(std::optional<int> scan_after_steps)
    : scan_after_steps_(scan_after_steps) {
  if (scan_after_steps && *scan_after_steps < 0)
    throw InvalidArgument("scan_after_steps", std::to_string(*scan_after_steps), "must be >= 0");
}

void GpsAlignmentNetworkPredictor::reset(const NetworkScenario& scenario, int,
                                         std::span<const model::UavState3d> initial_states) {
  scan_step_rad_ = scenario.antenna.limits.max_pan_rate_radps * scenario.step_s;
  last_fix_.clear();
  for (const model::UavState3d& state : initial_states)
    last_fix_.push_back(model::position_of(state));
  steps_without_fix_.assign(initial_states.size(), 0);
}

void GpsAlignmentNetworkPredictor::predict(const NetworkObservation& observation, const NetworkTruth*,
                                           NetworkPrediction& prediction) {
  for (std::size_t u = 0; u < last_fix_.size(); ++u) {
    const std::optional<Eigen::Vector3d>& fix = observation.gps_m[u];
    if (fix && fix->allFinite()) {
      last_fix_[u] = *fix;
      steps_without_fix_[u] = 0;
    } else {
      ++steps_without_fix_[u];
    }
    prediction.positions[u] = last_fix_[u];
  }
  for (std::size_t a = 0; scan_after_steps_ && a < observation.own_assignment.size(); ++a) {
    const int neighbour = observation.own_assignment[a];
    if (neighbour == kNoNeighbour)
      continue;
    const int scanning = steps_without_fix_[static_cast<std::size_t>(neighbour)] - *scan_after_steps_;
    if (scanning > 0)
      prediction.antenna_offsets[a] = {model::wrap_angle(scanning * scan_step_rad_), 0.0};
  }
}

namespace {

// Table II's learned-rssi learns for 15 s with GPS, then loses it (ControlSettings::learning_duration_s).
constexpr double kLearningPhaseS = 15.0;

NeighbourTracking particle_tracking(std::optional<double> rssi_only_from_s = std::nullopt) {
  NeighbourTracking tracking;
  tracking.particle_filter = true;
  tracking.rssi_only_from_s = rssi_only_from_s;
  return tracking;
}

/// The MPCM-UKF per neighbour weighing its RSSI where no fix came.
NeighbourTracking rssi_weighing_tracking() {
  NeighbourTracking tracking;
  tracking.estimator_weighs_rssi = true;
  return tracking;
}

/// The learned predictors' batch fit by Ceres (acda::solvers::register_solvers()).
EnvironmentBatchFit batch_fit() {
  EnvironmentBatchFit fit;
  fit.fitter = "ceres";
  return fit;
}

}  // namespace

NetworkPredictorRegistry& network_predictor_registry() {
  static NetworkPredictorRegistry registry("network predictor", [](NetworkPredictorRegistry& r) {
    r.add("oracle", "the true states and maneuvers stepped on, the antennas' true shifts (the upper limit)",
          [] { return std::make_unique<OracleNetworkPredictor>(); });
    r.add(
        "gps-alignment",
        "every UAV at its last GPS fix, no shift, a scan for one lost 3 steps (an AntennaTracker's pointing)",
        [] { return std::make_unique<GpsAlignmentNetworkPredictor>(); });
    r.add("gps-alignment-hold", "gps-alignment holding the last fix's line of sight where it would scan",
          [] { return std::make_unique<GpsAlignmentNetworkPredictor>(std::nullopt); });
    r.add("tracking",
          "a filter per UAV (the local UKF, the MPCM-UKF per neighbour, a climb filter each) stepped on",
          [] { return std::make_unique<TrackingNetworkPredictor>(); });
    r.add(
        "tracking+rssi",
        "tracking whose MPCM-UKF weighs a neighbour's RSSI where no fix came, through the link's horizontal "
        "cut",
        [] { return std::make_unique<TrackingNetworkPredictor>(rssi_weighing_tracking()); });
    r.add("learned",
          "tracking, and each antenna's shift learned from its link's RSSI while it probes around it",
          [] { return std::make_unique<LearnedNetworkPredictor>(); });
    r.add("tracking-pf",
          "tracking with a 3-D particle filter per neighbour, on its GPS fixes and, without one, its RSSI",
          [] { return std::make_unique<TrackingNetworkPredictor>(particle_tracking()); });
    r.add("learned-pf", "learned with tracking-pf's particle filters, their RSSI through the shifts learned",
          [] { return std::make_unique<LearnedNetworkPredictor>(ShiftProbing{}, particle_tracking()); });
    r.add(
        "learned-rssi",
        "learned-pf on the RSSI alone after 15 s with the neighbours' fixes (Table II's learned-rssi in 3-D)",
        [] {
          return std::make_unique<LearnedNetworkPredictor>(ShiftProbing{},
                                                           particle_tracking(kLearningPhaseS));
        });
    r.add("learned-fit",
          "learned with each antenna's (G_max, G_min, d_az, d_el) fitted by Ceres to its latest 120 RSSI "
          "samples",
          [] {
            return std::make_unique<LearnedNetworkPredictor>(ShiftProbing{}, NeighbourTracking{},
                                                             batch_fit());
          });
    r.add("learned-fit-rssi", "learned-rssi with learned-fit's batch fit", [] {
      return std::make_unique<LearnedNetworkPredictor>(ShiftProbing{}, particle_tracking(kLearningPhaseS),
                                                       batch_fit());
    });
  });
  return registry;
}

std::unique_ptr<NetworkPredictor> make_network_predictor(const std::string& field, const std::string& name) {
  std::unique_ptr<NetworkPredictor> predictor = network_predictor_registry().factory(field, name)();
  if (!predictor)
    throw InvalidArgument(field, "\"" + name + "\"", "its factory made no network predictor");
  return predictor;
}

}  // namespace acda::sim
