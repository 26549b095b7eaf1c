#include "acda/learning/least_squares_minimum.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <boost/math/tools/minima.hpp>

#include "acda/error.hpp"

namespace acda::learning {
namespace {

/// The samples' affine form in the gains at one shift: z_R = c_i + a_i G_max + b_i G_min.
struct AffineGains {
  std::vector<double> constant, gain_max, gain_min;
};

AffineGains affine_gains(const RssiModel& model, std::span<const PreparedSample> samples, double shift_rad) {
  AffineGains form;
  const EnvironmentParameters zero_gains{0.0, 0.0, shift_rad};
  Eigen::RowVector3d jacobian;
  for (const PreparedSample& sample : samples) {
    form.constant.push_back(model.predict_rssi_dbm(zero_gains, sample, &jacobian));
    form.gain_max.push_back(jacobian[0]);  // the model is affine in the gains: these are exact
    form.gain_min.push_back(jacobian[1]);
  }
  return form;
}

double cost_of(const AffineGains& form, std::span<const PreparedSample> samples, double gain_max,
               double gain_min) {
  double sum = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double residual =
        samples[i].rssi_dbm - form.constant[i] - form.gain_max[i] * gain_max - form.gain_min[i] * gain_min;
    sum += residual * residual;
  }
  return sum;
}

struct GainFit {
  double gain_max = 0.0, gain_min = 0.0, cost = std::numeric_limits<double>::infinity();
};

/// min over the box of the gains of S at one shift. The normal equations H x = g of the linear problem;
/// each candidate's cost is summed from the residuals (not from H, g) so that it is exact.
GainFit best_gains(const AffineGains& form, std::span<const PreparedSample> samples,
                   const ParameterBounds& bounds) {
  double h00 = 0.0, h01 = 0.0, h11 = 0.0, g0 = 0.0, g1 = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double target = samples[i].rssi_dbm - form.constant[i];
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
    const double cost = cost_of(form, samples, gain_max, gain_min);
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

struct ProfilePoint {
  double shift_rad = 0.0;
  GainFit gains;
};

}  // namespace

LeastSquaresMinimum least_squares_minimum(const RssiModel& model, std::span<const PreparedSample> samples,
                                          const ParameterBounds& bounds, int shift_grid_points,
                                          double distinct_shift_rad) {
  if (samples.empty())
    throw InvalidArgument("samples", "0", "at least one sample");
  for (const PreparedSample& s : samples)
    if (!std::isfinite(s.rssi_dbm) || !std::isfinite(s.fixed_dbm) || !std::isfinite(s.line_of_sight_rad) ||
        !std::isfinite(s.own_antenna_heading_rad) || !std::isfinite(s.remote_array_factor))
      throw InvalidArgument("samples", "a non-finite value", "finite samples");
  if (shift_grid_points < 3)
    throw InvalidArgument("shift_grid_points", std::to_string(shift_grid_points), "must be >= 3");
  if (!(distinct_shift_rad > 0.0))
    throw InvalidArgument("distinct_shift_rad", std::to_string(distinct_shift_rad), "must be > 0");
  const auto profile = [&](double shift_rad) {
    return ProfilePoint{shift_rad, best_gains(affine_gains(model, samples, shift_rad), samples, bounds)};
  };
  const double limit = bounds.environment_shift_limit_rad;
  const double cell = 2.0 * limit / (shift_grid_points - 1);
  std::vector<ProfilePoint> grid;
  for (int j = 0; j < shift_grid_points; ++j)
    grid.push_back(profile(j == shift_grid_points - 1 ? limit : -limit + j * cell));
  // Every local minimum of the grid (endpoints included), refined inside its cell by Brent's method.
  std::vector<ProfilePoint> minima;
  const auto cost = [&](int j) { return grid[static_cast<std::size_t>(j)].gains.cost; };
  for (int j = 0; j < shift_grid_points; ++j) {
    const bool below_left = j == 0 || cost(j) < cost(j - 1);
    const bool not_above_right = j == shift_grid_points - 1 || cost(j) <= cost(j + 1);
    if (!below_left || !not_above_right)
      continue;
    const double low = grid[static_cast<std::size_t>(std::max(j - 1, 0))].shift_rad;
    const double high = grid[static_cast<std::size_t>(std::min(j + 1, shift_grid_points - 1))].shift_rad;
    const auto [shift, refined_cost] = boost::math::tools::brent_find_minima(
        [&](double s) { return profile(s).gains.cost; }, low, high, std::numeric_limits<double>::digits / 2);
    const ProfilePoint refined = profile(shift);
    minima.push_back(refined_cost < cost(j) ? refined : grid[static_cast<std::size_t>(j)]);
  }
  std::sort(minima.begin(), minima.end(),
            [](const ProfilePoint& a, const ProfilePoint& b) { return a.gains.cost < b.gains.cost; });
  const ProfilePoint& best = minima.front();
  LeastSquaresMinimum result;
  result.parameters = {best.gains.gain_max, best.gains.gain_min, best.shift_rad};
  result.cost_db2 = best.gains.cost;
  result.rms_residual_db = std::sqrt(best.gains.cost / static_cast<double>(samples.size()));
  result.runner_up_cost_db2 = std::numeric_limits<double>::infinity();
  for (const std::vector<ProfilePoint>* points : {&grid, &minima})
    for (const ProfilePoint& point : *points)
      if (std::abs(point.shift_rad - best.shift_rad) >= distinct_shift_rad &&
          point.gains.cost < result.runner_up_cost_db2) {
        result.runner_up_cost_db2 = point.gains.cost;
        result.runner_up_shift_rad = point.shift_rad;
      }
  return result;
}

}  // namespace acda::learning
