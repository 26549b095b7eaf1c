#include "acda/model/gps.hpp"

#include <algorithm>

#include <boost/random/normal_distribution.hpp>

#include "acda/parameter_ranges.hpp"
#include "acda/require.hpp"

namespace acda::model {

bool GpsModel::available(double time_s) const {
  return std::none_of(denied_windows.begin(), denied_windows.end(),
                      [time_s](const TimeWindow& window) { return window.contains(time_s); });
}

void GpsModel::validate(const std::string& prefix) const {
  require_in(prefix + "noise_std_m", noise_std_m, ranges::kGpsNoiseStdM);
  for (std::size_t i = 0; i < denied_windows.size(); ++i) {
    const std::string field = prefix + "denied_windows[" + std::to_string(i) + "]";
    const TimeWindow& window = denied_windows[i];
    require_finite(field + ".begin_s", window.begin_s);
    require_finite(field + ".end_s", window.end_s);
    const std::string text = "[" + to_text(window.begin_s) + ", " + to_text(window.end_s) + "]";
    if (!(window.begin_s < window.end_s))
      throw InvalidArgument(field, text, "needs begin_s < end_s");
    if (window.begin_s < 0.0)
      throw InvalidArgument(field, text, "needs begin_s >= 0: the flight starts at t = 0 s");
    require_in(field + ".end_s", window.end_s, ranges::kTimeS);
  }
}

std::optional<Eigen::Vector2d> measure_gps(const UavState& state, const GpsModel& gps, double time_s,
                                           Rng& rng) {
  boost::random::normal_distribution<double> noise(0.0, gps.noise_std_m);
  const double noise_x = noise(rng);  // drawn in a fixed order (argument order is unspecified)
  const double noise_y = noise(rng);
  const Eigen::Vector2d measured(state[kStateX] + noise_x, state[kStateY] + noise_y);  // eq. (9)
  if (!gps.available(time_s))
    return std::nullopt;
  return measured;
}

}  // namespace acda::model
