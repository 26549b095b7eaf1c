#include "acda/sim/network_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_real_distribution.hpp>

#include "acda/error.hpp"
#include "acda/model/angles.hpp"
#include "acda/require.hpp"
#include "acda/sim/link_assignment.hpp"

namespace acda::sim {
namespace {

double best_gain_dbi(std::span<const model::PanTiltAntenna> antennas, std::span<const model::Pointing> axes,
                     const Eigen::Vector3d& own, const Eigen::Vector3d& other) {
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < antennas.size(); ++a)
    best = std::max(best, model::pan_tilt_gain_dbi(antennas[a], axes[a], own, other));
  return best;
}

std::string step_text(int step) {
  return "network step " + std::to_string(step);
}

}  // namespace

double network_link_rssi_dbm(const model::LinkBudget& link, const Eigen::Vector3d& position_a,
                             std::span<const model::PanTiltAntenna> antennas_a,
                             std::span<const model::Pointing> axes_a, const Eigen::Vector3d& position_b,
                             std::span<const model::PanTiltAntenna> antennas_b,
                             std::span<const model::Pointing> axes_b) {
  return link.tx_power_dbm + link.free_space_gain_db((position_b - position_a).norm()) +
         best_gain_dbi(antennas_a, axes_a, position_a, position_b) +
         best_gain_dbi(antennas_b, axes_b, position_b, position_a);
}

NetworkSimulation::NetworkSimulation(const NetworkScenario& scenario, std::uint64_t seed,
                                     const NetworkPredictorFactory& make_predictor)
    : scenario_(scenario) {
  scenario_.validate();
  const int n = scenario_.uav_count;
  const int k = scenario_.antennas_per_uav;
  const int steps = scenario_.step_count();
  const double radius_m = scenario_.formation_spacing_m / (2.0 * std::sin(M_PI / n));
  // Each shift max (2 u - 1), u ~ U[0, 1): two draws per antenna whatever the bounds (a bound of 0 too), and
  // whether or not the shifts are fixed.
  boost::random::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int u = 0; u < n; ++u) {
    const double angle = 2.0 * M_PI * u / n;
    states_.emplace_back(radius_m * std::cos(angle), radius_m * std::sin(angle), 0.0,
                         scenario_.initial_altitude_m);
    Rng maneuvers = make_stream(seed, network_stream(u, NetworkStream::kManeuvers));
    maneuvers_.push_back(
        model::sample_maneuver_schedule(scenario_.mobility, steps, scenario_.step_s, maneuvers));
    Rng climbs = make_stream(seed, network_stream(u, NetworkStream::kClimbs));
    climbs_.push_back(model::sample_climb_schedule(scenario_.vertical, steps, scenario_.step_s, climbs));
    gps_streams_.push_back(make_stream(seed, network_stream(u, NetworkStream::kGps)));
    rssi_streams_.push_back(make_stream(seed, network_stream(u, NetworkStream::kRssi)));
    Rng shifts = make_stream(seed, network_stream(u, NetworkStream::kAntennaShifts));
    for (int a = 0; a < k; ++a) {
      model::PanTiltAntenna antenna = scenario_.antenna;
      antenna.azimuth_shift_rad = scenario_.max_azimuth_shift_rad * (2.0 * unit(shifts) - 1.0);
      antenna.elevation_shift_rad = scenario_.max_elevation_shift_rad * (2.0 * unit(shifts) - 1.0);
      if (!scenario_.fixed_shifts.empty()) {
        const model::Pointing& fixed = scenario_.fixed_shifts[static_cast<std::size_t>(u * k + a)];
        antenna.azimuth_shift_rad = fixed.azimuth_rad;
        antenna.elevation_shift_rad = fixed.elevation_rad;
      }
      antennas_.push_back(antenna);
      axes_.push_back({model::wrap_angle(2.0 * M_PI * a / k), 0.0});
    }
  }
  // The start: each antenna along the line of sight to the neighbour the true positions assign it.
  std::vector<Eigen::Vector3d> positions;
  for (const model::UavState3d& state : states_)
    positions.push_back(model::position_of(state));
  assignment_.assign(static_cast<std::size_t>(n * k), kNoNeighbour);
  for (int u = 0; u < n; ++u) {
    const auto own = static_cast<std::size_t>(u * k);
    assign_antennas(u, positions, std::span(axes_).subspan(own, k), std::span(assignment_).subspan(own, k));
    for (int a = 0; a < k; ++a)
      if (const int j = assignment_[own + a]; j != kNoNeighbour)
        axes_[own + a] = model::direction_to(positions[u], positions[static_cast<std::size_t>(j)]);
  }
  const model::PanTiltLimits& limits = scenario_.antenna.limits;
  for (model::Pointing& axis : axes_)  // within the tilt's travel
    axis.elevation_rad = std::clamp(axis.elevation_rad, limits.tilt_min_rad, limits.tilt_max_rad);
  for (int u = 0; u < n; ++u) {
    predictors_.push_back(make_predictor ? make_predictor() : nullptr);
    if (!predictors_.back())
      throw InvalidArgument("network predictor", "none", "the factory made no predictor");
    predictors_.back()->reset(scenario_, u, states_);
  }
  gps_.resize(static_cast<std::size_t>(n));
  step_maneuvers_.resize(static_cast<std::size_t>(n));
  step_climbs_.resize(static_cast<std::size_t>(n));
  rssi_measured_.resize(static_cast<std::size_t>(n * n));
  aims_.resize(static_cast<std::size_t>(n * n));
  offsets_.assign(static_cast<std::size_t>(n * k), model::Pointing{});  // the start: along the line of sight
  prediction_.positions.resize(static_cast<std::size_t>(n));
  prediction_.antenna_offsets.resize(static_cast<std::size_t>(k));
  true_shifts_.resize(static_cast<std::size_t>(k));
  rssi_.resize(static_cast<std::size_t>(scenario_.pair_count()));
  measure_links();
}

