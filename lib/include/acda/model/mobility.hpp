#pragma once
// Smooth-turn random mobility (paper Section II-A1, eqs. 1-7, with the corrections of the paper's notes):
// a maneuver is (speed, curvature); speed ~ U[speed_min, speed_max], curvature kappa = 1/r ~ N(mean, std^2)
// (or any other pdf of each, a uq distribution), the duration of a maneuver ~ Exp(switch_rate). Turn rate
// omega = speed * curvature (eq. 5, corrected). The maneuver pdf is a uq joint distribution: model builds on
// uq's distributions (uq knows nothing of model).
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "acda/model/angles.hpp"
#include "acda/random.hpp"
#include "acda/uq/distribution.hpp"
#include "acda/uq/joint_distribution.hpp"

namespace acda::model {

/// Planar state of one UAV: [x (m), y (m), heading phi (rad, wrapped)], eq. (4).
using UavState = Eigen::Vector3d;
/// The row of x in UavState.
inline constexpr int kStateX = 0;
/// The row of y in UavState.
inline constexpr int kStateY = 1;
/// The row of the heading in UavState.
inline constexpr int kStateHeading = 2;

/// Type-1 random variables of one maneuver (eqs. 2, 3, 6, 7).
struct Maneuver {
  double speed_mps = 0.0;                                                 ///< v (m/s).
  double curvature_per_m = 0.0;                                           ///< 1/r; 0 is straight flight.
  double turn_rate_radps() const { return speed_mps * curvature_per_m; }  ///< eq. (5): omega = v kappa.
};

/// How `step_smooth_turn` integrates a maneuver over one sampling period.
enum class MotionIntegrator {
  kPaperEuler,  ///< eq. (4) as printed: position moves along the heading at the start of the step.
  kExactArc,    ///< exact arc of radius 1/|kappa| (the continuous smooth turn); straight line at kappa = 0.
};

/// One step of the dynamics f of eq. (4); the heading of the result is wrapped to (-pi, pi].
UavState step_smooth_turn(const UavState& state, const Maneuver& maneuver, double step_s,
                          MotionIntegrator integrator = MotionIntegrator::kPaperEuler);
namespace detail {
/// The exact arc's displacement along and across the initial heading: distance sinc(turn), distance
/// versinc(turn).
void exact_arc_offsets(double distance_m, double turn_rad, double& along_m, double& across_m);
}  // namespace detail

/// The same step given the cosine and sine of the state's heading, for a caller that computes them once for
/// many maneuvers from one state, or for many states at once (vectorised). Inline: a filter calls it per
/// sigma point.
inline UavState step_smooth_turn(const UavState& state, double cos_heading, double sin_heading,
                                 const Maneuver& maneuver, double step_s,
                                 MotionIntegrator integrator = MotionIntegrator::kPaperEuler) {
  const double distance = maneuver.speed_mps * step_s;
  const double turn = maneuver.turn_rate_radps() * step_s;
  UavState next;
  if (integrator == MotionIntegrator::kPaperEuler) {
    // eq. (4): the position advances along the heading at the start of the step.
    next[kStateX] = state[kStateX] + distance * cos_heading;
    next[kStateY] = state[kStateY] + distance * sin_heading;
  } else {
    // Exact arc: integral of v (cos, sin)(phi + omega t) dt over the step, written so kappa = 0 is exact.
    double along = 0.0, across = 0.0;
    detail::exact_arc_offsets(distance, turn, along, across);
    next[kStateX] = state[kStateX] + along * cos_heading - across * sin_heading;
    next[kStateY] = state[kStateY] + along * sin_heading + across * cos_heading;
  }
  const double heading = state[kStateHeading] + turn;
  next[kStateHeading] = (heading > -kPi && heading <= kPi) ? heading : wrap_angle(heading);
  return next;
}

/// Which per-step switching probability a filter or controller assumes.
enum class SwitchProbabilityForm {
  kPaper,  ///< P = lambda delta (eq. 21)
  kExact,  ///< P = 1 - exp(-lambda delta): at least one switch in a step of Exp(lambda) durations
};
/// "paper", "exact".
const char* to_string(SwitchProbabilityForm form);

/// The pdfs of one UAV's maneuvers (eqs. 1-3). Defaults: Table III's real values (the paper's notes).
struct MobilityModel {
  /// The uniform speed pdf (eq. 2) and the normal curvature pdf (eq. 3), where speed_pdf and curvature_pdf
  /// are not given.
  double speed_min_mps = 10.0;
  double speed_max_mps = 15.0;        ///< the uniform speed pdf's upper end (m/s).
  double curvature_mean_per_m = 0.0;  ///< the normal curvature pdf's mean (1/m).
  double curvature_std_per_m = 0.01;  ///< its standard deviation (1/m).
  double switch_rate_per_s = 0.5;     ///< lambda of eq. (1); the mean maneuver duration is 1 / lambda.
  /// Any other pdf of a new maneuver's speed (m/s, support in [0, inf)) or curvature (1/m), e.g. a beta on
  /// an interval or a truncated normal; null: the uniform and normal above. Every draw and every expectation
  /// over a new maneuver (the simulator, the estimators, the value function) takes these.
  std::shared_ptr<const uq::Distribution> speed_pdf;
  std::shared_ptr<const uq::Distribution> curvature_pdf;  ///< as speed_pdf, for the curvature.

