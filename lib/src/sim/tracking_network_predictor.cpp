#include "acda/sim/tracking_network_predictor.hpp"

#include <cmath>

namespace acda::sim {
namespace {

constexpr double kInitialHeadingStdRad = 0.1;

Eigen::Matrix3d initial_covariance(const NetworkScenario& scenario) {
  const double gps = scenario.gps.horizontal.noise_std_m;
  return Eigen::Vector3d(gps * gps, gps * gps, kInitialHeadingStdRad * kInitialHeadingStdRad).asDiagonal();
}

Eigen::Vector3d stepped_position(const model::UavState& state, const model::Maneuver& maneuver,
                                 double altitude_m, double step_s) {
  const model::UavState next = model::step_smooth_turn(state, maneuver, step_s);
  return {next[0], next[1], altitude_m};
}

}  // namespace

void TrackingNetworkPredictor::reset(const NetworkScenario& scenario, int uav,
                                     std::span<const model::UavState3d> initial_states) {
  own_ = uav;
  step_s_ = scenario.step_s;
  const Eigen::Matrix3d covariance = initial_covariance(scenario);
  const double vertical_noise = scenario.gps.vertical_noise_std_m;
  estimation::LocalFilterOptions local;
  local.step_s = scenario.step_s;
  local.gps_noise_std_m = scenario.gps.horizontal.noise_std_m;
  own_track_.emplace(local);
  own_track_->initialize(initial_states[static_cast<std::size_t>(uav)].head<3>(), covariance);
  estimation::SwitchingEstimatorOptions remote;
  remote.mobility = scenario.assumed_mobility();
  remote.step_s = scenario.step_s;
  remote.gps_noise_std_m = scenario.gps.horizontal.noise_std_m;
  horizontal_.clear();
  vertical_.clear();
  estimated_.assign(initial_states.size(), Eigen::Vector3d::Zero());
  for (std::size_t u = 0; u < initial_states.size(); ++u) {
    // Its own climbs are known; a neighbour's follow the process it believes in.
    vertical_.emplace_back(static_cast<int>(u) == uav ? scenario.vertical : scenario.assumed_vertical(),
                           scenario.step_s, vertical_noise);
    vertical_.back().initialize(initial_states[u][model::kStateAltitude], vertical_noise * vertical_noise);
    if (static_cast<int>(u) == uav) {
      horizontal_.emplace_back();
      continue;
    }
    horizontal_.push_back(std::make_unique<estimation::RandomSwitchingEstimator>(remote));
    horizontal_.back()->initialize(initial_states[u].head<3>(), covariance);
  }
}

void TrackingNetworkPredictor::predict(const NetworkObservation& observation, const NetworkTruth*,
                                       NetworkPrediction& prediction) {
  const bool first = observation.step == 0;
  for (std::size_t u = 0; u < horizontal_.size(); ++u) {
    const std::optional<Eigen::Vector3d>& fix = observation.gps_m[u];
    const bool usable = fix && fix->allFinite();
    const std::optional<Eigen::Vector2d> plane =
        usable ? std::optional<Eigen::Vector2d>(fix->head<2>()) : std::nullopt;
    estimation::ClimbFilter& climb = vertical_[u];
    if (static_cast<int>(u) == own_) {
      // Its own track: the maneuver and climb rate of the step that ended are known.
      if (first) {
        if (plane)
          own_track_->update(*plane);
      } else {
        own_track_->step(own_last_maneuver_, plane);
        climb.predict(own_last_climb_mps_);
      }
      if (usable)
        climb.update((*fix)[2]);
      estimated_[u] = {own_track_->state()[0], own_track_->state()[1], climb.mean()[0]};
      prediction.positions[u] =
          stepped_position(own_track_->state(), observation.own_maneuver,
                           climb.mean()[0] + observation.own_climb_rate_mps * step_s_, step_s_);
      continue;
    }
    estimation::RandomSwitchingEstimator& track = *horizontal_[u];
    if (!first) {
      estimation::RemoteObservation remote;
      remote.gps_m = plane;
      track.step(remote);
      climb.predict();
    }
    if (usable)
      climb.update((*fix)[2]);
    estimated_[u] = {track.state()[0], track.state()[1], climb.mean()[0]};
    // Remark 1's maneuver carries the neighbour on; before the second step there is none: it holds.
    const std::optional<model::Maneuver> maneuver = track.maneuver_estimate();
    prediction.positions[u] = stepped_position(track.state(), maneuver.value_or(model::Maneuver{}),
                                               climb.predicted_altitude_m(), step_s_);
  }
  own_last_maneuver_ = observation.own_maneuver;
  own_last_climb_mps_ = observation.own_climb_rate_mps;
}

}  // namespace acda::sim