NetworkSimulation::~NetworkSimulation() = default;

bool NetworkSimulation::served(int i, int j) const {
  const int k = scenario_.antennas_per_uav;
  const auto points_at = [&](int from, int to) {
    const auto first = assignment_.begin() + from * k;
    return std::find(first, first + k, to) != first + k;
  };
  return points_at(i, j) && points_at(j, i);
}

void NetworkSimulation::measure_links() {
  const int n = scenario_.uav_count;
  const int k = scenario_.antennas_per_uav;
  const std::span<const model::PanTiltAntenna> antennas(antennas_);
  const std::span<const model::Pointing> axes(axes_);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double rssi = network_link_rssi_dbm(
          scenario_.link, model::position_of(states_[i]), antennas.subspan(i * k, k), axes.subspan(i * k, k),
          model::position_of(states_[j]), antennas.subspan(j * k, k), axes.subspan(j * k, k));
      require_finite_result(step_text(step_),
                            "rssi_true_dbm of uav" + std::to_string(i + 1) + "-uav" + std::to_string(j + 1),
                            rssi);
      rssi_[static_cast<std::size_t>(pair_index(n, i, j))] = rssi;
    }
}

void NetworkSimulation::step() {
  if (done())
    throw std::logic_error("NetworkSimulation::step: the realisation has ended");
  const int n = scenario_.uav_count;
  const int k = scenario_.antennas_per_uav;
  const double step_s = scenario_.step_s;
  const double time_s = step_ * step_s;
  for (int u = 0; u < n; ++u) {
    gps_[u] = model::measure_gps_3d(states_[u], scenario_.gps, time_s, gps_streams_[u]);
    step_maneuvers_[u] = maneuvers_[u].maneuvers[static_cast<std::size_t>(step_)];
    step_climbs_[u] = climbs_[u].climb_rates_mps[static_cast<std::size_t>(step_)];
  }
  boost::random::normal_distribution<double> rssi_noise(0.0, scenario_.rssi_noise_std_db);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      rssi_measured_[static_cast<std::size_t>(i * n + j)] =
          i == j ? NAN : rssi_[static_cast<std::size_t>(pair_index(n, i, j))] + rssi_noise(rssi_streams_[i]);
  // The aims sent over the links, from step k's axes, before any UAV moves its antennas.
  std::fill(aims_.begin(), aims_.end(), model::Pointing{NAN, NAN});
  for (int j = 0; j < n; ++j)
    for (int a = 0; a < k; ++a)
      if (const int i = assignment_[static_cast<std::size_t>(j * k + a)]; i != kNoNeighbour) {
        const auto antenna = static_cast<std::size_t>(j * k + a);
        aims_[static_cast<std::size_t>(i * n + j)] =
            model::normalized({axes_[antenna].azimuth_rad - offsets_[antenna].azimuth_rad,
                               axes_[antenna].elevation_rad - offsets_[antenna].elevation_rad});
      }
  for (int u = 0; u < n; ++u) {
    const auto own = static_cast<std::size_t>(u * k);
    const NetworkObservation observation{
        step_,
        time_s,
        gps_,
        step_maneuvers_[u],
        step_climbs_[u],
        std::span<const double>(rssi_measured_).subspan(static_cast<std::size_t>(u * n), n),
        std::span<const model::Pointing>(axes_).subspan(own, k),
        std::span<const int>(assignment_).subspan(own, k),
        std::span<const model::Pointing>(aims_).subspan(static_cast<std::size_t>(u * n), n)};
    std::fill(prediction_.antenna_offsets.begin(), prediction_.antenna_offsets.end(), model::Pointing{});
    NetworkPredictor& predictor = *predictors_[u];
    if (predictor.uses_truth()) {
      for (int a = 0; a < k; ++a)
        true_shifts_[a] = {antennas_[own + a].azimuth_shift_rad, antennas_[own + a].elevation_shift_rad};
      const NetworkTruth truth{states_, step_maneuvers_, step_climbs_, true_shifts_};
      predictor.predict(observation, &truth, prediction_);
    } else {
      predictor.predict(observation, nullptr, prediction_);
    }
    assign_antennas(u, prediction_.positions, std::span(axes_).subspan(own, k),
                    std::span(assignment_).subspan(own, k));
    const double turn_rate = step_maneuvers_[u].turn_rate_radps();
    const Eigen::Vector3d& here = prediction_.positions[u];
    for (int a = 0; a < k; ++a) {
      model::Pointing target{NAN, NAN};
      if (const int j = assignment_[own + a]; j != kNoNeighbour) {
        model::PanTiltAntenna believed = antennas_[own + a];
        believed.azimuth_shift_rad = prediction_.antenna_offsets[a].azimuth_rad;
        believed.elevation_shift_rad = prediction_.antenna_offsets[a].elevation_rad;
        target = model::optimal_pointing(here, prediction_.positions[static_cast<std::size_t>(j)], believed);
        offsets_[own + a] = prediction_.antenna_offsets[a];
      }
      const model::PanTiltLimits& limits = antennas_[own + a].limits;
      const model::PanTiltRates rates =
          model::rates_toward(axes_[own + a], target, turn_rate, limits, step_s);
      axes_[own + a] = model::step_pan_tilt(axes_[own + a], rates, turn_rate, limits, step_s);
    }
  }
  for (int u = 0; u < n; ++u) {
    states_[u] =
        model::step_flight_3d(states_[u], step_maneuvers_[u], step_climbs_[u], scenario_.vertical, step_s);
    for (int i = 0; i < 4; ++i)
      require_finite_result(step_text(step_ + 1), "uav" + std::to_string(u + 1) + " state", states_[u][i]);
    for (int a = 0; a < k; ++a) {
      const model::Pointing& axis = axes_[static_cast<std::size_t>(u * k + a)];
      const std::string name = "uav" + std::to_string(u + 1) + " antenna " + std::to_string(a + 1);
      require_finite_result(step_text(step_ + 1), name + " azimuth_rad", axis.azimuth_rad);
      require_finite_result(step_text(step_ + 1), name + " elevation_rad", axis.elevation_rad);
    }
  }
  ++step_;
  measure_links();
}

