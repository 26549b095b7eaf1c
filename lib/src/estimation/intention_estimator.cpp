#include "acda/estimation/intention_estimator.hpp"

#include <cmath>

#include "acda/model/angles.hpp"
#include "acda/require.hpp"

namespace acda::estimation {

void IntentionOptions::validate() const {
  if (smoothing_window < 1)
    throw InvalidArgument("intention.smoothing_window", std::to_string(smoothing_window), "must be >= 1");
  require_positive("intention.turn_rate_threshold_radps", turn_rate_threshold_radps);
  require_non_negative("intention.min_speed_mps", min_speed_mps);
  require_positive("intention.max_speed_mps", max_speed_mps);
}

model::MobilityModel IntentionEstimate::to_mobility_model() const {
  if (speed_samples < 2 || curvature_samples < 2 || completed_maneuvers < 1)
    throw InvalidArgument("intention estimate",
                          std::to_string(speed_samples) + " speed, " + std::to_string(curvature_samples) +
                              " curvature samples, " + std::to_string(completed_maneuvers) + " maneuvers",
                          "needs >= 2 speed and curvature samples and >= 1 completed maneuver");
  model::MobilityModel mobility;
  mobility.speed_min_mps = speed_min_mps;
  mobility.speed_max_mps = speed_max_mps;
  mobility.curvature_mean_per_m = curvature_mean_per_m;
  mobility.curvature_std_per_m = std::sqrt(curvature_variance);
  mobility.switch_rate_per_s = switch_rate_per_s;
  return mobility;
}

IntentionEstimator::IntentionEstimator(double step_s, IntentionOptions options)
    : step_s_((require_positive("step_s", step_s), step_s)),
      options_((options.validate(), options)),
      jump_check_({.max_speed_mps = options_.max_speed_mps, .step_s = step_s_}, "intention.") {}

std::optional<Eigen::Vector2d> IntentionEstimator::push_position(const Eigen::Vector2d& position_m) {
  position_window_.push_back(position_m);
  if (static_cast<int>(position_window_.size()) > options_.smoothing_window)
    position_window_.pop_front();
  // A window not yet full would mix a shorter average with the full ones that follow: its displacement
  // would read as a slower speed.
  if (static_cast<int>(position_window_.size()) < options_.smoothing_window)
    return std::nullopt;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : position_window_)
    sum += p;
  return sum / static_cast<double>(position_window_.size());
}

bool IntentionEstimator::refused(const Eigen::Vector2d& position_m, bool finite) {
  if (!finite) {
    ++rejected_;
    jump_check_.skip();
  } else if (jump_check_.accept(position_m)) {
    return false;
  }
  drop_step();
  return true;
}

void IntentionEstimator::add_state(const model::UavState& state) {
  if (refused(state.head<2>(), state.allFinite()))
    return;
  const std::optional<Eigen::Vector2d> position = push_position(state.head<2>());
  heading_window_.push_back(state[model::kStateHeading]);
  if (static_cast<int>(heading_window_.size()) > options_.smoothing_window)
    heading_window_.pop_front();
  if (!position) {
    ++steps_seen_;
    return;
  }
  std::vector<double> headings(heading_window_.begin(), heading_window_.end());
  const auto count = static_cast<Eigen::Index>(headings.size());
  add_smoothed(*position, model::circular_mean(Eigen::Map<const Eigen::VectorXd>(headings.data(), count),
                                               Eigen::VectorXd::Ones(count)));
}

void IntentionEstimator::add_position(const Eigen::Vector2d& position_m) {
  if (refused(position_m, position_m.allFinite()))
    return;
  const std::optional<Eigen::Vector2d> position = push_position(position_m);
  if (!position) {
    ++steps_seen_;
    return;
  }
  add_smoothed(*position, std::nullopt);
}

void IntentionEstimator::add_missing() {
  ++missing_;
  jump_check_.skip();
  drop_step();
}

