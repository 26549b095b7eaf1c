#include "acda/model/gps_3d.hpp"

#include <boost/random/normal_distribution.hpp>

#include "acda/parameter_ranges.hpp"
#include "acda/require.hpp"

namespace acda::model {

Eigen::Matrix3d GpsModel3d::covariance() const {
  const double h = horizontal.noise_std_m * horizontal.noise_std_m;
  return Eigen::Vector3d(h, h, vertical_noise_std_m * vertical_noise_std_m).asDiagonal();
}

void GpsModel3d::validate(const std::string& prefix) const {
  horizontal.validate(prefix);
  require_in(prefix + "vertical_noise_std_m", vertical_noise_std_m, ranges::kGpsNoiseStdM);
}

std::optional<Eigen::Vector3d> measure_gps_3d(const UavState3d& state, const GpsModel3d& gps, double time_s,
                                              Rng& rng) {
  const std::optional<Eigen::Vector2d> plane = measure_gps(state.head<3>(), gps.horizontal, time_s, rng);
  boost::random::normal_distribution<double> vertical(0.0, gps.vertical_noise_std_m);
  const double altitude = state[kStateAltitude] + vertical(rng);
  if (!plane)
    return std::nullopt;
  return Eigen::Vector3d(plane->x(), plane->y(), altitude);
}

}  // namespace acda::model
