#include "acda/estimation/smooth_turn_process.hpp"

#include "acda/require.hpp"

namespace acda::estimation {

void SmoothTurnProcess::operator()(const Eigen::Ref<const Eigen::MatrixXd>& states,
                                   Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> next) const {
  step_all(states, next, nullptr, nullptr, 0);
}

AngleComponents<3> SmoothTurnProcess::operator()(
    const Eigen::Ref<const Eigen::MatrixXd>& states,
    Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> next,
    Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> sines,
    Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> cosines) const {
  step_all(states, next, &sines(model::kStateHeading, 0), &cosines(model::kStateHeading, 0),
           sines.outerStride());
  return uav_state_angles();
}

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
