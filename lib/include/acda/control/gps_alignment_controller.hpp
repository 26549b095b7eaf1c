#pragma once
// The paper's comparison, [11]: "each directional antenna points towards the GPS location of the other UAV";
// no RSSI, no value function, no environment shift theta_env, no prediction. At each step with both GPS
// fixes (its own and the remote's, received over the link) the target is their bearing; the command brings
// the antenna onto it at the next step (eq. 8 with the UAV's own, known turn rate). Without a fix it keeps
// the last target (and holds its world heading before the first one).
#include <optional>
#include <string>

#include "acda/control/antenna_controller.hpp"

namespace acda::control {

/// The paper's comparison [11]: the antenna points towards the other UAV's GPS position (no RSSI, no
/// theta_env, no prediction); without both fixes it keeps the last target.
class GpsAlignmentController final : public AntennaController {
 public:
  std::string name() const override { return "gps-alignment"; }
  void reset() override { target_heading_rad_.reset(); }
  double command(const ControllerInput& input) override;

 private:
  std::optional<double> target_heading_rad_;
};

}  // namespace acda::control
