#include "acda/control/gps_alignment_controller.hpp"

#include <cmath>

#include "acda/model/link.hpp"

namespace acda::control {

double GpsAlignmentController::command(const ControllerInput& input) {
  if (input.own_gps_m && input.remote_gps_m && input.own_gps_m->allFinite() &&
      input.remote_gps_m->allFinite())
    target_heading_rad_ = model::optimal_antenna_heading(*input.own_gps_m, *input.remote_gps_m, 0.0);
  if (!target_heading_rad_ || !std::isfinite(input.antenna_heading_rad))
    return hold_world_heading_rate(input);
  const double rate = rate_towards(*target_heading_rad_, input.antenna_heading_rad,
                                   input.own_maneuver.turn_rate_radps(), input.step_s);
  return std::isfinite(rate) ? rate : 0.0;
}

}  // namespace acda::control
