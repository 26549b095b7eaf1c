#include "acda/control/antenna_controller.hpp"

#include "acda/model/angles.hpp"

namespace acda::control {

double OracleController::command(const ControllerInput& input) {
  const model::UavState own_next =
      model::step_smooth_turn(input.own_true_state, input.own_maneuver, input.step_s);
  const model::UavState remote_next =
      model::step_smooth_turn(input.remote_true_state, input.remote_true_maneuver, input.step_s);
  const double gamma_next =
      model::optimal_antenna_heading(own_next.head<2>(), remote_next.head<2>(), environment_shift_rad_);
  // eq. (8) solved for omega': theta[k+1] = gamma[k+1].
  return model::angle_difference(gamma_next, input.antenna_heading_rad) / input.step_s -
         input.own_maneuver.turn_rate_radps();
}

}  // namespace acda::control
