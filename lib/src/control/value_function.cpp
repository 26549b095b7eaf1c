#include "acda/control/value_function.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "acda/estimation/maneuver_uncertainty.hpp"
#include "acda/model/link.hpp"
#include "acda/require.hpp"

namespace acda::control {

const char* to_string(WindowPolicy policy) {
  return choice_text(policy).data();
}

void ValueFunctionOptions::validate(const std::string& prefix,
                                    const model::MobilityModel& remote_mobility) const {
  window.validate(prefix + "window.");
  require_positive(prefix + "motor_limit_radps", motor_limit_radps);
  remote_mobility.validate(prefix + "remote_mobility.");
  const double p = remote_mobility.switch_probability(window.step_s, switch_probability);
  if (!(p >= 0.0 && p <= 1.0))
    throw InvalidArgument(prefix + "remote_mobility.switch_rate_per_s",
                          to_text(remote_mobility.switch_rate_per_s),
                          "switch_rate_per_s * window.step_s must be in [0, 1] (eq. 21)");
}

LookAheadValueFunction::LookAheadValueFunction(ValueFunctionOptions options, learning::RssiModel model,
                                               model::MobilityModel remote_mobility)
    : options_(std::move(options)), model_(std::move(model)), remote_mobility_(remote_mobility) {
  options_.validate("value_function.", remote_mobility_);
  model_.validate("value_function.model.");
  const auto backend = estimation::maneuver_backend_or_default(options_.backend);
  new_maneuvers_ = backend->generate(remote_mobility_.maneuver_distribution());
  point_set_name_ = backend->name();
  switch_probability_ =
      remote_mobility_.switch_probability(options_.window.step_s, options_.switch_probability);
}

PreparedValue LookAheadValueFunction::prepare(const ValueInputs& in) const {
  const model::LookAheadWindow& w = options_.window;
  const int n = w.steps;
  PreparedValue value;
  value.model_ = &model_;
  value.parameters_ = in.own_parameters;
  value.antenna_heading_rad_ = in.local_antenna_heading_rad;
  value.local_turn_rate_radps_ = in.local_maneuver.turn_rate_radps();
  value.step_s_ = w.step_s;
  value.window_policy_ = options_.window_policy;
  value.motor_limit_radps_ = options_.motor_limit_radps;

  std::vector<model::UavState> local(static_cast<std::size_t>(n) + 1), remote(local.size());
  local[0] = in.local_state;
  remote[0] = in.remote_state;
  for (std::size_t l = 1; l < local.size(); ++l) {
    local[l] = model::step_smooth_turn(local[l - 1], in.local_maneuver, w.step_s, w.integrator);
    remote[l] = model::step_smooth_turn(remote[l - 1], in.remote_maneuver, w.step_s, w.integrator);
  }
  std::vector<double> discount(local.size(), 1.0);
  for (std::size_t l = 1; l < local.size(); ++l)
    discount[l] = discount[l - 1] * w.discount;

  const auto add_term = [&](std::size_t l, const model::UavState& remote_state, double weight) {
    learning::RssiSample sample;  // remote heading empty: the remote antenna is at its optimum (u_2^*)
    sample.own_position_m = local[l].head<2>();
    sample.remote_position_m = remote_state.head<2>();
    PreparedValue::Term term{model_.prepare(sample), weight * discount[l], l};
    term.sample.line_of_sight_rad -= in.aim_offset_rad;
    value.terms_.push_back(term);
  };
  const double p = switch_probability_;
  // Branches whose remote has not switched by step l share the no-switch position there: one term of
  // weight (1 - P)^l.
  for (std::size_t l = 0; l < local.size(); ++l)
    add_term(l, remote[l], std::pow(1.0 - p, static_cast<double>(l)));
  // A first switch at transition s (probability (1 - P)^s P), new maneuver j of the point set.
  for (int s = 0; s < n && p > 0.0; ++s) {
    const double branch = std::pow(1.0 - p, s) * p;
    for (Eigen::Index j = 0; j < new_maneuvers_.size(); ++j) {
      const model::Maneuver maneuver{new_maneuvers_.points(0, j), new_maneuvers_.points(1, j)};
      model::UavState state = remote[static_cast<std::size_t>(s)];
      for (int l = s + 1; l <= n; ++l) {
        state = model::step_smooth_turn(state, maneuver, w.step_s, w.integrator);
        add_term(static_cast<std::size_t>(l), state, branch * new_maneuvers_.weights[j]);
      }
    }
  }
  value.optimal_heading_now_rad_ = model::optimal_antenna_heading(
      in.local_state.head<2>(), in.remote_state.head<2>(), in.own_parameters.environment_shift_rad);
  const std::size_t next = local.size() > 1 ? 1 : 0;
  value.optimal_heading_next_rad_ = model::optimal_antenna_heading(
      local[next].head<2>(), remote[next].head<2>(), in.own_parameters.environment_shift_rad);
  if (options_.window_policy == WindowPolicy::kTrackOptimum)
    for (std::size_t l = 0; l < local.size(); ++l)
      value.tracked_heading_rad_.push_back(
          model::optimal_antenna_heading(local[l].head<2>(), remote[l].head<2>(),
                                         in.own_parameters.environment_shift_rad) +
          in.aim_offset_rad);
  value.steps_ = local.size();
  return value;
}

void PreparedValue::own_headings(double rate_radps, std::vector<double>& heading,
                                 std::vector<double>& slope) const {
  // eq. (8): theta[k+1] = theta[k] + delta (u + omega_1)
  const double turn = step_s_ * local_turn_rate_radps_;
  heading.assign(steps_, antenna_heading_rad_);
  slope.assign(steps_, 0.0);
  for (std::size_t l = 1; l < steps_; ++l) {
    if (l == 1 || window_policy_ == WindowPolicy::kHeld) {
      heading[l] = heading[l - 1] + step_s_ * rate_radps + turn;
      slope[l] = slope[l - 1] + step_s_;
      continue;
    }
    // The base policy: as far towards the target as the motor allows in one step. Saturated, the heading
    // keeps the first step's offset (slope carried); on the target, it no longer depends on u.
    const double wanted = model::wrap_angle(tracked_heading_rad_[l] - heading[l - 1]);
    const double reach = step_s_ * motor_limit_radps_;
    const double move = std::clamp(wanted, turn - reach, turn + reach);
    heading[l] = heading[l - 1] + move;
    slope[l] = move == wanted ? 0.0 : slope[l - 1];
  }
}

double PreparedValue::evaluate(double rate_radps, double* derivative) const {
  // Reused from evaluation to evaluation (an optimiser calls this many times), one pair per thread: several
  // optimisers may evaluate one PreparedValue at once (acda compare-solvers).
  thread_local std::vector<double> heading, heading_slope;
  own_headings(rate_radps, heading, heading_slope);
  double sum = 0.0, slope = 0.0;
  Eigen::RowVector3d jacobian;
  for (const Term& term : terms_) {
    learning::PreparedSample sample = term.sample;
    sample.own_antenna_heading_rad = heading[term.step];
    sum += term.weight * model_->predict_rssi_dbm(parameters_, sample, derivative ? &jacobian : nullptr);
    // dz/dtheta = -dz/d(offset) = -dz/d(theta_env); dtheta/du: l delta held, own_headings() tracked.
    if (derivative)
      slope -= term.weight * jacobian[2] * heading_slope[term.step];
  }
  if (derivative)
    *derivative = slope;
  return sum;
}

double PreparedValue::value(double rate_radps) const {
  return evaluate(rate_radps, nullptr);
}

double PreparedValue::value_and_derivative(double rate_radps, double& derivative) const {
  return evaluate(rate_radps, &derivative);
}

ScalarObjective PreparedValue::objective() const {
  return {[this](double u) { return value(u); },
          [this](double u, double& derivative) { return value_and_derivative(u, derivative); }};
}

}  // namespace acda::control
