#pragma once
// What the 2-D and the 3-D look-aheads (paper_mappings.hpp, flight_mappings_3d.hpp) share: the checks of the
// radio, the window, both antennas, both states and the local maneuver; the discounted sum of eq. (26).
#include <string>

#include "acda/error.hpp"
#include "acda/model/link.hpp"
#include "acda/model/mobility.hpp"
#include "acda/model/paper_mappings.hpp"
#include "acda/require.hpp"

namespace acda::model {

/// Throws acda::InvalidArgument naming `prefix` + the field.
template <class Setting>
void validate_look_ahead_common(const Setting& s, const std::string& prefix) {
  s.link.validate(prefix + "link.");
  s.window.validate(prefix + "window.");
  s.local_antenna.validate(prefix + "local_antenna.");
  s.remote_antenna.validate(prefix + "remote_antenna.");
  if (!s.local_state.allFinite())
    throw InvalidArgument(prefix + "local_state", "non-finite", "must be finite");
  if (!s.remote_state.allFinite())
    throw InvalidArgument(prefix + "remote_state", "non-finite", "must be finite");
  require_finite(prefix + "local_maneuver.speed_mps", s.local_maneuver.speed_mps);
  require_finite(prefix + "local_maneuver.curvature_per_m", s.local_maneuver.curvature_per_m);
}

/// eq. (26)'s sum_{l=0..N} alpha^l z[l] over `window`: term() is z[l] at the current step, and advance()
/// takes both UAVs and antennas on to the next, between consecutive terms (N times).
template <class Term, class Advance>
double discounted_sum(const LookAheadWindow& window, Term&& term, Advance&& advance) {
  double sum = 0.0, weight = 1.0;
  for (int l = 0; l <= window.steps; ++l) {
    sum += weight * term();
    weight *= window.discount;
    if (l == window.steps)
      break;
    advance();
  }
  return sum;
}

}  // namespace acda::model
