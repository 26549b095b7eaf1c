#include "acda/model/antenna.hpp"

#include <algorithm>
#include <cmath>

#include "acda/model/angles.hpp"
#include "acda/parameter_ranges.hpp"
#include "acda/require.hpp"

namespace acda::model {

double AntennaPattern::array_factor(double offset_rad) const {
  return array_factor_at_cosine(std::cos(offset_rad));
}

double AntennaPattern::array_factor_at_cosine(double cos_offset) const {
  const double n = element_count;
  const double ka_da = 2.0 * kPi * element_spacing_wavelengths;
  const double psi = ka_da * (cos_offset - 1.0) - kPi / n;  // Hansen-Woodyard phase, eq. (11)
  const double denominator = std::sin(psi / 2.0);
  // Where sin(psi/2) vanishes the ratio tends to n cos(n psi/2) / cos(psi/2) (l'Hopital).
  const double ratio = std::abs(denominator) > 1e-12 ? std::sin(n * psi / 2.0) / denominator
                                                     : n * std::cos(n * psi / 2.0) / std::cos(psi / 2.0);
  return std::sin(kPi / (2.0 * n)) * ratio;
}

double AntennaPattern::gain_dbi(double offset_rad) const {
  return gain_dbi_at_cosine(std::cos(offset_rad));
}

double AntennaPattern::gain_dbi_at_cosine(double cos_offset) const {
  return (gain_max_dbi - gain_min_dbi) * array_factor_at_cosine(cos_offset) + gain_min_dbi;
}

namespace {

/// D(x) = sin(n x)/sin(x) = sum_{m=0}^{n-1} cos(j_m x), j_m = n-1-2m, and dD/dx = -sum_m j_m sin(j_m x) in
/// `derivative`. Each |j| > 0 occurs twice (m and n-1-m), j = 0 once (n odd); cos(j x) and sin(j x) for
/// j = 1, 2, ... come from the Chebyshev recurrence: two trigonometric calls in all.
double dirichlet_with_derivative(int n, double x, double& derivative) {
  const double two_cos_x = 2.0 * std::cos(x);
  double cos_previous = 1.0, cos_current = 0.5 * two_cos_x;  // cos(0 x), cos(1 x)
  double sin_previous = 0.0, sin_current = std::sin(x);      // sin(0 x), sin(1 x)
  double dirichlet = n % 2 == 1 ? 1.0 : 0.0, d_dirichlet = 0.0;
  for (int j = 1; j <= n - 1; ++j) {
    if ((n - 1 - j) % 2 == 0) {
      dirichlet += 2.0 * cos_current;
      d_dirichlet -= 2.0 * j * sin_current;
    }
    const double cos_next = two_cos_x * cos_current - cos_previous;
    const double sin_next = two_cos_x * sin_current - sin_previous;
    cos_previous = cos_current;
    cos_current = cos_next;
    sin_previous = sin_current;
    sin_current = sin_next;
  }
  derivative = d_dirichlet;
  return dirichlet;
}

/// x = psi / 2 of eq. (11) at the offset's cosine.
double half_phase(const AntennaPattern& shape, double cos_offset) {
  const double ka_da = 2.0 * kPi * shape.element_spacing_wavelengths;
  return 0.5 * (ka_da * (cos_offset - 1.0) - kPi / shape.element_count);
}

}  // namespace

double array_factor_with_derivative(const AntennaPattern& shape, double offset_rad, double& derivative) {
  // AF = sin(pi/2n) D(x), x = psi/2, with D and dD/dx from the Dirichlet sum.
  const double ka_da = 2.0 * kPi * shape.element_spacing_wavelengths;
  const double dx_da = -0.5 * ka_da * std::sin(offset_rad);
  double d_dirichlet = 0.0;
  const double dirichlet =
      dirichlet_with_derivative(shape.element_count, half_phase(shape, std::cos(offset_rad)), d_dirichlet);
  const double scale = std::sin(kPi / (2.0 * shape.element_count));
  derivative = scale * d_dirichlet * dx_da;
  return scale * dirichlet;
}

double array_factor_at_cosine_with_derivative(const AntennaPattern& shape, double cos_offset,
                                              double& derivative) {
  const double dx_dc = 0.5 * 2.0 * kPi * shape.element_spacing_wavelengths;
  double d_dirichlet = 0.0;
  const double dirichlet =
      dirichlet_with_derivative(shape.element_count, half_phase(shape, cos_offset), d_dirichlet);
  const double scale = std::sin(kPi / (2.0 * shape.element_count));
  derivative = scale * d_dirichlet * dx_dc;
  return scale * dirichlet;
}

double array_factor_derivative(const AntennaPattern& shape, double offset_rad) {
  double derivative;
  array_factor_with_derivative(shape, offset_rad, derivative);
  return derivative;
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
