#include "acda/model/link.hpp"

#include <algorithm>
#include <cmath>

#include "acda/model/angles.hpp"
#include "acda/parameter_ranges.hpp"
#include "acda/require.hpp"

namespace acda::model {

namespace {
constexpr double kSpeedOfLightMps = 299792458.0;
}

double LinkBudget::wavelength_m() const {
  return kSpeedOfLightMps / carrier_frequency_hz;
}

double LinkBudget::free_space_gain_db(double distance_m) const {
  const double d = std::max(distance_m, min_distance_m);
  return 20.0 * std::log10(wavelength_m() / (4.0 * kPi * d));  // eq. (10), the three log terms together
}

void LinkBudget::validate(const std::string& prefix) const {
  require_in(prefix + "tx_power_dbm", tx_power_dbm, ranges::kTxPowerDbm);
  require_in(prefix + "carrier_frequency_hz", carrier_frequency_hz, ranges::kCarrierFrequencyHz);
  require_in(prefix + "min_distance_m", min_distance_m, ranges::kMinDistanceM);
}

void AntennaInEnvironment::validate(const std::string& prefix) const {
  pattern.validate(prefix);
  require_in(prefix + "environment_shift_rad", environment_shift_rad, ranges::kEnvironmentShiftRad);
}

double optimal_antenna_heading(const Eigen::Vector2d& own_position, const Eigen::Vector2d& other_position,
                               double environment_shift_rad) {
  const Eigen::Vector2d towards = other_position - own_position;
  return wrap_angle(std::atan2(towards.y(), towards.x()) + environment_shift_rad);  // eqs. (12)-(13)
}

double rssi_dbm(const LinkBudget& link, const LinkEnd& a, const LinkEnd& b) {
  return rssi_dbm(link, a, b,
                  optimal_antenna_heading(a.position_m, b.position_m, a.antenna->environment_shift_rad),
                  optimal_antenna_heading(b.position_m, a.position_m, b.antenna->environment_shift_rad));
}

double rssi_dbm(const LinkBudget& link, const LinkEnd& a, const LinkEnd& b, double gamma_a_rad,
                double gamma_b_rad) {
  const double gains_dbi = a.antenna->pattern.gain_dbi(gamma_a_rad - a.antenna_heading_rad) +
                           b.antenna->pattern.gain_dbi(gamma_b_rad - b.antenna_heading_rad);  // eq. (11)
  return link.tx_power_dbm + link.free_space_gain_db((a.position_m - b.position_m).norm()) + gains_dbi;
}

}  // namespace acda::model
