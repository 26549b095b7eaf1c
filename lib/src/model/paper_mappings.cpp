#include "acda/model/paper_mappings.hpp"

#include <cmath>
#include <utility>

#include "acda/error.hpp"
#include "acda/model/antenna.hpp"
#include "acda/require.hpp"
#include "look_ahead_common.hpp"

namespace acda::model {

UavState predict_after_switch(const UavState& state, double speed_mps, double curvature_per_m, double step_s,
                              MotionIntegrator integrator) {
  return step_smooth_turn(state, Maneuver{speed_mps, curvature_per_m}, step_s, integrator);
}

void OneStepPrediction::operator()(const Eigen::Ref<const Eigen::MatrixXd>& maneuvers,
                                   Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> states) const {
  const double c = std::cos(state[kStateHeading]);
  const double s = std::sin(state[kStateHeading]);
  for (Eigen::Index j = 0; j < maneuvers.cols(); ++j)
    states.col(j) =
        step_smooth_turn(state, c, s, Maneuver{maneuvers(0, j), maneuvers(1, j)}, step_s, integrator);
}

UavState predict_steps(const UavState& state, double speed_mps, double curvature_per_m, double step_s,
                       int steps, MotionIntegrator integrator) {
  UavState current = state;
  for (int l = 0; l < steps; ++l)
    current = predict_after_switch(current, speed_mps, curvature_per_m, step_s, integrator);
  return current;
}

void LookAheadWindow::validate(const std::string& prefix) const {
  if (steps < 0 || steps > 10000)
    throw InvalidArgument(prefix + "steps", std::to_string(steps), "must be in [0, 10000]");
  if (!(discount > 0.0 && discount <= 1.0))
    throw InvalidArgument(prefix + "discount", to_text(discount), "must be in (0, 1]");
  require_positive(prefix + "step_s", step_s);
}

void LinkLookAhead::validate(const std::string& prefix) const {
  validate_look_ahead_common(*this, prefix);
  require_finite(prefix + "local_antenna_heading_rad", local_antenna_heading_rad);
  require_finite(prefix + "local_antenna_rate_radps", local_antenna_rate_radps);
  require_finite(prefix + "remote_antenna_heading_rad", remote_antenna_heading_rad);
  require_finite(prefix + "remote_antenna_rate_radps", remote_antenna_rate_radps);
}

double discounted_rssi_sum(const LinkLookAhead& s, double remote_speed_mps, double remote_curvature_per_m) {
  const Maneuver remote_maneuver{remote_speed_mps, remote_curvature_per_m};
  const LookAheadWindow& w = s.window;
  UavState local = s.local_state, remote = s.remote_state;
  double local_heading = s.local_antenna_heading_rad, remote_heading = s.remote_antenna_heading_rad;
  const auto term = [&] {
    const LinkEnd local_end{local.head<2>(), local_heading, &s.local_antenna};
    const LinkEnd remote_end{remote.head<2>(), remote_heading, &s.remote_antenna};
    return rssi_dbm(s.link, local_end, remote_end);  // z_R[l]
  };
  const auto advance = [&] {
    local_heading = step_antenna_heading(local_heading, s.local_antenna_rate_radps,
                                         s.local_maneuver.turn_rate_radps(), w.step_s);
    remote_heading = step_antenna_heading(remote_heading, s.remote_antenna_rate_radps,
                                          remote_maneuver.turn_rate_radps(), w.step_s);
    local = step_smooth_turn(local, s.local_maneuver, w.step_s, w.integrator);
    remote = step_smooth_turn(remote, remote_maneuver, w.step_s, w.integrator);
  };
  return discounted_sum(w, term, advance);
}

DiscountedRssi::DiscountedRssi(LinkLookAhead setting) : setting_(std::move(setting)) {
  setting_.validate("look_ahead.");
}

}  // namespace acda::model