void IntentionEstimator::drop_step() {
  ++steps_seen_;
  position_window_.clear();
  heading_window_.clear();
  previous_position_.reset();
  previous_heading_rad_.reset();
  previous_speed_mps_.reset();
  current_turn_rate_ = RunningMoments{};
  current_start_step_.reset();
  current_started_by_switch_ = false;
}

void IntentionEstimator::add_smoothed(const Eigen::Vector2d& position_m, std::optional<double> heading_rad) {
  const int step = steps_seen_++;
  if (!previous_position_) {
    previous_position_ = position_m;
    previous_heading_rad_ = heading_rad;
    return;
  }
  // Section IV-A1: v = |p[k] - p[k-1]| / delta is the speed of step k-1 -> k (eq. 4).
  const Eigen::Vector2d displacement = position_m - *previous_position_;
  const double speed = displacement.norm() / step_s_;
  speed_.add(speed);
  previous_position_ = position_m;
  if (heading_rad) {
    // omega = wrap(phi[k] - phi[k-1]) / delta (Remark 1 with the heading phi, not theta; wrapped).
    add_motion(speed, model::angle_difference(*heading_rad, *previous_heading_rad_) / step_s_, step - 1);
    previous_heading_rad_ = heading_rad;
    return;
  }
  // Positions only: the displacement's direction is the heading of step k-1, so the turn rate of step
  // k-2 -> k-1 pairs with the previous displacement's speed.
  const double heading = std::atan2(displacement.y(), displacement.x());
  if (previous_heading_rad_ && previous_speed_mps_) {
    add_motion(*previous_speed_mps_, model::angle_difference(heading, *previous_heading_rad_) / step_s_,
               step - 2);
  }
  previous_heading_rad_ = heading;
  previous_speed_mps_ = speed;
}

void IntentionEstimator::add_motion(double speed_mps, double turn_rate_radps, int step) {
  if (speed_mps >= options_.min_speed_mps && speed_mps > 0.0)
    curvature_.add(turn_rate_radps / speed_mps);
  // Section IV-A2: scan the turn rate until it departs from the current maneuver's by more than the
  // threshold.
  if (!current_start_step_) {
    current_start_step_ = step;
    current_turn_rate_.add(turn_rate_radps);
    return;
  }
  if (std::abs(turn_rate_radps - current_turn_rate_.mean()) <= options_.turn_rate_threshold_radps) {
    current_turn_rate_.add(turn_rate_radps);
    return;
  }
  if (current_started_by_switch_) {
    ++completed_maneuvers_;
    completed_duration_s_ += (step - *current_start_step_) * step_s_;
  }
  switch_steps_.push_back(step);
  current_turn_rate_ = RunningMoments{};
  current_turn_rate_.add(turn_rate_radps);
  current_start_step_ = step;
  current_started_by_switch_ = true;
}

IntentionEstimate IntentionEstimator::estimate() const {
  IntentionEstimate e;
  e.speed_mean_mps = speed_.mean();
  e.speed_variance = speed_.variance();
  const double spread = std::sqrt(3.0 * e.speed_variance);  // U[a, b] has variance (b - a)^2 / 12
  e.speed_min_mps = e.speed_mean_mps - spread;
  e.speed_max_mps = e.speed_mean_mps + spread;
  e.curvature_mean_per_m = curvature_.mean();
  e.curvature_variance = curvature_.variance();
  e.speed_samples = speed_.count();
  e.curvature_samples = curvature_.count();
  e.completed_maneuvers = completed_maneuvers_;
  e.rejected_samples = rejected_;
  e.missing_steps = missing_;
  e.implausible_samples = jump_check_.refused();
  if (completed_maneuvers_ > 0 && completed_duration_s_ > 0.0) {
    e.switch_rate_per_s = static_cast<double>(completed_maneuvers_) / completed_duration_s_;  // eq. (34)
    e.mean_duration_s = 1.0 / e.switch_rate_per_s;
    const double switch_per_step = step_s_ / e.mean_duration_s;
    if (switch_per_step < 1.0)
      e.grid_corrected_switch_rate_per_s = -std::log1p(-switch_per_step) / step_s_;
  }
  return e;
}

}  // namespace acda::estimation
