#include "acda/sim/scenario.hpp"

#include <cmath>
#include <limits>

#include "acda/control/learned_controller.hpp"
#include "acda/memory.hpp"
#include "acda/model/angles.hpp"
#include "acda/parameter_ranges.hpp"
#include "acda/require.hpp"
#include "acda/sim/simulator.hpp"

namespace acda::sim {

std::string uav_key(int uav_index) {
  return "uav" + std::to_string(uav_index + 1);
}

void UavConfig::validate(const std::string& prefix) const {
  mobility.validate(prefix + "mobility.");
  if (!maneuver_process)
    throw InvalidArgument(prefix + "mobility.process", "none", "must be a registered maneuver process");
  for (int i = 0; i < 3; ++i)
    require_in(prefix + "initial_state[" + std::to_string(i) + "]", initial_state[i],
               i == model::kStateHeading ? ranges::kHeadingRad : ranges::kPositionM);
  antenna.validate(prefix + "antenna.");
  require_in(prefix + "antenna_initial_heading_rad", antenna_initial_heading_rad, ranges::kHeadingRad);
  require_in(prefix + "antenna_max_rate_radps", antenna_max_rate_radps, ranges::kAntennaRateRadps);
  gps.validate(prefix + "gps.");
}

int Scenario::step_count() const {
  return steps_in(duration_s, step_s);
}

int steps_in(double duration_s, double step_s) {
  const double steps = std::round(duration_s / step_s);  // in double: no wrap before the bound below
  if (!(steps <= static_cast<double>(std::numeric_limits<int>::max())))
    throw InvalidArgument("duration_s", to_text(duration_s),
                          "is " + to_text(steps) + " steps of step_s = " + to_text(step_s) + ": at most " +
                              std::to_string(std::numeric_limits<int>::max()) + " steps");
  return static_cast<int>(steps);
}

void Scenario::validate() const {
  require_in("duration_s", duration_s, ranges::kDurationS);
  require_in("step_s", step_s, ranges::kStepS);
  if (step_s > duration_s)
    throw InvalidArgument("step_s", to_text(step_s), "must not exceed duration_s = " + to_text(duration_s));
  if (step_count() < 1)
    throw InvalidArgument("duration_s", to_text(duration_s), "must hold at least one step of step_s");
  // A realisation keeps every step's record and each learned controller's trace of it.
  require_fits_in_memory(
      "duration_s", duration_s,
      static_cast<double>(sizeof(StepRecord) + kUavCount * sizeof(control::LearnedControlStep)) / step_s,
      "a realisation's step records and traces (" + std::to_string(step_count()) + " steps)");
  link.validate("link.");
  require_in("rssi_noise_std_db", rssi_noise_std_db, ranges::kRssiNoiseStdDb);
  for (int i = 0; i < kUavCount; ++i) {
    const std::string prefix = uav_key(i) + ".";
    uavs[static_cast<std::size_t>(i)].validate(prefix);
    const auto& windows = uavs[static_cast<std::size_t>(i)].gps.denied_windows;
    for (std::size_t w = 0; w < windows.size(); ++w)
      if (!(windows[w].begin_s < duration_s)) {
        std::string text = "[";
        text += to_text(windows[w].begin_s) + ", " + to_text(windows[w].end_s) + "]";
        throw InvalidArgument(
            prefix + "gps.denied_windows[" + std::to_string(w) + "]", text,
            "needs begin_s < duration_s = " + to_text(duration_s) + ": it begins after the flight ends");
      }
    // P = lambda delta is a probability (eq. 21).
    const double rate = uavs[static_cast<std::size_t>(i)].mobility.switch_rate_per_s;
    if (rate * step_s > 1.0)
      throw InvalidArgument(prefix + "mobility.switch_rate_per_s", to_text(rate),
                            "switch_rate_per_s * step_s must be <= 1 (step_s = " + to_text(step_s) + ")");
  }
}

std::array<UavConfig, kUavCount> Scenario::default_uavs() {
  std::array<UavConfig, kUavCount> uavs;
  uavs[0].initial_state = model::UavState(0.0, 0.0, 0.0);
  uavs[0].antenna.environment_shift_rad = 0.3;
  uavs[0].antenna_initial_heading_rad = 0.0;
  uavs[1].initial_state = model::UavState(40.0, 0.0, 0.0);
  uavs[1].antenna.environment_shift_rad = -0.2;
  uavs[1].antenna_initial_heading_rad = model::kPi;
  return uavs;
}

}  // namespace acda::sim
