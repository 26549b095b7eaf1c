#pragma once
// The value function of eqs. (14)/(25)/(26) for the local UAV's antenna:
//   V(u) = E[ sum_{l=0..N} alpha^l z_R[k+l](x[k+l], u, u_2^*) ],
// the expected discounted RSSI over the look-ahead window, predicted by the learned RSSI model of the
// current iteration (learning::RssiModel with the fitter's parameters, eq. 26's z_{j,R}). Here:
// - u is the local antenna's motor rate omega'_1 on the window's first step. WindowPolicy::kHeld holds it
//   over the whole window as eq. (25) writes u_1[k] (theta_1[k+l] = theta_1[k] + l (u + omega_1) delta,
//   eq. 8); kTrackOptimum (beyond the paper, our default) then turns the antenna towards the predicted
//   optimum at most at the motor limit, a rollout of that base policy. z_R[k] does not depend on u.
// - The local UAV flies its own, known maneuver over the window (a switch of its own is not foreseen).
// - The remote antenna is at its optimum (u_2^*, decentralised): its array factor is 1, so its gain is
//   G_max (the learned one when both antennas are of one type).
// - The remote UAV: starts at its estimate with its estimated current maneuver (Remark 1); at each
//   transition of the window it switches with probability P (eq. 21, or the exact 1 - exp(-lambda delta)).
//   APPROXIMATION: at most one switch inside the window. The remote keeps its current maneuver until a
//   first switch at transition s (probability (1-P)^s P, s = 0..N-1), then flies one new maneuver, drawn
//   from its pdfs, to the end of the window; with probability (1-P)^N it never switches. A second switch
//   would redraw the maneuver: neglected (it widens the spread of the latest, most discounted terms). The
//   expectation over the new maneuver is a weighted point set of a uq backend (MPCM 3x3 by default, as
//   the paper; Monte Carlo, unscented selectable), built once when the value function is constructed.
// Everything that does not depend on u (both trajectories, the line of sight and the free-space term of
// every branch and step) is computed once per control step by prepare(); an evaluation of V(u) then costs
// one gain evaluation per distinct (branch, step): 1 + M l at step l, (N + 1) + M N (N + 1) / 2 in all.
#include <memory>
#include <string>
#include <vector>

#include "acda/choice.hpp"
#include "acda/control/policy_optimizer.hpp"
#include "acda/learning/environment_parameters.hpp"
#include "acda/learning/rssi_model.hpp"
#include "acda/model/mobility.hpp"
#include "acda/model/paper_mappings.hpp"
#include "acda/uq/point_set.hpp"

namespace acda::control {

/// How the own antenna moves over the window after the first step, whose rate u is the decision.
enum class WindowPolicy {
  kHeld,  ///< eq. (25) as written: u_1[k] held over the whole window
  /// A rollout (one policy improvement over a base policy): u on the first step, then the base policy
  /// "turn towards the predicted optimum, at most at the motor limit" (the no-switch branch's optimum).
  /// A held rate that brings the antenna onto the optimum keeps turning past it, so from a heading far off
  /// (after a close pass the antenna may point backwards, on the back lobe between two nulls of eq. 11) no
  /// held rate may be worth more than staying; the rollout's first step is judged by what can follow it
  /// (papers/liu2020/FINDINGS.md, the rollout).
  kTrackOptimum,
};
/// "held", "track" (the names of its ChoiceNames below).
const char* to_string(WindowPolicy policy);

}  // namespace acda::control

template <>
/// The names of WindowPolicy's forms, as a config writes them.
struct acda::ChoiceNames<acda::control::WindowPolicy> {
  /// The enum.
  using WindowPolicy = acda::control::WindowPolicy;
  /// Each form with its name.
  static constexpr std::pair<WindowPolicy, std::string_view> entries[] = {
      {WindowPolicy::kHeld, "held"}, {WindowPolicy::kTrackOptimum, "track"}};
};

