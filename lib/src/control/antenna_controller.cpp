#include "acda/control/antenna_controller.hpp"

#include <cmath>
#include <limits>

#include "acda/model/angles.hpp"

namespace acda::control {

double AntennaController::antenna_aim_rad(double) const {
  return std::numeric_limits<double>::quiet_NaN();
}

double rate_towards(double target_heading_rad, double heading_rad, double uav_turn_rate_radps,
                    double step_s) {
  return model::angle_difference(target_heading_rad, heading_rad) / step_s - uav_turn_rate_radps;
}

double hold_world_heading_rate(const ControllerInput& input) {
  const double turn_rate = input.own_maneuver.turn_rate_radps();
  return std::isfinite(turn_rate) ? -turn_rate : 0.0;
}

double TruthfulController::command(const ControllerInput& input) {
  return hold_world_heading_rate(input);
}

double OracleController::command_with_truth(const ControllerInput& input, const TruthView& truth) {
  const model::UavState own_next = model::step_smooth_turn(truth.own_state, input.own_maneuver, input.step_s);
  const model::UavState remote_next =
      model::step_smooth_turn(truth.remote_state, truth.remote_maneuver, input.step_s);
  const double gamma_next =
      model::optimal_antenna_heading(own_next.head<2>(), remote_next.head<2>(), environment_shift_rad_);
  const double rate =
      rate_towards(gamma_next, input.antenna_heading_rad, input.own_maneuver.turn_rate_radps(), input.step_s);
  if (std::isfinite(rate))
    return rate;
  ++non_finite_inputs_;
  return hold_world_heading_rate(input);
}

}  // namespace acda::control
