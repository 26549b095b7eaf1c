#include "acda/learning/least_squares_minimum.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <boost/math/tools/minima.hpp>

#include "acda/error.hpp"
#include "box_constrained_gains.hpp"

namespace acda::learning {
namespace {

using detail::AffineGains;
using detail::GainFit;

/// The samples' affine form in the gains at one shift: z_R = c_i + a_i G_max + b_i G_min.
AffineGains affine_gains(const RssiModel& model, std::span<const PreparedSample> samples, double shift_rad) {
  AffineGains form;
  const EnvironmentParameters zero_gains{0.0, 0.0, shift_rad};
  Eigen::RowVector3d jacobian;
  for (const PreparedSample& sample : samples) {
    form.constant.push_back(model.predict_rssi_dbm(zero_gains, sample, &jacobian));
    form.gain_max.push_back(jacobian[0]);  // the model is affine in the gains: these are exact
    form.gain_min.push_back(jacobian[1]);
    form.measured.push_back(sample.rssi_dbm);
  }
  return form;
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
    return ProfilePoint{shift_rad, detail::best_gains(affine_gains(model, samples, shift_rad), bounds)};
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