  /// The new maneuver's pdf: speed then curvature ("speed_mps", "curvature_per_m").
  uq::JointDistribution maneuver_distribution() const;
  /// Moments and support of the new maneuver's speed and curvature (those of maneuver_distribution()).
  double mean_speed_mps() const;
  double speed_variance() const;  ///< (m/s)^2
  /// The speed's support (m/s).
  uq::Support speed_support() const;
  /// The curvature's mean (1/m).
  double mean_curvature_per_m() const;
  double curvature_variance() const;      ///< (1/m)^2
  double curvature_spread_per_m() const;  ///< its standard deviation

  /// 1 / lambda (s).
  double mean_duration_s() const { return 1.0 / switch_rate_per_s; }
  /// P = lambda * delta of eq. (21), the paper's first-order form; requires lambda * delta <= 1 (validated by
  /// the scenario).
  double switch_probability(double step_s) const { return switch_rate_per_s * step_s; }
  /// 1 - exp(-lambda * delta): the exact probability that at least one switch falls in a step of the
  /// continuous-time Exp(lambda) durations that sample_maneuver_schedule draws (0.39 against eq. 21's 0.5 at
  /// the defaults).
  double switch_probability_exact(double step_s) const { return -std::expm1(-switch_rate_per_s * step_s); }
  /// P in the given form.
  double switch_probability(double step_s, SwitchProbabilityForm form) const {
    return form == SwitchProbabilityForm::kPaper ? switch_probability(step_s)
                                                 : switch_probability_exact(step_s);
  }
  /// Throws acda::InvalidArgument naming `prefix` + the field when a value is out of range.
  void validate(const std::string& prefix) const;
};

/// Draws a new maneuver from the model's pdfs: eqs. (2)-(3), or its own speed and curvature pdfs.
Maneuver draw_maneuver(const MobilityModel& model, Rng& rng);

/// The maneuver in force at each step k = 0..steps-1 of the sampling grid t = k * step_s. Switching times
/// are drawn in continuous time from Exp(switch_rate); a step takes the maneuver in force at its start.
struct ManeuverSchedule {
  std::vector<Maneuver> maneuvers;  ///< maneuvers[k]: the maneuver in force over step k.
  std::vector<char> switched;       ///< switched[k] != 0: a new maneuver starts at step k (never at k = 0).
};
/// Draws the schedule of `steps` steps (>= 0) of `step_s` (> 0) from `model`'s pdfs and switch rate, every
/// draw from `rng`.
ManeuverSchedule sample_maneuver_schedule(const MobilityModel& model, int steps, double step_s, Rng& rng);

}  // namespace acda::model
