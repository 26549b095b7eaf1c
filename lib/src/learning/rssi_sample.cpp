#include "acda/learning/rssi_sample.hpp"

#include <cmath>

namespace acda::learning {

bool RssiSample::is_finite() const {
  return own_position_m.allFinite() && remote_position_m.allFinite() &&
         std::isfinite(own_antenna_heading_rad) &&
         (!remote_antenna_heading_rad || std::isfinite(*remote_antenna_heading_rad)) &&
         std::isfinite(rssi_dbm);
}

}  // namespace acda::learning
