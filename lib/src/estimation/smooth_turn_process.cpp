#include "acda/estimation/smooth_turn_process.hpp"

#include <algorithm>

#include "acda/require.hpp"
#include "acda/uq/batch_math.hpp"

namespace acda::estimation {

void SmoothTurnProcess::step_all(const Eigen::Ref<const Eigen::MatrixXd>& states,
                                 Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> next,
                                 double* new_heading_sines, double* new_heading_cosines,
                                 Eigen::Index trig_stride) const {
  constexpr Eigen::Index kChunk = 31;  // + the turn: 32 angles per vectorised call
  double angles[kChunk + 1], sines[kChunk + 1], cosines[kChunk + 1];
  const bool trig_out = new_heading_sines != nullptr;
  for (Eigen::Index start = 0; start < states.cols(); start += kChunk) {
    const Eigen::Index n = std::min(kChunk, states.cols() - start);
    const double* heading_sines = sines;
    const double* heading_cosines = cosines;
    double turn_sine = 0.0, turn_cosine = 1.0;
    if (trig != nullptr) {
      heading_sines = trig->heading_sines + start;
      heading_cosines = trig->heading_cosines + start;
      turn_sine = trig->turn_sine;
      turn_cosine = trig->turn_cosine;
    } else {
      for (Eigen::Index j = 0; j < n; ++j)
        angles[j] = states(model::kStateHeading, start + j);
      angles[n] = maneuver.turn_rate_radps() * step_s;
      uq::batch_sincos(angles, sines, cosines, trig_out ? n + 1 : n);
      if (trig_out) {
        turn_sine = sines[n];
        turn_cosine = cosines[n];
      }
    }
    for (Eigen::Index j = 0; j < n; ++j) {
      next.col(start + j) = model::step_smooth_turn(states.col(start + j), heading_cosines[j],
                                                    heading_sines[j], maneuver, step_s, integrator);
      if (trig_out) {  // sin and cos of heading + turn
        new_heading_sines[(start + j) * trig_stride] =
            heading_sines[j] * turn_cosine + heading_cosines[j] * turn_sine;
        new_heading_cosines[(start + j) * trig_stride] =
            heading_cosines[j] * turn_cosine - heading_sines[j] * turn_sine;
      }
    }
  }
}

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
