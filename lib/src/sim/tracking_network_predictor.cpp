#include "acda/sim/tracking_network_predictor.hpp"

#include <cmath>

#include "acda/error.hpp"
#include "acda/model/angles.hpp"
#include "acda/random.hpp"

namespace acda::sim {
namespace {

constexpr double kInitialHeadingStdRad = 0.1;

Eigen::Matrix3d initial_covariance(const NetworkScenario& scenario) {
  const double gps = scenario.gps.horizontal.noise_std_m;
  return Eigen::Vector3d(gps * gps, gps * gps, kInitialHeadingStdRad * kInitialHeadingStdRad).asDiagonal();
}

/// The 2-D study's scenario of one pair seen from the horizontal cut (what a remote estimator of the
/// registry is made from): UAV 1 the own, UAV 2 the neighbour with the believed pdfs; both antennas with the
/// swarm's pattern and no shift (the believed shifts go into the geometry), the horizontal GPS, the link.
Scenario horizontal_pair(const NetworkScenario& scenario) {
  Scenario pair;
  pair.duration_s = scenario.duration_s;
  pair.step_s = scenario.step_s;
  pair.link = scenario.link;
  pair.rssi_noise_std_db = scenario.rssi_noise_std_db;
  for (UavConfig& uav : pair.uavs) {
    uav.mobility = scenario.assumed_mobility();
    uav.antenna = {scenario.antenna.pattern, 0.0};
    uav.gps = scenario.gps.horizontal;
  }
  pair.uavs[0].mobility = scenario.mobility;
  return pair;
}

/// A pair's own draws: the same in every realisation (see NeighbourTracking::filter).
std::uint64_t pair_seed(int uav, std::size_t neighbour) {
  return mix_bits((static_cast<std::uint64_t>(uav) << 32) ^ neighbour);
}

Eigen::Vector3d stepped_position(const model::UavState& state, const model::Maneuver& maneuver,
                                 double altitude_m, double step_s) {
  const model::UavState next = model::step_smooth_turn(state, maneuver, step_s);
  return {next[0], next[1], altitude_m};
}

}  // namespace

std::string tracking_name_suffix(const NeighbourTracking& tracking) {
  if (tracking.particle_filter)
    return tracking.rssi_only_from_s ? "-rssi" : "-pf";
  const std::string estimator =
      tracking.estimator == NeighbourTracking{}.estimator ? std::string() : " (" + tracking.estimator + ")";
  if (!tracking.estimator_weighs_rssi)
    return estimator + (tracking.rssi_only_from_s ? "-pdfs" : "");
  if (tracking.rssi_only_from_s)
    return estimator + "-rssi";
  return estimator + (tracking.rssi_with_fix ? "+fused" : "+rssi");
}

TrackingNetworkPredictor::TrackingNetworkPredictor(const NeighbourTracking& tracking) : tracking_(tracking) {}

void TrackingNetworkPredictor::set_antenna_shifts(std::span<const model::Pointing> shifts) {
  if (shifts.size() != antenna_shifts_.size())
    throw InvalidArgument("tracking.antenna_shifts", std::to_string(shifts.size()) + " shifts",
                          "must be one per antenna (" + std::to_string(antenna_shifts_.size()) + ")");
  antenna_shifts_.assign(shifts.begin(), shifts.end());
}

std::optional<double> TrackingNetworkPredictor::unfixed_bearing_std_rad(int u) const {
  const auto index = static_cast<std::size_t>(u);
  if (index >= particles_.size() || !particles_[index] || !without_fix_[index])
    return std::nullopt;
  return particles_[index]->bearing_std_rad(estimated_[static_cast<std::size_t>(own_)]);
}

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
  const Scenario pair = horizontal_pair(scenario);
  const RemoteEstimatorFactory& factory =
      tracking_.particle_filter
          ? RemoteEstimatorFactory{}
          : remote_estimator_registry().factory("tracking.estimator", tracking_.estimator);
  horizontal_.clear();
  vertical_.clear();
  particles_.clear();
  particles_.resize(tracking_.particle_filter ? initial_states.size() : 0);
  antenna_shifts_.assign(static_cast<std::size_t>(scenario.antennas_per_uav), model::Pointing{});
  without_fix_.assign(initial_states.size(), 0);
  antenna_ = scenario.antenna;
  link_ = scenario.link;
  estimated_.assign(initial_states.size(), Eigen::Vector3d::Zero());
  for (std::size_t u = 0; u < initial_states.size(); ++u) {
    const bool own = static_cast<int>(u) == uav;
    if (tracking_.particle_filter && !own) {
      horizontal_.emplace_back();  // the particles track it whole, its altitude with their own climb filter
      vertical_.emplace_back();
      estimation::NeighbourParticleFilterOptions options = tracking_.filter;
      options.mobility = scenario.assumed_mobility();
      options.vertical = scenario.assumed_vertical();
      options.step_s = scenario.step_s;
      options.gps = scenario.gps;
      options.rssi_noise_std_db = scenario.rssi_noise_std_db;
      options.seed = pair_seed(uav, u);
      particles_[u].emplace(options);
      particles_[u]->initialize(initial_states[u].head<3>(), covariance,
                                initial_states[u][model::kStateAltitude], vertical_noise * vertical_noise);
      continue;
    }
    // Its own climbs are known; a neighbour's follow the process it believes in.
    vertical_.emplace_back(std::in_place, own ? scenario.vertical : scenario.assumed_vertical(),
                           scenario.step_s, vertical_noise);
    vertical_.back()->initialize(initial_states[u][model::kStateAltitude], vertical_noise * vertical_noise);
    if (own) {
      horizontal_.emplace_back();
      continue;
    }
    horizontal_.push_back(factory.make(
        RemoteEstimatorRequest{pair, tracking_.estimator_options, pair_seed(uav, u), pair.uavs[1].mobility}));
    horizontal_.back()->initialize(initial_states[u].head<3>(), covariance);
  }
}

