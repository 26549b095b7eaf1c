#pragma once
// Online estimation of the remote UAV's uncertain intentions (paper Section IV, eqs. 28-34): from
// consecutive estimated states (or positions alone) it derives speed, turn rate and curvature at each step,
// detects maneuver switches, and keeps the statistics of the pdfs of eqs. (1)-(3).
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "acda/estimation/position_jump_check.hpp"
#include "acda/estimation/running_moments.hpp"
#include "acda/model/mobility.hpp"

namespace acda::estimation {

/// The options of IntentionEstimator.
struct IntentionOptions {
  /// Length of the causal moving average applied to the incoming positions and headings (1: none). The
  /// paper smooths GPS by a moving average (Section V) but gives no length.
  int smoothing_window = 1;
  /// omega^thrd of Section IV-A2 (rad/s): a switch is declared when the turn rate departs from the mean turn
  /// rate of the current maneuver by more than this. Smaller: more switches detected, shorter durations.
  double turn_rate_threshold_radps = 0.05;
  /// Steps slower than this give no curvature sample (kappa = omega / v is meaningless near v = 0).
  double min_speed_mps = 0.5;
  /// A position farther from the last accepted one than this speed allows over the steps since (> 0; it
  /// includes the margin for noise) is a GPS jump, not a flight: it is dropped as a gap of one step and
  /// counted, so that it neither enters the speed statistics nor splits maneuvers (position_jump_check.hpp:
  /// after 5 in a row the next position is accepted whatever its distance). 100 m/s: far above the study's
  /// UAVs (10-15 m/s) and 1 m GPS, far below a jump of kilometres.
  double max_speed_mps = 100.0;
  /// Throws acda::InvalidArgument naming the field.
  void validate() const;
};

/// The estimated pdf parameters (Table III), with the sample counts they rest on.
struct IntentionEstimate {
  double speed_mean_mps = 0.0;        ///< mu_v, eq. (28)
  double speed_variance = 0.0;        ///< sigma_v^2, eq. (29)
  double speed_min_mps = 0.0;         ///< mu_v - sqrt(3) sigma_v, eq. (30) corrected
  double speed_max_mps = 0.0;         ///< mu_v + sqrt(3) sigma_v, eq. (31) corrected
  double curvature_mean_per_m = 0.0;  ///< mu of 1/r, eq. (32)
  double curvature_variance = 0.0;    ///< sigma^2 of 1/r, eq. (33)
  /// eq. (34): lambda = j / sum(tau) over the j completed maneuvers, tau measured on the sampling grid.
  double switch_rate_per_s = 0.0;
  double mean_duration_s = 0.0;  ///< 1 / switch_rate_per_s (what Table III's "2" is)
  /// The rate of continuous-time Exp(lambda) durations whose on-grid gaps have this mean: a gap of g steps
  /// means a switch per step with probability 1/g = 1 - exp(-lambda delta). eq. (34) ignores that several
  /// switches can fall in one step; this corrects it. Empty when undefined (mean gap of one step or less).
  std::optional<double> grid_corrected_switch_rate_per_s;
  std::int64_t speed_samples = 0;      ///< speed values in mu_v and sigma_v.
  std::int64_t curvature_samples = 0;  ///< curvature values in its mean and variance.
  /// Maneuvers whose start and end were both observed (the j of eq. 34).
  std::int64_t completed_maneuvers = 0;
  std::int64_t rejected_samples = 0;     ///< non-finite inputs, each dropped as a gap of one step
  std::int64_t missing_steps = 0;        ///< steps with nothing to add (add_missing)
  std::int64_t implausible_samples = 0;  ///< positions beyond max_speed_mps, each dropped as a gap

  /// The pdfs as a MobilityModel (speed bounds, curvature mean and std, switch rate). Throws
  /// acda::InvalidArgument when too little has been seen (fewer than two speed or curvature samples, or no
  /// completed maneuver).
  model::MobilityModel to_mobility_model() const;
};

/// Online estimation of the remote UAV's maneuver pdfs (Section IV, eqs. 28-34) from consecutive estimated
/// states or positions at a fixed step.
class IntentionEstimator {
 public:
  /// `step_s` > 0; validates `options` (throws acda::InvalidArgument naming the field).
  IntentionEstimator(double step_s, IntentionOptions options = {});

  /// Adds the estimated state at the next step (heading as estimated).
  void add_state(const model::UavState& state);
  /// Adds an estimated position at the next step; the heading is that of the displacement since the
  /// previous (smoothed) position (Table III's GPS-only case).
  void add_position(const Eigen::Vector2d& position_m);

  /// A step with no measurement (GPS denied, a gap): no displacement spans it, and the maneuver in force
  /// is dropped unfinished (its end is not observed), as is the next one's start.
  void add_missing();

  /// The last smoothed (moving-average) position, once the window has filled since the start or the last
  /// gap.
  const std::optional<Eigen::Vector2d>& smoothed_position() const { return previous_position_; }

  /// The pdf parameters from what has been added so far.
  IntentionEstimate estimate() const;
  /// Steps k at which a switch was detected (the turn rate of step k -> k+1 differs).
  const std::vector<int>& detected_switch_steps() const { return switch_steps_; }

 private:
  /// Adds a position to the moving-average window and returns the window's mean once it is full.
  std::optional<Eigen::Vector2d> push_position(const Eigen::Vector2d& position_m);
  /// Whether the input at this step is refused (non-finite, or a jump beyond max_speed_mps), counted; a
  /// refused step is dropped.
  bool refused(const Eigen::Vector2d& position_m, bool finite);
  /// A step that adds nothing: the smoothing window, the last position and the current maneuver are reset.
  void drop_step();
  void add_smoothed(const Eigen::Vector2d& position_m, std::optional<double> heading_rad);
  void add_motion(double speed_mps, double turn_rate_radps, int step);

  double step_s_;
  IntentionOptions options_;
  int steps_seen_ = 0;
  std::int64_t rejected_ = 0;
  std::int64_t missing_ = 0;
  PositionJumpCheck jump_check_;  ///< on the raw inputs
  std::deque<Eigen::Vector2d> position_window_;
  std::deque<double> heading_window_;
  std::optional<Eigen::Vector2d> previous_position_;
  std::optional<double> previous_heading_rad_;
  std::optional<double> previous_speed_mps_;  // positions only: the speed of the previous displacement
  RunningMoments speed_;
  RunningMoments curvature_;
  // Switch detection: the turn rates of the current maneuver and the start of that maneuver.
  RunningMoments current_turn_rate_;
  std::optional<int> current_start_step_;
  bool current_started_by_switch_ = false;  // the first maneuver's start is not observed: never counted
  std::int64_t completed_maneuvers_ = 0;
  double completed_duration_s_ = 0.0;
  std::vector<int> switch_steps_;
};

}  // namespace acda::estimation
