#pragma once
// 3-D flight (beyond the paper, its future work): the paper's smooth turns in the horizontal plane
// (mobility.hpp) and a vertical random process of its own, as the smooth-turn literature extends the model:
// climb-rate maneuvers switching at Exp(lambda_v) times, each new climb rate drawn from its pdf, the altitude
// held within limits. With the climb rate 0 (level()), a 3-D flight is the 2-D one at a fixed altitude.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "acda/model/mobility.hpp"
#include "acda/random.hpp"
#include "acda/uq/distribution.hpp"
#include "acda/uq/joint_distribution.hpp"

namespace acda::model {

/// A 3-D state: x, y (m), heading (rad), altitude (m). Its head<3>() is the 2-D UavState.
using UavState3d = Eigen::Vector4d;
inline constexpr int kStateAltitude = 3;  ///< the altitude's index in UavState3d
/// The position (x, y, altitude) of a 3-D state (m).
inline Eigen::Vector3d position_of(const UavState3d& state) {
  return {state[0], state[1], state[kStateAltitude]};
}

/// The vertical process: climb rates (m/s, up positive) switching at Exp(switch_rate_per_s) times.
struct VerticalMobility {
  double climb_rate_mean_mps = 0.0;  ///< the normal climb-rate pdf's mean (m/s), in [-50, 50]
  double climb_rate_std_mps = 0.0;   ///< its standard deviation (m/s), in [0, 50]; 0 and mean 0: level flight
  /// Any other pdf of a new climb rate (m/s); null: the normal above.
  std::shared_ptr<const uq::Distribution> climb_rate_pdf;
  double switch_rate_per_s = 0.2;  ///< lambda_v; the mean climb maneuver lasts 1 / lambda_v
  double altitude_min_m = 20.0;    ///< the lowest altitude flown (m)
  double altitude_max_m = 400.0;   ///< the highest (m), > altitude_min_m

  /// The new climb rate's pdf: climb_rate_pdf, or the normal; a fixed climb rate (std 0, no pdf) has none:
  /// throws acda::InvalidArgument.
  std::shared_ptr<const uq::Distribution> climb_rate_distribution() const;
  /// Whether every climb rate is 0 (no pdf, mean and standard deviation 0): the 2-D special case.
  bool level() const;
  /// Throws acda::InvalidArgument naming `prefix` + the field when a value is out of range.
  void validate(const std::string& prefix) const;
};

/// A new climb rate drawn from the pdf (m/s).
double draw_climb_rate(const VerticalMobility& vertical, Rng& rng);

/// The climb rate in force at each step k = 0..steps-1, switching as ManeuverSchedule's maneuvers do (eq. 1).
struct ClimbSchedule {
  std::vector<double> climb_rates_mps;  ///< climb_rates_mps[k]: in force over step k
  std::vector<char> switched;           ///< switched[k] != 0: a new climb rate from step k (never k = 0)
};
/// Draws `steps` steps (>= 0) of `step_s` (> 0), every draw from `rng`.
ClimbSchedule sample_climb_schedule(const VerticalMobility& vertical, int steps, double step_s, Rng& rng);

/// A new 3-D maneuver's pdf: speed, curvature, climb rate ("speed_mps", "curvature_per_m", "climb_rate_mps");
/// throws acda::InvalidArgument where the climb rate is fixed (VerticalMobility::climb_rate_distribution).
uq::JointDistribution maneuver_distribution_3d(const MobilityModel& horizontal,
                                               const VerticalMobility& vertical);

/// One step of 3-D flight: x, y, heading by step_smooth_turn (eq. 4, the 2-D step to the bit), the altitude
/// by climb_rate step_s, held within [altitude_min_m, altitude_max_m].
UavState3d step_flight_3d(const UavState3d& state, const Maneuver& maneuver, double climb_rate_mps,
                          const VerticalMobility& vertical, double step_s,
                          MotionIntegrator integrator = MotionIntegrator::kPaperEuler);

}  // namespace acda::model