NetworkRealization simulate_network(const NetworkScenario& scenario, std::uint64_t seed,
                                    const NetworkPredictorFactory& make_predictor) {
  NetworkSimulation simulation(scenario, seed, make_predictor);
  NetworkRealization realization;
  const NetworkScenario& s = simulation.scenario();
  realization.seed = seed;
  realization.uav_count = s.uav_count;
  realization.antennas_per_uav = s.antennas_per_uav;
  realization.steps = s.step_count();
  realization.step_s = s.step_s;
  realization.antennas = simulation.antennas();
  const auto record = [&] {
    realization.states.insert(realization.states.end(), simulation.states().begin(),
                              simulation.states().end());
    realization.axes.insert(realization.axes.end(), simulation.axes().begin(), simulation.axes().end());
    realization.assignment.insert(realization.assignment.end(), simulation.assignment().begin(),
                                  simulation.assignment().end());
    realization.rssi_true_dbm.insert(realization.rssi_true_dbm.end(), simulation.rssi_true_dbm().begin(),
                                     simulation.rssi_true_dbm().end());
    for (int i = 0; i < s.uav_count; ++i)
      for (int j = i + 1; j < s.uav_count; ++j)
        realization.served.push_back(simulation.served(i, j) ? 1 : 0);
  };
  record();
  while (!simulation.done()) {
    simulation.step();
    record();
  }
  return realization;
}

}  // namespace acda::sim
