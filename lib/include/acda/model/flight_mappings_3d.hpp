#pragma once
// The mappings of a UAV's uncertain 3-D maneuver (beyond the paper): speed v, curvature kappa and climb rate
// c, the three inputs of maneuver_distribution_3d (vertical_mobility.hpp), ready to hand to any uncertainty
// backend of acda::uq as paper_mappings.hpp's are of the 2-D maneuver: callables taking an indexable
// maneuver m (m[0] speed in m/s, m[1] curvature in 1/m, m[2] climb rate in m/s), such as a column of a
// point set. With c = 0, both UAVs at one altitude and the antennas level, each is its 2-D twin.
#include <string>

#include <Eigen/Core>

#include "acda/model/pan_tilt.hpp"
#include "acda/model/paper_mappings.hpp"
#include "acda/model/vertical_mobility.hpp"

namespace acda::model {

/// The N-step prediction of the position in 3-D.
struct MultiStepPrediction3d {
  UavState3d state = UavState3d(0.0, 0.0, 0.0, 100.0);          ///< the state now
  VerticalMobility vertical;                                    ///< the altitude limits it is held within
  double step_s = 1.0;                                          ///< delta (s)
  int steps = 5;                                                ///< the number of steps, >= 0
  MotionIntegrator integrator = MotionIntegrator::kPaperEuler;  ///< how the horizontal steps are integrated
  /// The position (x, y, altitude; m) after `steps` steps of the maneuver m = (speed, curvature, climb).
  template <class ManeuverInput>
  Eigen::Vector3d operator()(const ManeuverInput& m) const {
    return predicted_position(m[0], m[1], m[2]);
  }
  /// The same, by step_flight_3d.
  Eigen::Vector3d predicted_position(double speed_mps, double curvature_per_m, double climb_rate_mps) const;
};

/// Everything eq. (26) in 3-D needs but the remote UAV's uncertain maneuver: both UAVs, their pan-tilt
/// antennas and the motors' rates (the controls), the radio. The local UAV flies its known maneuver and
/// climb rate. Both are held within `vertical`'s altitude limits.
struct LinkLookAhead3d {
  LinkBudget link;                                              ///< the radio
  LookAheadWindow window;                                       ///< N, alpha, delta
  VerticalMobility vertical;                                    ///< the altitude limits
  UavState3d local_state = UavState3d(0.0, 0.0, 0.0, 100.0);    ///< the local UAV's state now
  Maneuver local_maneuver;                                      ///< its own known maneuver
  double local_climb_rate_mps = 0.0;                            ///< its own known climb rate
  Pointing local_axis;                                          ///< its antenna's axis now
  PanTiltRates local_rates;                                     ///< its motors' rates (eq. 8 in 3-D)
  PanTiltAntenna local_antenna;                                 ///< its antenna and motor limits
  UavState3d remote_state = UavState3d(40.0, 0.0, 0.0, 100.0);  ///< the remote UAV's state now
  Pointing remote_axis;                                         ///< its antenna's axis now
  PanTiltRates remote_rates;                                    ///< its motors' rates
  PanTiltAntenna remote_antenna;                                ///< its antenna and motor limits
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix) const;
};

/// eq. (26) in 3-D: sum_{l=0..N} alpha^l z_R[l], the noise-free 3-D RSSI (dBm, pan_tilt.hpp) at step l with
/// the remote UAV flying (speed, curvature, climb rate) from step 0 and each antenna's motors at their rates
/// (step_pan_tilt). Does not validate `setting`.
double discounted_rssi_sum_3d(const LinkLookAhead3d& setting, double remote_speed_mps,
                              double remote_curvature_per_m, double remote_climb_rate_mps);

/// eq. (26) in 3-D as a callable of the maneuver.
class DiscountedRssi3d {
 public:
  /// Throws acda::InvalidArgument naming the field when `setting` is out of range.
  explicit DiscountedRssi3d(LinkLookAhead3d setting);
  /// The discounted RSSI sum (dBm) for the maneuver m = (speed, curvature, climb rate).
  template <class ManeuverInput>
  double operator()(const ManeuverInput& m) const {
    return discounted_rssi_sum_3d(setting_, m[0], m[1], m[2]);
  }
  /// The setting, validated.
  const LinkLookAhead3d& setting() const { return setting_; }

 private:
  LinkLookAhead3d setting_;
};

}  // namespace acda::model
