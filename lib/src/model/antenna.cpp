#include "acda/model/antenna.hpp"

#include <algorithm>
#include <cmath>

#include "acda/model/angles.hpp"
#include "acda/parameter_ranges.hpp"
#include "acda/require.hpp"

namespace acda::model {

double AntennaPattern::array_factor(double offset_rad) const {
  const double n = element_count;
  const double ka_da = 2.0 * kPi * element_spacing_wavelengths;
  const double psi = ka_da * (std::cos(offset_rad) - 1.0) - kPi / n;  // Hansen-Woodyard phase, eq. (11)
  const double denominator = std::sin(psi / 2.0);
  // Where sin(psi/2) vanishes the ratio tends to n cos(n psi/2) / cos(psi/2) (l'Hopital).
  const double ratio = std::abs(denominator) > 1e-12 ? std::sin(n * psi / 2.0) / denominator
                                                     : n * std::cos(n * psi / 2.0) / std::cos(psi / 2.0);
  return std::sin(kPi / (2.0 * n)) * ratio;
}

double AntennaPattern::gain_dbi(double offset_rad) const {
  return (gain_max_dbi - gain_min_dbi) * array_factor(offset_rad) + gain_min_dbi;
}

void AntennaPattern::validate(const std::string& prefix) const {
  require_in(prefix + "element_count", element_count, ranges::kElementCount);
  require_in(prefix + "element_spacing_wavelengths", element_spacing_wavelengths,
             ranges::kElementSpacingWavelengths);
  require_in(prefix + "gain_max_dbi", gain_max_dbi, ranges::kGainDbi);
  require_in(prefix + "gain_min_dbi", gain_min_dbi, ranges::kGainDbi);
  if (!(gain_min_dbi < gain_max_dbi))
    throw InvalidArgument(prefix + "gain_min_dbi", to_text(gain_min_dbi),
                          "must be < gain_max_dbi (" + to_text(gain_max_dbi) + ")");
}

double step_antenna_heading(double heading_rad, double control_rate_radps, double uav_turn_rate_radps,
                            double step_s) {
  return wrap_angle(heading_rad + (control_rate_radps + uav_turn_rate_radps) * step_s);  // eq. (8)
}

double clamp_control_rate(double control_rate_radps, double max_rate_radps) {
  if (std::isnan(control_rate_radps))
    return 0.0;
  return std::clamp(control_rate_radps, -max_rate_radps, max_rate_radps);
}

}  // namespace acda::model
