#include "acda/learning/synthetic_samples.hpp"

#include <cmath>

#include <boost/random/bernoulli_distribution.hpp>
#include <boost/random/normal_distribution.hpp>

#include "acda/model/angles.hpp"
#include "acda/require.hpp"

namespace acda::learning {

void SyntheticLinkOptions::validate(const std::string& prefix) const {
  link.validate(prefix + "link.");
  own_antenna.validate(prefix + "own_antenna.");
  remote_antenna.validate(prefix + "remote_antenna.");
  require_positive(prefix + "step_s", step_s);
  require_finite(prefix + "own_speed_mps", own_speed_mps);
  require_positive(prefix + "separation_m", separation_m);
  require_positive(prefix + "separation_period_steps", separation_period_steps);
  require_finite(prefix + "bearing_rate_radps", bearing_rate_radps);
  require_finite(prefix + "aim_offset_rad", aim_offset_rad);
  require_finite(prefix + "sweep_amplitude_rad", sweep_amplitude_rad);
  require_positive(prefix + "sweep_period_steps", sweep_period_steps);
  require_non_negative(prefix + "rssi_noise_sigma_db", rssi_noise_sigma_db);
  require_in_range(prefix + "outlier_probability", outlier_probability, 0.0, 1.0);
  require_finite(prefix + "outlier_magnitude_db", outlier_magnitude_db);
}

SyntheticLinkOptions same_type_link(const EnvironmentParameters& truth, double remote_shift_rad) {
  SyntheticLinkOptions options;
  options.own_antenna.pattern.gain_max_dbi = truth.gain_max_dbi;
  options.own_antenna.pattern.gain_min_dbi = truth.gain_min_dbi;
  options.own_antenna.environment_shift_rad = truth.environment_shift_rad;
  options.remote_antenna = {options.own_antenna.pattern, remote_shift_rad};
  return options;
}

RssiModel rssi_model_of(const SyntheticLinkOptions& options, RemoteAntennaModel remote_model) {
  return {options.link, options.own_antenna.pattern, remote_model, options.remote_antenna};
}

std::vector<RssiSample> synthetic_samples(const SyntheticLinkOptions& options, int count, Rng& rng) {
  options.validate("");
  boost::random::normal_distribution<double> noise(0.0, 1.0);
  boost::random::bernoulli_distribution<double> outlier(options.outlier_probability), positive(0.5);
  std::vector<RssiSample> samples;
  samples.reserve(static_cast<std::size_t>(std::max(count, 0)));
  for (int k = 0; k < count; ++k) {
    const double t = k * options.step_s;
    const double bearing = options.bearing_rate_radps * t;
    const double distance =
        options.separation_m * (1.0 + 0.2 * std::sin(2.0 * model::kPi * k / options.separation_period_steps));
    RssiSample sample;
    sample.own_position_m = {options.own_speed_mps * t, 0.0};
    sample.remote_position_m =
        sample.own_position_m + distance * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
    const double line_of_sight =
        model::optimal_antenna_heading(sample.own_position_m, sample.remote_position_m, 0.0);
    sample.own_antenna_heading_rad = model::wrap_angle(
        line_of_sight + options.aim_offset_rad +
        options.sweep_amplitude_rad * std::sin(2.0 * model::kPi * k / options.sweep_period_steps));
    const double remote_heading = model::optimal_antenna_heading(
        sample.remote_position_m, sample.own_position_m, options.remote_antenna.environment_shift_rad);
    if (options.record_remote_heading)
      sample.remote_antenna_heading_rad = remote_heading;
    sample.rssi_dbm = model::rssi_dbm(
        options.link, {sample.own_position_m, sample.own_antenna_heading_rad, &options.own_antenna},
        {sample.remote_position_m, remote_heading, &options.remote_antenna});
    if (options.rssi_noise_sigma_db > 0.0)
      sample.rssi_dbm += options.rssi_noise_sigma_db * noise(rng);
    if (options.outlier_probability > 0.0 && outlier(rng))
      sample.rssi_dbm += positive(rng) ? options.outlier_magnitude_db : -options.outlier_magnitude_db;
    samples.push_back(sample);
  }
  return samples;
}

}  // namespace acda::learning