void TrackingNetworkPredictor::predict(const NetworkObservation& observation, const NetworkTruth*,
                                       NetworkPrediction& prediction) {
  {
    // Its own track first (the neighbours' RSSI models need where it is): the maneuver and climb rate of
    // the step that ended are known.
    const auto u = static_cast<std::size_t>(own_);
    const std::optional<Eigen::Vector3d>& fix = observation.gps_m[u];
    const std::optional<Eigen::Vector2d> plane =
        fix && fix->allFinite() ? std::optional<Eigen::Vector2d>(fix->head<2>()) : std::nullopt;
    estimation::ClimbFilter& climb = *vertical_[u];
    if (observation.step == 0) {
      if (plane)
        own_track_->update(*plane);
    } else {
      own_track_->step(own_last_maneuver_, plane);
      climb.predict(own_last_climb_mps_);
    }
    if (plane)
      climb.update((*observation.gps_m[u])[2]);
    estimated_[u] = {own_track_->state()[0], own_track_->state()[1], climb.mean()[0]};
    prediction.positions[u] =
        stepped_position(own_track_->state(), observation.own_maneuver,
                         climb.mean()[0] + observation.own_climb_rate_mps * step_s_, step_s_);
  }
  for (std::size_t u = 0; u < horizontal_.size(); ++u) {
    if (static_cast<int>(u) == own_)
      continue;
    if (tracking_.particle_filter)
      track_neighbour_with_particles(u, observation, prediction);
    else
      track_neighbour_with_estimator(u, observation, prediction);
  }
  own_last_maneuver_ = observation.own_maneuver;
  own_last_climb_mps_ = observation.own_climb_rate_mps;
}

bool TrackingNetworkPredictor::fix_used(std::size_t u, const NetworkObservation& observation) const {
  const std::optional<Eigen::Vector3d>& fix = observation.gps_m[u];
  const bool fixes_used = !tracking_.rssi_only_from_s || observation.time_s < *tracking_.rssi_only_from_s;
  return fixes_used && fix && fix->allFinite();
}

