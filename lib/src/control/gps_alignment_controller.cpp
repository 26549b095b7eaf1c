#include "acda/control/gps_alignment_controller.hpp"

#include <cmath>

#include "acda/model/link.hpp"

namespace acda::control {

double GpsAlignmentController::command(const ControllerInput& input) {
  if (input.own_gps_m && input.remote_gps_m && input.own_gps_m->allFinite() &&
      input.remote_gps_m->allFinite())
    target_heading_rad_ = model::optimal_antenna_heading(*input.own_gps_m, *input.remote_gps_m, 0.0);
  const double turn_rate = input.own_maneuver.turn_rate_radps();
  if (!target_heading_rad_ || !std::isfinite(input.antenna_heading_rad))
    return std::isfinite(turn_rate) ? -turn_rate : 0.0;  // keep the world heading
  const double rate = rate_towards(*target_heading_rad_, input.antenna_heading_rad, turn_rate, input.step_s);
  return std::isfinite(rate) ? rate : 0.0;
}

}  // namespace acda::control
