#include "acda/learning/pan_tilt_least_squares_minimum.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <boost/math/tools/minima.hpp>

#include "acda/error.hpp"
#include "box_constrained_gains.hpp"

namespace acda::learning {
namespace {

struct ProfilePoint {
  double azimuth_rad = 0.0, elevation_rad = 0.0;
  detail::GainFit gains;
};

}  // namespace

PanTiltLeastSquaresMinimum pan_tilt_least_squares_minimum(const PanTiltRssiModel& model,
                                                          std::span<const PanTiltRssiSample> samples,
                                                          const PanTiltBounds& bounds, int grid_points) {
  std::vector<PreparedPanTiltSample> prepared;
  for (const PanTiltRssiSample& sample : samples) {
    if (!sample.is_finite())
      throw InvalidArgument("samples", "a non-finite value", "finite samples");
    prepared.push_back(model.prepare(sample));
  }
  PanTiltFitSetup setup;
  setup.model = model;
  setup.bounds = bounds;
  return pan_tilt_least_squares_minimum(setup, prepared, grid_points);
}

PanTiltLeastSquaresMinimum pan_tilt_least_squares_minimum(const PanTiltFitSetup& setup,
                                                          std::span<const PreparedPanTiltSample> samples,
                                                          int grid_points) {
  if (samples.empty())
    throw InvalidArgument("samples", "0", "at least one sample");
  for (const PreparedPanTiltSample& s : samples)
    if (!std::isfinite(s.rssi_dbm) || !std::isfinite(s.fixed_dbm) ||
        !std::isfinite(s.line_of_sight.azimuth_rad) || !std::isfinite(s.line_of_sight.elevation_rad) ||
        !std::isfinite(s.own_axis.azimuth_rad) || !std::isfinite(s.own_axis.elevation_rad))
      throw InvalidArgument("samples", "a non-finite value", "finite samples");
  if (grid_points < 3)
    throw InvalidArgument("grid_points", std::to_string(grid_points), "must be >= 3");
  const PanTiltRssiModel& model = setup.model;
  const PanTiltBounds& bounds = setup.bounds;
  const auto profile = [&](double azimuth, double elevation) {
    detail::AffineGains form;
    const PanTiltEnvironment zero_gains{0.0, 0.0, azimuth, elevation};
    Eigen::RowVector4d jacobian;
    for (const PreparedPanTiltSample& sample : samples) {
      form.constant.push_back(model.predict_rssi_dbm(zero_gains, sample, &jacobian));
      form.gain_max.push_back(jacobian[0]);  // affine in the gains: exact
      form.gain_min.push_back(jacobian[1]);
      form.measured.push_back(sample.rssi_dbm);
    }
    if (setup.gain_min_prior_sd_db > 0.0) {  // the prior's row: weight (G_min - mean)
      const double weight = setup.rssi_noise_sigma_db / setup.gain_min_prior_sd_db;
      form.constant.push_back(0.0);
      form.gain_max.push_back(0.0);
      form.gain_min.push_back(weight);
      form.measured.push_back(weight * setup.prior_gain_min_dbi);
    }
    ProfilePoint point{azimuth, elevation, detail::best_gains(form, bounds.horizontal)};
    for (const auto [value, sd] : {std::pair{azimuth, setup.azimuth_shift_prior_sd_rad},
                                   std::pair{elevation, setup.elevation_shift_prior_sd_rad}})
      if (sd > 0.0)
        point.gains.cost += std::pow(setup.rssi_noise_sigma_db / sd * value, 2);  // the shifts' priors
    return point;
  };
  const double azimuth_limit = bounds.horizontal.environment_shift_limit_rad;
  const double elevation_limit = bounds.elevation_shift_limit_rad;
  const auto node = [&](double limit, int j) {
    return j == grid_points - 1 ? limit : -limit + j * (2.0 * limit / (grid_points - 1));
  };
  ProfilePoint best;
  int best_i = 0, best_j = 0;
  for (int i = 0; i < grid_points; ++i)
    for (int j = 0; j < grid_points; ++j) {
      const ProfilePoint point = profile(node(azimuth_limit, i), node(elevation_limit, j));
      if (point.gains.cost < best.gains.cost) {
        best = point;
        best_i = i;
        best_j = j;
      }
    }
  // Nested Brent over the grid cells on either side of the best node.
  const int bits = std::numeric_limits<double>::digits / 2;
  const double elevation_low = node(elevation_limit, std::max(best_j - 1, 0));
  const double elevation_high = node(elevation_limit, std::min(best_j + 1, grid_points - 1));
  const auto inner = [&](double azimuth) {
    const auto [elevation, cost] = boost::math::tools::brent_find_minima(
        [&](double e) { return profile(azimuth, e).gains.cost; }, elevation_low, elevation_high, bits);
    return profile(azimuth, elevation);
  };
  const auto [azimuth, outer_cost] = boost::math::tools::brent_find_minima(
      [&](double a) { return inner(a).gains.cost; }, node(azimuth_limit, std::max(best_i - 1, 0)),
      node(azimuth_limit, std::min(best_i + 1, grid_points - 1)), bits);
  if (const ProfilePoint refined = inner(azimuth); refined.gains.cost < best.gains.cost)
    best = refined;
  PanTiltLeastSquaresMinimum result;
  result.parameters = {best.gains.gain_max, best.gains.gain_min, best.azimuth_rad, best.elevation_rad};
  result.cost_db2 = best.gains.cost;
  result.rms_residual_db = std::sqrt(best.gains.cost / static_cast<double>(samples.size()));
  return result;
}

namespace {

/// The fitter whose fit is the global minimum.
class ProfileFitter final : public PanTiltFitter {
 public:
  ProfileFitter(const PanTiltFitSetup& setup, int grid_points)
      : PanTiltFitter(setup), grid_points_(grid_points) {
    if (grid_points < 3)
      throw InvalidArgument("grid_points", std::to_string(grid_points), "must be >= 3");
  }
  std::string name() const override { return kProfileFitterName; }

 private:
  void solve(std::span<const PreparedPanTiltSample> samples, Eigen::Vector4d& estimate,
             PanTiltFit& fit) override {
    estimate = pan_tilt_least_squares_minimum(setup(), samples, grid_points_).parameters.as_vector();
    fit.termination = FitTermination::converged;
    fit.message = "the profile's grid minimum, refined by nested Brent searches";
  }
  int grid_points_;
};

}  // namespace

std::unique_ptr<PanTiltFitter> make_profile_fitter(const PanTiltFitSetup& setup, int grid_points) {
  return std::make_unique<ProfileFitter>(setup, grid_points);
}

}  // namespace acda::learning
