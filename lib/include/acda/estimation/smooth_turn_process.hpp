#pragma once
// The process of the paper's 3-state filters: one step of the smooth-turn dynamics f of eq. (4) under a given
// maneuver (speed, curvature), plus additive process noise Q (our choice: the simulated flight has none, but
// a filter needs Q > 0 for model errors such as an estimated maneuver, Remark 1).
#include <algorithm>
#include <string>

#include <Eigen/Core>

#include "acda/estimation/state_space.hpp"
#include "acda/model/mobility.hpp"
#include "acda/uq/batch_math.hpp"

namespace acda::estimation {

/// The heading (component 2) is the one angle of the UAV state [x, y, heading].
inline AngleComponents<3> uav_state_angles() {
  return AngleComponents<3>::only(model::kStateHeading);
}

/// The sines and cosines a batch step of SmoothTurnProcess takes, when its caller has them: several
/// maneuvers stepping one set of states (the switching estimator's branches, from one prior's sigma points)
/// share those of the headings.
struct SmoothTurnTrig {
  const double* heading_sines = nullptr;    ///< of each state's heading, in the order of the states
  const double* heading_cosines = nullptr;  ///< of each state's heading, in the order of the states
  double turn_sine = 0.0;                   ///< sin(turn_rate * step_s)
  double turn_cosine = 1.0;                 ///< cos(turn_rate * step_s)
};

/// f(x) = step_smooth_turn(x, maneuver, step_s, integrator). It is also a batch mapping of uq (Value, and the
/// call on many states at once), which the UKF uses: the sines and cosines of all headings then come from
/// one vectorised call (uq::batch_sincos), or from `trig`.
struct SmoothTurnProcess {
  /// The state [x, y, heading].
  using Value = Vector<3>;
  model::Maneuver maneuver;  ///< the maneuver in force over the step.
  double step_s = 1.0;       ///< delta (s), > 0.
  model::MotionIntegrator integrator = model::MotionIntegrator::kPaperEuler;  ///< how the step is integrated.
  /// Null, or the trig of the states every batch call is given (uq::batch_sincos's values) and of the turn:
  /// then no trig of its own.
  const SmoothTurnTrig* trig = nullptr;
  /// f(state): the state one step later.
  Vector<3> operator()(const Vector<3>& state) const {
    return model::step_smooth_turn(state, maneuver, step_s, integrator);
  }
  /// `states`: 3 x n; `next` (3 x n) receives f of each column.
  void operator()(const Eigen::Ref<const Eigen::MatrixXd>& states,
                  Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> next) const;
  /// The same, and in row 2 of `sines` and `cosines` (3 x n) those of the new headings, from the old ones'
  /// and the turn's by the angle-addition formulas (no trig of their own; AngleTrig). Returns the rows
  /// filled.
  AngleComponents<3> operator()(const Eigen::Ref<const Eigen::MatrixXd>& states,
                                Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> next,
                                Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> sines,
                                Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> cosines) const;
  /// The same on C states of a fixed size (the UKF's sigma points), inline so that its loop unrolls.
  template <int C>
  AngleComponents<3> operator()(const Eigen::Matrix<double, 3, C>& states, Eigen::Matrix<double, 3, C>& next,
                                Eigen::Matrix<double, 3, C>& sines,
                                Eigen::Matrix<double, 3, C>& cosines) const {
    step_all(states, next, &sines(model::kStateHeading, 0), &cosines(model::kStateHeading, 0), 3);
    return uav_state_angles();
  }

 private:
  /// `next` = f of each column of `states`; when `new_heading_sines` is not null, the sines and cosines of
  /// the new headings too, `trig_stride` apart.
  template <class States, class Next>
  void step_all(const States& states, Next& next, double* new_heading_sines, double* new_heading_cosines,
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
};

/// Q = diag(position_std^2, position_std^2, heading_std^2), per step.
struct ProcessNoise {
  double position_std_m = 0.05;    ///< m per step, > 0.
  double heading_std_rad = 0.005;  ///< rad per step, > 0.
  /// Q (m^2, rad^2).
  Matrix<3> covariance() const;
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix) const;
};

}  // namespace acda::estimation