int TrackingNetworkPredictor::serving_antenna(std::size_t u, const NetworkObservation& observation) {
  for (std::size_t a = 0; a < observation.own_assignment.size(); ++a)
    if (observation.own_assignment[a] == static_cast<int>(u))
      return static_cast<int>(a);
  return -1;
}

void TrackingNetworkPredictor::track_neighbour_with_estimator(std::size_t u,
                                                              const NetworkObservation& observation,
                                                              NetworkPrediction& prediction) {
  const bool has_fix = fix_used(u, observation);
  estimation::ClimbFilter& climb = *vertical_[u];
  estimation::RemoteEstimator& track = *horizontal_[u];
  if (observation.step > 0) {
    estimation::RemoteObservation remote;
    if (has_fix)
      remote.gps_m = observation.gps_m[u]->head<2>();
    const bool rssi_wanted = tracking_.estimator_weighs_rssi && (!has_fix || tracking_.rssi_with_fix);
    const int a = rssi_wanted ? serving_antenna(u, observation) : -1;
    if (a >= 0 && u < observation.neighbour_aims.size() &&
        std::isfinite(observation.neighbour_aims[u].azimuth_rad)) {
      // The horizontal cut of the link of step k (the header's comment). The believed shift is folded into
      // the own heading (eqs. 12-13: the gain goes by heading - bearing - shift); the neighbour's antenna
      // points its best gain along the aim it sent.
      const auto antenna = static_cast<std::size_t>(a);
      remote.rssi_dbm = observation.rssi_dbm[u];
      remote.geometry.local_position_m = estimated_[static_cast<std::size_t>(own_)].head<2>();
      remote.geometry.local_antenna_heading_rad =
          model::wrap_angle(observation.own_axes[antenna].azimuth_rad - antenna_shifts_[antenna].azimuth_rad);
      remote.geometry.remote_antenna_heading_rad = observation.neighbour_aims[u].azimuth_rad;
    }
    track.step(remote);
    climb.predict();
  }
  if (has_fix)
    climb.update((*observation.gps_m[u])[2]);
  estimated_[u] = {track.state()[0], track.state()[1], climb.mean()[0]};
  // Remark 1's maneuver carries the neighbour on; before the second step there is none: it holds.
  const std::optional<model::Maneuver> maneuver = track.maneuver_estimate();
  prediction.positions[u] = stepped_position(track.state(), maneuver.value_or(model::Maneuver{}),
                                             climb.predicted_altitude_m(), step_s_);
}

void TrackingNetworkPredictor::track_neighbour_with_particles(std::size_t u,
                                                              const NetworkObservation& observation,
                                                              NetworkPrediction& prediction) {
  estimation::NeighbourParticleFilter& filter = *particles_[u];
  if (observation.step > 0)
    filter.predict();
  const bool has_fix = fix_used(u, observation);
  if (has_fix)
    filter.update_gps(*observation.gps_m[u]);
  without_fix_[u] = has_fix ? 0 : 1;
  const int a = serving_antenna(u, observation);
  if ((!has_fix || tracking_.rssi_with_fix) && a >= 0) {
    // The RSSI of step k from u, as the antenna that served u at step k received it.
    const auto antenna = static_cast<std::size_t>(a);
    model::PanTiltAntenna believed = antenna_;
    believed.azimuth_shift_rad = antenna_shifts_[antenna].azimuth_rad;
    believed.elevation_shift_rad = antenna_shifts_[antenna].elevation_rad;
    estimation::RssiGeometry3d geometry;
    geometry.own_position_m = estimated_[static_cast<std::size_t>(own_)];
    geometry.own_axis = observation.own_axes[antenna];
    geometry.own_antenna = &believed;
    geometry.neighbour_pattern = &antenna_.pattern;
    if (u < observation.neighbour_aims.size())
      geometry.neighbour_aim = observation.neighbour_aims[u];
    geometry.link = &link_;
    filter.update_rssi(observation.rssi_dbm[u], geometry);
  }
  estimated_[u] = filter.position();
  prediction.positions[u] = filter.predicted_position();
}

}  // namespace acda::sim
