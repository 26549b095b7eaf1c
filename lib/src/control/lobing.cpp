#include "acda/control/lobing.hpp"

#include "acda/error.hpp"
#include "acda/model/angles.hpp"
#include "acda/require.hpp"

namespace acda::control {

void SequentialLobing::validate(const std::string& prefix) const {
  if (!(amplitude_rad >= 0.0 && amplitude_rad < 0.5 * model::kPi))
    throw InvalidArgument(prefix + "amplitude_rad", to_text(amplitude_rad), "must be in [0, pi/2)");
}

double SequentialLobing::offset_rad(long index) const {
  const long phase = code == LobeCode::kAlternate ? index % 2 : (index % 4) / 2;
  return phase == 0 ? amplitude_rad : -amplitude_rad;
}

}  // namespace acda::control
