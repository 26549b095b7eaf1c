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

void EnvironmentBatchFit::validate(const std::string& prefix) const {
  if (window_samples < learning::PanTiltFitter::kMinSamples)
    throw InvalidArgument(prefix + "window_samples", std::to_string(window_samples),
                          "must be >= " + std::to_string(learning::PanTiltFitter::kMinSamples));
  require_non_negative(prefix + "gain_min_prior_sd_db", gain_min_prior_sd_db);
}

LearnedNetworkPredictor::LearnedNetworkPredictor(const ShiftProbing& probing,
                                                 const NeighbourTracking& tracking,
                                                 const EnvironmentBatchFit& batch_fit)
    : probing_(probing), tracking_(tracking), batch_fit_(batch_fit) {
  probing_.validate();
  batch_fit_.validate();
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
  windows_.assign(static_cast<std::size_t>(scenario.antennas_per_uav), {});
  fits_.assign(static_cast<std::size_t>(scenario.antennas_per_uav), std::nullopt);
  if (!batch_fit_.fitter.empty()) {
    learning::PanTiltFitSetup setup;
    setup.model.link = scenario.link;
    setup.model.own_pattern_shape = scenario.antenna.pattern;
    setup.bounds.horizontal.environment_shift_limit_rad = scenario.max_azimuth_shift_rad;
    setup.bounds.elevation_shift_limit_rad = scenario.max_elevation_shift_rad;
    setup.rssi_noise_sigma_db = scenario.rssi_noise_std_db;
    setup.gain_min_prior_sd_db = batch_fit_.gain_min_prior_sd_db;
    setup.prior_gain_min_dbi = scenario.antenna.pattern.gain_min_dbi;
    // The shift filter's prior: each shift uniform in +-max (variance max^2 / 3).
    setup.azimuth_shift_prior_sd_rad = scenario.max_azimuth_shift_rad / std::sqrt(3.0);
    setup.elevation_shift_prior_sd_rad = scenario.max_elevation_shift_rad / std::sqrt(3.0);
    fitter_ = learning::make_pan_tilt_fitter(batch_fit_.fitter, setup, "batch_fit.fitter");
    start_ = {scenario.antenna.pattern.gain_max_dbi, scenario.antenna.pattern.gain_min_dbi, 0.0, 0.0};
  }
}

namespace {

double largest_sd(const Eigen::Matrix2d& covariance) {
  return std::sqrt(std::max(covariance(0, 0), covariance(1, 1)));
}

}  // namespace

bool LearnedNetworkPredictor::fitted(std::size_t a) const {
  return fits_[a] && fits_[a]->covariance;
}

model::Pointing LearnedNetworkPredictor::believed_shift(std::size_t a) const {
  if (fitted(a))
    return {fits_[a]->parameters.azimuth_shift_rad, fits_[a]->parameters.elevation_shift_rad};
  return filters_[a].shift();
}

double LearnedNetworkPredictor::shift_spread_rad(std::size_t a) const {
  return largest_sd(fitted(a) ? Eigen::Matrix2d(fits_[a]->covariance->bottomRightCorner<2, 2>())
                              : filters_[a].shift_covariance());
}

void LearnedNetworkPredictor::refit(std::size_t a, const learning::PanTiltRssiSample& sample) {
  std::vector<learning::PanTiltRssiSample>& window = windows_[a];
  if (static_cast<int>(window.size()) == batch_fit_.window_samples)
    window.erase(window.begin());
  window.push_back(sample);
  const learning::PanTiltFit fit = fitter_->fit(window, fits_[a] ? fits_[a]->parameters : start_);
  if (fit.updated())
    fits_[a] = fit;
}

void LearnedNetworkPredictor::predict(const NetworkObservation& observation, const NetworkTruth*,
                                      NetworkPrediction& prediction) {
  if (tracking_.tracking().weighs_rssi()) {
    shifts_.clear();
    for (std::size_t a = 0; a < filters_.size(); ++a)
      shifts_.push_back(believed_shift(a));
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
    const model::Pointing shift_so_far = believed_shift(a);
    const model::Pointing believed_best =
        model::normalized({line_of_sight.azimuth_rad + shift_so_far.azimuth_rad,
                           line_of_sight.elevation_rad + shift_so_far.elevation_rad});
    const std::optional<double> bearing_std = tracking_.unfixed_bearing_std_rad(neighbour);
    const double rssi = observation.rssi_dbm[static_cast<std::size_t>(neighbour)];
    if (model::cos_angle_between(observation.own_axes[a], believed_best) >=
        std::cos(probing_.model_range_rad)) {
      filter.update(observation.own_axes[a], line_of_sight,
                    rssi - link_.tx_power_dbm - link_.free_space_gain_db((there - here).norm()));
    }
    if (fitter_)  // the whole pattern: every sample of the link, however far off the axis
      refit(a, {here, there, observation.own_axes[a], rssi});
    const double spread = shift_spread_rad(a);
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
    const model::Pointing shift = believed_shift(a);
    prediction.antenna_offsets[a] = {shift.azimuth_rad + azimuth_radius * probe[0],
                                     shift.elevation_rad + radius * probe[1]};
  }
}

}  // namespace acda::sim
