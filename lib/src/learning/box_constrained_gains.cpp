#include "box_constrained_gains.hpp"

#include <algorithm>
#include <array>

namespace acda::learning::detail {

double cost_of(const AffineGains& form, double gain_max, double gain_min) {
  double sum = 0.0;
  for (std::size_t i = 0; i < form.measured.size(); ++i) {
    const double residual =
        form.measured[i] - form.constant[i] - form.gain_max[i] * gain_max - form.gain_min[i] * gain_min;
    sum += residual * residual;
  }
  return sum;
}

// The normal equations H x = g of the linear problem; each candidate's cost is summed from the residuals
// (not from H, g) so that it is exact.
GainFit best_gains(const AffineGains& form, const ParameterBounds& bounds) {
  double h00 = 0.0, h01 = 0.0, h11 = 0.0, g0 = 0.0, g1 = 0.0;
  for (std::size_t i = 0; i < form.measured.size(); ++i) {
    const double target = form.measured[i] - form.constant[i];
    h00 += form.gain_max[i] * form.gain_max[i];
    h01 += form.gain_max[i] * form.gain_min[i];
    h11 += form.gain_min[i] * form.gain_min[i];
    g0 += form.gain_max[i] * target;
    g1 += form.gain_min[i] * target;
  }
  const std::array<double, 2> lower{bounds.gain_max_lower_dbi, bounds.gain_min_lower_dbi};
  const std::array<double, 2> upper{bounds.gain_max_upper_dbi, bounds.gain_min_upper_dbi};
  GainFit best;
  const auto consider = [&](double gain_max, double gain_min) {
    const double cost = cost_of(form, gain_max, gain_min);
    if (cost < best.cost)
      best = {gain_max, gain_min, cost};
  };
  const double determinant = h00 * h11 - h01 * h01;
  if (determinant > 1e-12 * std::max(h00 * h11, 1e-300)) {
    const double gain_max = (h11 * g0 - h01 * g1) / determinant;
    const double gain_min = (h00 * g1 - h01 * g0) / determinant;
    if (gain_max >= lower[0] && gain_max <= upper[0] && gain_min >= lower[1] && gain_min <= upper[1]) {
      consider(gain_max, gain_min);
      return best;  // the unique minimum of the convex quadratic, feasible
    }
  }
  // On an edge: one gain at a bound, the other at its clamped 1-D minimum (any value when its column is 0).
  for (const double gain_max : {lower[0], upper[0]}) {
    const double free_min = h11 > 0.0 ? (g1 - h01 * gain_max) / h11 : lower[1];
    consider(gain_max, std::clamp(free_min, lower[1], upper[1]));
  }
  for (const double gain_min : {lower[1], upper[1]}) {
    const double free_max = h00 > 0.0 ? (g0 - h01 * gain_min) / h00 : lower[0];
    consider(std::clamp(free_max, lower[0], upper[0]), gain_min);
  }
  return best;
}

}  // namespace acda::learning::detail
