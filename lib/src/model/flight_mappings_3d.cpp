#include "acda/model/flight_mappings_3d.hpp"

#include <utility>

#include "acda/require.hpp"
#include "look_ahead_common.hpp"

namespace acda::model {
namespace {

void require_finite_pointing(const std::string& field, const Pointing& axis) {
  require_finite(field + ".azimuth_rad", axis.azimuth_rad);
  require_finite(field + ".elevation_rad", axis.elevation_rad);
}

}  // namespace

Eigen::Vector3d MultiStepPrediction3d::predicted_position(double speed_mps, double curvature_per_m,
                                                          double climb_rate_mps) const {
  const Maneuver maneuver{speed_mps, curvature_per_m};
  UavState3d now = state;
  for (int l = 0; l < steps; ++l)
    now = step_flight_3d(now, maneuver, climb_rate_mps, vertical, step_s, integrator);
  return position_of(now);
}

void LinkLookAhead3d::validate(const std::string& prefix) const {
  validate_look_ahead_common(*this, prefix);
  vertical.validate(prefix + "vertical.");
  require_finite(prefix + "local_climb_rate_mps", local_climb_rate_mps);
  require_finite_pointing(prefix + "local_axis", local_axis);
  require_finite_pointing(prefix + "remote_axis", remote_axis);
  require_finite(prefix + "local_rates.pan_radps", local_rates.pan_radps);
  require_finite(prefix + "local_rates.tilt_radps", local_rates.tilt_radps);
  require_finite(prefix + "remote_rates.pan_radps", remote_rates.pan_radps);
  require_finite(prefix + "remote_rates.tilt_radps", remote_rates.tilt_radps);
}

double discounted_rssi_sum_3d(const LinkLookAhead3d& s, double remote_speed_mps,
                              double remote_curvature_per_m, double remote_climb_rate_mps) {
  const Maneuver remote_maneuver{remote_speed_mps, remote_curvature_per_m};
  const LookAheadWindow& w = s.window;
  UavState3d local = s.local_state, remote = s.remote_state;
  Pointing local_axis = s.local_axis, remote_axis = s.remote_axis;
  const auto term = [&] {
    const LinkEnd3d local_end{position_of(local), local_axis, &s.local_antenna};
    const LinkEnd3d remote_end{position_of(remote), remote_axis, &s.remote_antenna};
    return rssi_dbm(s.link, local_end, remote_end);  // z_R[l] in 3-D
  };
  const auto advance = [&] {
    local_axis = step_pan_tilt(local_axis, s.local_rates, s.local_maneuver.turn_rate_radps(),
                               s.local_antenna.limits, w.step_s);
    remote_axis = step_pan_tilt(remote_axis, s.remote_rates, remote_maneuver.turn_rate_radps(),
                                s.remote_antenna.limits, w.step_s);
    local =
        step_flight_3d(local, s.local_maneuver, s.local_climb_rate_mps, s.vertical, w.step_s, w.integrator);
    remote =
        step_flight_3d(remote, remote_maneuver, remote_climb_rate_mps, s.vertical, w.step_s, w.integrator);
  };
  return discounted_sum(w, term, advance);
}

DiscountedRssi3d::DiscountedRssi3d(LinkLookAhead3d setting) : setting_(std::move(setting)) {
  setting_.validate("look_ahead.");
}

}  // namespace acda::model
