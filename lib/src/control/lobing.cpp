#include "acda/control/lobing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "acda/error.hpp"
#include "acda/model/angles.hpp"
#include "acda/parameter_ranges.hpp"
#include "acda/require.hpp"

namespace acda::control {

void SequentialLobing::validate(const std::string& prefix) const {
  require_in(prefix + "amplitude_rad", amplitude_rad, ranges::kAntennaOffsetRad);
  require_in(prefix + "bearing_sigmas", bearing_sigmas, ranges::kSigmas);
}

double SequentialLobing::offset_rad(long index, double bearing_std_rad) const {
  double amplitude = amplitude_rad;
  if (bearing_sigmas > 0.0 && std::isfinite(bearing_std_rad))
    amplitude = std::min(amplitude_rad, bearing_sigmas * std::max(bearing_std_rad, 0.0));
  const long phase = code == LobeCode::kAlternate ? index % 2 : (index % 4) / 2;
  return phase == 0 ? amplitude : -amplitude;
}

double bearing_standard_deviation_rad(const Eigen::Vector2d& from_m, const Eigen::Vector2d& remote_m,
                                      const Eigen::Matrix2d& covariance) {
  const Eigen::Vector2d line = remote_m - from_m;
  const double distance = line.norm();
  if (!(distance > 0.0))  // on top of each other, or NaN: no bearing to speak of
    return std::numeric_limits<double>::infinity();
  const Eigen::Vector2d across(-line.y() / distance, line.x() / distance);
  return std::sqrt(std::max(across.dot(covariance * across), 0.0)) / std::max(distance, 1.0);
}

}  // namespace acda::control