namespace acda::control {

/// The options of the value function of eq. (25).
struct ValueFunctionOptions {
  model::LookAheadWindow window;                     ///< N = 5, alpha = 0.9, delta = 1 s.
  WindowPolicy window_policy = WindowPolicy::kHeld;  ///< how the own antenna moves after the first step.
  double motor_limit_radps = 1.5707963267948966;     ///< the base policy's limit (kTrackOptimum), > 0
  /// The point set of the remote's new maneuver (speed, curvature); null: MPCM with 3 points per input.
  std::shared_ptr<const uq::PointSetBackend> backend;
  /// P of eq. (21), or the exact 1 - exp(-lambda delta).
  model::SwitchProbabilityForm switch_probability = model::SwitchProbabilityForm::kPaper;
  /// Throws InvalidArgument naming the field; `remote_mobility` must give P in [0, 1].
  void validate(const std::string& prefix, const model::MobilityModel& remote_mobility) const;
};

/// What the local UAV believes at step k: the arguments of eq. (25).
struct ValueInputs {
  model::UavState local_state = model::UavState::Zero();  ///< the local UAV's estimated state.
  model::Maneuver local_maneuver;                         ///< its own maneuver, known, flown over the window.
  double local_antenna_heading_rad = 0.0;                 ///< its antenna heading now (rad).
  model::UavState remote_state = model::UavState::Zero();  ///< the remote's estimated state.
  model::Maneuver remote_maneuver;                         ///< in force now (estimated, Remark 1).
  /// The learned G_max, G_min, theta_env of the own antenna.
  learning::EnvironmentParameters own_parameters;
  /// The value of pointing this far off the predicted optimum (a probing sweep); 0: the optimum.
  double aim_offset_rad = 0.0;
};

/// V(u) for one step's inputs; cheap to evaluate many times. Valid while its LookAheadValueFunction lives.
class PreparedValue {
 public:
  /// V(u) at the own antenna's rate u (rad/s) on the window's first step.
  double value(double rate_radps) const;
  /// V and dV/du (analytic).
  double value_and_derivative(double rate_radps, double& derivative) const;
  /// The two as a ScalarObjective for a PolicyOptimizer; it refers to this object.
  ScalarObjective objective() const;
  /// The predicted optimal heading gamma of the own antenna at step k (learned shift, no aim offset).
  double optimal_heading_now_rad() const { return optimal_heading_now_rad_; }
  /// The same at step k + 1, where the remote is predicted on its current maneuver (the heading a command
  /// now reaches when the next RSSI is measured); the one at k when N = 0.
  double optimal_heading_next_rad() const { return optimal_heading_next_rad_; }
  /// Terms of the sum: distinct (branch, step) pairs.
  std::size_t terms() const { return terms_.size(); }

 private:
  friend class LookAheadValueFunction;
  struct Term {
    learning::PreparedSample sample;  ///< its own antenna heading is set per evaluation.
    double weight = 0.0;              ///< probability of the branch times alpha^l.
    std::size_t step = 0;             ///< l
  };
  /// theta[k+l] and d theta[k+l] / du for l = 0..N under the window policy, into `heading`, `slope`.
  void own_headings(double rate_radps, std::vector<double>& heading, std::vector<double>& slope) const;
  double evaluate(double rate_radps, double* derivative) const;
  const learning::RssiModel* model_ = nullptr;
  learning::EnvironmentParameters parameters_;
  double antenna_heading_rad_ = 0.0;
  double local_turn_rate_radps_ = 0.0;
  double optimal_heading_now_rad_ = 0.0;
  double optimal_heading_next_rad_ = 0.0;
  double step_s_ = 1.0;
  std::size_t steps_ = 1;  ///< N + 1
  WindowPolicy window_policy_ = WindowPolicy::kHeld;
  double motor_limit_radps_ = 0.0;
  std::vector<double> tracked_heading_rad_;  ///< kTrackOptimum: the base policy's target at k + l
  std::vector<Term> terms_;
};

/// The value function of eq. (25) for the local UAV's antenna, with the remote's new maneuver integrated by a
/// point set built once; prepare() precomputes a step, the PreparedValue evaluates V(u) cheaply.
class LookAheadValueFunction {
 public:
  /// `model`: the learned RSSI model (radio, antenna shapes, remote antenna type); `remote_mobility`: the
  /// remote UAV's maneuver pdfs and switch rate. Builds the new-maneuver point set (once). Validates.
  LookAheadValueFunction(ValueFunctionOptions options, learning::RssiModel model,
                         model::MobilityModel remote_mobility);

  /// Precomputes everything of eq. (25) but the own antenna's rate. Inputs must be finite.
  PreparedValue prepare(const ValueInputs& inputs) const;

  /// The options, validated.
  const ValueFunctionOptions& options() const { return options_; }
  /// The learned RSSI model it predicts with.
  const learning::RssiModel& model() const { return model_; }
  /// The new-maneuver point set (rows: speed, curvature).
  const uq::WeightedPoints& new_maneuver_points() const { return new_maneuvers_; }
  /// The point set's backend name.
  const std::string& point_set_name() const { return point_set_name_; }
  /// P, the probability of a switch per transition of the window.
  double switch_probability() const { return switch_probability_; }

 private:
  ValueFunctionOptions options_;
  learning::RssiModel model_;
  model::MobilityModel remote_mobility_;
  uq::WeightedPoints new_maneuvers_;  // rows: speed, curvature
  std::string point_set_name_;
  double switch_probability_ = 0.0;
};

}  // namespace acda::control
