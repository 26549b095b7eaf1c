#include "acda/estimation/measurement_models.hpp"

#include "acda/require.hpp"

namespace acda::estimation {

void RssiModel::validate(const std::string& prefix) const {
  link.validate(prefix + "link.");
  local_antenna.validate(prefix + "local_antenna.");
  remote_antenna.validate(prefix + "remote_antenna.");
  require_positive(prefix + "noise_std_db", noise_std_db);
  screen.validate(prefix + "screen.");
}

RssiModel keeping_screen(const RssiModel& replacement, const RssiModel& current) {
  replacement.validate("rssi.");
  RssiModel kept = replacement;
  kept.screen = current.screen;
  return kept;
}

double predicted_rssi_dbm(const RssiModel& rssi, const LinkGeometry& geometry,
                          const Eigen::Vector2d& remote_position_m) {
  const model::LinkEnd local{geometry.local_position_m, geometry.local_antenna_heading_rad,
                             &rssi.local_antenna};
  const model::LinkEnd remote{remote_position_m, geometry.remote_antenna_heading_rad, &rssi.remote_antenna};
  return model::rssi_dbm(rssi.link, local, remote);  // eqs. (10)-(13)
}

}  // namespace acda::estimation
