#include "acda/control/excitation.hpp"

#include <cmath>

#include "acda/model/angles.hpp"

namespace acda::control {

void Excitation::reset() {
  opening_commands_ = 0;
  sequential_lobes_ = 0;
}

double Excitation::probe_offset_rad(bool learning, double time_s, double step_s) const {
  if (!learning || !(options_.probe_amplitude_rad > 0.0))
    return 0.0;
  return options_.probe_amplitude_rad *
         std::sin(2.0 * model::kPi * (time_s + step_s) / options_.probe_period_s);
}

std::optional<Lobe> Excitation::lobe(bool opening, bool gps_denied_control,
                                     const std::function<double()>& bearing_std_rad) {
  if (opening && opening_commands_ < options_.opening_lobe_steps &&
      options_.opening_lobe_amplitude_rad > 0.0) {
    // The opening lobes in the lobing's code, at their own amplitude and never shrunk.
    const SequentialLobing opening_lobes{options_.opening_lobe_amplitude_rad, 0.0, options_.lobing.code};
    return Lobe{LobeKind::kOpening, opening_lobes.offset_rad(opening_commands_, 0.0)};
  }
  if (gps_denied_control && options_.lobing.amplitude_rad > 0.0)
    return Lobe{LobeKind::kSequential, options_.lobing.offset_rad(sequential_lobes_++, bearing_std_rad())};
  return std::nullopt;
}

void Excitation::commanded(LobeKind kind) {
  if (kind == LobeKind::kOpening)
    ++opening_commands_;
}

}  // namespace acda::control
