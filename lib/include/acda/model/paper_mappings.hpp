#pragma once
// The paper's mappings of the remote UAV's uncertain maneuver (speed v, curvature kappa), ready to hand
// to any uncertainty backend of acda::uq: plain functions, and callable objects taking an indexable
// maneuver m (m[0] = speed in m/s, m[1] = curvature in 1/m) such as a column of a point set.
#include <string>

#include "acda/model/link.hpp"
#include "acda/model/mobility.hpp"

namespace acda::model {

/// eq. (18): G_2(v, kappa, x_2[k-1]) = f(x_2[k-1], v, kappa), the state one step after a switch.
UavState predict_after_switch(const UavState& state, double speed_mps, double curvature_per_m, double step_s,
                              MotionIntegrator integrator = MotionIntegrator::kPaperEuler);

/// The state after `steps` steps (>= 0) of the same maneuver. Its heading is wrapped to (-pi, pi]: a
/// linear mean of it is meaningful only while the heading stays away from +-pi over the inputs' support.
UavState predict_steps(const UavState& state, double speed_mps, double curvature_per_m, double step_s,
                       int steps, MotionIntegrator integrator = MotionIntegrator::kPaperEuler);

/// The look-ahead window of eqs. (14)/(26).
struct LookAheadWindow {
  int steps = 5;          ///< N (papers/liu2020/README.md default), [0, 10000]
  double discount = 0.9;  ///< alpha, (0, 1]
  double step_s = 1.0;    ///< delta, > 0
  MotionIntegrator integrator = MotionIntegrator::kPaperEuler;  ///< how the steps are integrated.
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix) const;
};

/// Everything eq. (26) needs but the remote UAV's uncertain maneuver: both UAVs, their antennas and the
/// antennas' turn rates (the controls u_1, u_2), the radio. The local UAV flies its known maneuver.
struct LinkLookAhead {
  LinkBudget link;                           ///< the radio.
  LookAheadWindow window;                    ///< N, alpha, delta.
  UavState local_state = UavState::Zero();   ///< the local UAV's state now.
  Maneuver local_maneuver;                   ///< its own known maneuver.
  double local_antenna_heading_rad = 0.0;    ///< its antenna's heading now (rad).
  double local_antenna_rate_radps = 0.0;     ///< omega'_1 of eq. (8)
  AntennaInEnvironment local_antenna;        ///< its antenna.
  UavState remote_state = UavState::Zero();  ///< the remote UAV's state now.
  double remote_antenna_heading_rad = 0.0;   ///< its antenna's heading now (rad).
  double remote_antenna_rate_radps = 0.0;    ///< omega'_2 of eq. (8)
  AntennaInEnvironment remote_antenna;       ///< its antenna.
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix) const;
};

/// eqs. (14)/(26): sum_{l=0..N} alpha^l z_R[l], the noise-free RSSI (dBm) at step l with the remote UAV
/// flying (speed, curvature) from step 0 and each antenna turning by eq. (8). Does not validate `setting`.
double discounted_rssi_sum(const LinkLookAhead& setting, double remote_speed_mps,
                           double remote_curvature_per_m);

/// eq. (18) as a callable of the maneuver: returns the 3-vector state. It is also a batch mapping of acda::uq
/// (Value, and the call on many maneuvers at once): the heading's cos and sin are then computed once.
struct OneStepPrediction {
  /// The state.
  using Value = UavState;
  UavState state = UavState::Zero();                            ///< the state before the step.
  double step_s = 1.0;                                          ///< delta (s).
  MotionIntegrator integrator = MotionIntegrator::kPaperEuler;  ///< how the step is integrated.
  /// The state after one step of the maneuver m = (speed, curvature).
  template <class ManeuverInput>
  UavState operator()(const ManeuverInput& m) const {
    return predict_after_switch(state, m[0], m[1], step_s, integrator);
  }
  /// `maneuvers`: 2 x n (speed, curvature) columns; `states` (3 x n) receives the state after each.
  void operator()(const Eigen::Ref<const Eigen::MatrixXd>& maneuvers,
                  Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> states) const;
};

/// The N-step prediction as a callable of the maneuver.
struct MultiStepPrediction {
  UavState state = UavState::Zero();                            ///< the state now.
  double step_s = 1.0;                                          ///< delta (s).
  int steps = 5;                                                ///< the number of steps, >= 0.
  MotionIntegrator integrator = MotionIntegrator::kPaperEuler;  ///< how the steps are integrated.
  /// The state after `steps` steps of the maneuver m = (speed, curvature).
  template <class ManeuverInput>
  UavState operator()(const ManeuverInput& m) const {
    return predict_steps(state, m[0], m[1], step_s, steps, integrator);
  }
};

/// eq. (26) as a callable of the maneuver; validates the setting once, on construction.
class DiscountedRssi {
 public:
  /// Throws acda::InvalidArgument naming the field when `setting` is out of range.
  explicit DiscountedRssi(LinkLookAhead setting);
  /// The discounted RSSI sum (dBm) for the maneuver m = (speed, curvature).
  template <class ManeuverInput>
  double operator()(const ManeuverInput& m) const {
    return discounted_rssi_sum(setting_, m[0], m[1]);
  }
  /// The setting, validated.
  const LinkLookAhead& setting() const { return setting_; }

 private:
  LinkLookAhead setting_;
};

}  // namespace acda::model
