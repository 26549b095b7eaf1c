#include "acda/control/remote_search.hpp"

#include <algorithm>
#include <cmath>

#include "acda/error.hpp"
#include "acda/model/angles.hpp"
#include "acda/parameter_ranges.hpp"
#include "acda/require.hpp"

namespace acda::control {

void RemoteSearchOptions::validate(const std::string& prefix) const {
  require_in(prefix + "spread_sigmas", spread_sigmas, ranges::kSigmas);
  require_in(prefix + "floor_m", floor_m, ranges::kSearchFloorM);
  if (scan_steps < 2)
    throw InvalidArgument(prefix + "scan_steps", std::to_string(scan_steps), "must be >= 2");
  if (slot != 0 && slot != 1)
    throw InvalidArgument(prefix + "slot", std::to_string(slot), "must be 0 or 1");
  if (cooldown_steps < 0)
    throw InvalidArgument(prefix + "cooldown_steps", std::to_string(cooldown_steps), "must be >= 0");
}

RemoteSearch::RemoteSearch(RemoteSearchOptions options) : options_((options.validate(""), options)) {}

void RemoteSearch::reset() {
  previous_estimate_m_.reset();
  previous_spread_m_ = 0.0;
  lost_ = false;
  scan_index_ = -1;
  cooldown_ = 0;
}

void RemoteSearch::moved_estimate(const Eigen::Vector2d& remote_estimate_m, double position_spread_m) {
  previous_estimate_m_ = remote_estimate_m;
  previous_spread_m_ = position_spread_m;
}

SearchCommand RemoteSearch::step(long step, const Eigen::Vector2d& remote_estimate_m,
                                 double position_spread_m, double max_remote_speed_mps, double step_s,
                                 double antenna_heading_rad, double rssi_dbm) {
  if (!options_.enabled())
    return {};
  if (cooldown_ > 0)
    --cooldown_;
  const bool finite = remote_estimate_m.allFinite() && std::isfinite(position_spread_m);
  if (!lost_ && cooldown_ == 0 && finite && previous_estimate_m_) {
    const double reach = max_remote_speed_mps * step_s +
                         std::max(options_.floor_m, options_.spread_sigmas * previous_spread_m_);
    lost_ = (remote_estimate_m - *previous_estimate_m_).norm() > reach;
  }
  if (finite)
    moved_estimate(remote_estimate_m, position_spread_m);
  if (!lost_)
    return {};
  SearchCommand command;
  if (scan_index_ < 0) {
    const long period = 2L * options_.scan_steps;
    const long phase = ((step % period) + period) % period;
    if (phase != static_cast<long>(options_.slot) * options_.scan_steps) {
      command.kind = SearchCommand::Kind::kHold;
      return command;
    }
    scan_index_ = 0;
    ++scans_;
    strongest_rssi_dbm_ = -INFINITY;
    strongest_heading_rad_ = antenna_heading_rad;
  }
  if (std::isfinite(rssi_dbm) && rssi_dbm > strongest_rssi_dbm_) {
    strongest_rssi_dbm_ = rssi_dbm;
    strongest_heading_rad_ = antenna_heading_rad;
  }
  if (++scan_index_ < options_.scan_steps) {
    command.kind = SearchCommand::Kind::kTurn;
    command.target_heading_rad = antenna_heading_rad + 2.0 * model::kPi / options_.scan_steps;
    return command;
  }
  // The circle is done: the heading of the strongest RSSI (none finite: the scan's first heading).
  command.strongest_heading_rad = model::wrap_angle(strongest_heading_rad_);
  command.strongest_rssi_dbm = std::isfinite(strongest_rssi_dbm_) ? strongest_rssi_dbm_ : NAN;
  lost_ = false;
  scan_index_ = -1;
  cooldown_ = options_.cooldown_steps;
  return command;
}

double range_from_rssi_m(double rssi_dbm, double reference_rssi_dbm, double reference_m) {
  if (!std::isfinite(rssi_dbm) || !std::isfinite(reference_rssi_dbm))
    return reference_m;
  return std::clamp(reference_m * std::pow(10.0, (reference_rssi_dbm - rssi_dbm) / 20.0), 5.0, 5000.0);
}

}  // namespace acda::control
