#include "acda/estimation/smooth_turn_process.hpp"

#include "acda/require.hpp"

namespace acda::estimation {

Matrix<3> ProcessNoise::covariance() const {
  return Vector<3>(position_std_m * position_std_m, position_std_m * position_std_m,
                   heading_std_rad * heading_std_rad)
      .asDiagonal();
}

void ProcessNoise::validate(const std::string& prefix) const {
  require_positive(prefix + "position_std_m", position_std_m);
  require_positive(prefix + "heading_std_rad", heading_std_rad);
}

}  // namespace acda::estimation
