#include "acda/sim/learned_network_predictor.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "acda/random.hpp"
#include "acda/require.hpp"

namespace acda::sim {

void ShiftProbing::validate(const std::string& prefix) const {
  require_non_negative(prefix + "probe_sigmas", probe_sigmas);
  require_non_negative(prefix + "min_radius_rad", min_radius_rad);
  require_in_range(prefix + "max_radius_rad", max_radius_rad, min_radius_rad, M_PI / 4);
  require_non_negative(prefix + "offset_drift_db", offset_drift_db);
  require_positive(prefix + "curvature_offset_rad", curvature_offset_rad);
  require_positive(prefix + "model_range_rad", model_range_rad);
  require_non_negative(prefix + "gate_sigmas", gate_sigmas);
  require_non_negative(prefix + "lobe_sigmas", lobe_sigmas);
  require_in_range(prefix + "max_lobe_rad", max_lobe_rad, 0.0, M_PI / 4);
}

LearnedNetworkPredictor::LearnedNetworkPredictor(const ShiftProbing& probing,
                                                 const NeighbourTracking& tracking)
    : probing_(probing), tracking_(tracking) {
  probing_.validate();
}

void LearnedNetworkPredictor::reset(const NetworkScenario& scenario, int uav,
                                    std::span<const model::UavState3d> initial_states) {
  tracking_.reset(scenario, uav, initial_states);
  link_ = scenario.link;
  uav_ = uav;
  estimation::PointingShiftFilterOptions options;
  options.max_azimuth_shift_rad = scenario.max_azimuth_shift_rad;
  options.max_elevation_shift_rad = scenario.max_elevation_shift_rad;
  options.curvature_db_per_rad2 =
      estimation::quadratic_gain_curvature(scenario.antenna.pattern, probing_.curvature_offset_rad);
  options.rssi_noise_std_db = scenario.rssi_noise_std_db;
  options.offset_drift_db = probing_.offset_drift_db;
  options.gate_sigmas = probing_.gate_sigmas;
  last_neighbour_.assign(static_cast<std::size_t>(scenario.antennas_per_uav), kNoNeighbour);
  filters_.assign(static_cast<std::size_t>(scenario.antennas_per_uav),
                  estimation::PointingShiftFilter(options));
}

void LearnedNetworkPredictor::predict(const NetworkObservation& observation, const NetworkTruth*,
                                      NetworkPrediction& prediction) {
  if (tracking_.tracking().particle_filter) {
    shifts_.clear();
    for (const estimation::PointingShiftFilter& filter : filters_)
      shifts_.push_back(filter.shift());
    tracking_.set_antenna_shifts(shifts_);
  }
  tracking_.predict(observation, nullptr, prediction);
  const std::vector<Eigen::Vector3d>& estimated = tracking_.estimated_positions();
  const Eigen::Vector3d& here = estimated[static_cast<std::size_t>(uav_)];
  static constexpr std::array<std::array<double, 2>, 4> kScan = {{{1, 0}, {0, 1}, {-1, 0}, {0, -1}}};
  for (std::size_t a = 0; a < filters_.size(); ++a) {
    estimation::PointingShiftFilter& filter = filters_[a];
    const int neighbour = observation.own_assignment[a];
    if (neighbour == kNoNeighbour)
      continue;
    // The RSSI of step k was measured along the axis of step k towards where the neighbour was.
    if (neighbour != last_neighbour_[a]) {
      filter.forget_offset();
      last_neighbour_[a] = neighbour;
    }
    const Eigen::Vector3d& there = estimated[static_cast<std::size_t>(neighbour)];
    const model::Pointing line_of_sight = model::direction_to(here, there);
    const model::Pointing believed_best =
        model::normalized({line_of_sight.azimuth_rad + filter.shift().azimuth_rad,
                           line_of_sight.elevation_rad + filter.shift().elevation_rad});
    const std::optional<double> bearing_std = tracking_.unfixed_bearing_std_rad(neighbour);
    if (model::cos_angle_between(observation.own_axes[a], believed_best) >=
        std::cos(probing_.model_range_rad)) {
      const double rssi = observation.rssi_dbm[static_cast<std::size_t>(neighbour)];
      filter.update(observation.own_axes[a], line_of_sight,
                    rssi - link_.tx_power_dbm - link_.free_space_gain_db((there - here).norm()));
    }
    const Eigen::Matrix2d covariance = filter.shift_covariance();
    const double spread = std::sqrt(std::max(covariance(0, 0), covariance(1, 1)));
    const double radius =
        std::clamp(probing_.probe_sigmas * spread, probing_.min_radius_rad, probing_.max_radius_rad);
    // Lobing where the neighbour went without a fix: the azimuth probe as wide as the bearing's spread,
    // so that the RSSI tells on which side of the beam it is (control/lobing.hpp in 2-D).
    const double azimuth_radius = bearing_std ? std::clamp(probing_.lobe_sigmas * *bearing_std, radius,
                                                           std::max(radius, probing_.max_lobe_rad))
                                              : radius;
    // The scan's offset of this step drawn from a hash of (UAV, antenna, step): the probes of the two ends
    // of a link are then uncorrelated, and neither end's probing biases the other's regression.
    const std::uint64_t code =
        mix_bits((static_cast<std::uint64_t>(uav_) << 40) ^ (static_cast<std::uint64_t>(a) << 32) ^
                 static_cast<std::uint64_t>(observation.step));
    const auto& probe = kScan[code % 4];
    const model::Pointing shift = filter.shift();
    prediction.antenna_offsets[a] = {shift.azimuth_rad + azimuth_radius * probe[0],
                                     shift.elevation_rad + radius * probe[1]};
  }
}

}  // namespace acda::sim
