#include "acda/sim/network_scenario.hpp"

#include <cmath>
#include <utility>

#include "acda/error.hpp"
#include "acda/parameter_ranges.hpp"
#include "acda/require.hpp"
#include "acda/sim/scenario.hpp"

namespace acda::sim {

model::VerticalMobility NetworkScenario::default_vertical() {
  model::VerticalMobility vertical;
  vertical.climb_rate_std_mps = 1.0;
  vertical.switch_rate_per_s = 0.2;
  return vertical;
}

namespace {

void validate_mobility(const model::MobilityModel& mobility, double step_s, const std::string& prefix) {
  mobility.validate(prefix);
  if (mobility.switch_rate_per_s * step_s > 1.0)
    throw InvalidArgument(prefix + "switch_rate_per_s", to_text(mobility.switch_rate_per_s),
                          "switch_rate_per_s * step_s must be <= 1 (step_s = " + to_text(step_s) + ")");
}

}  // namespace

int NetworkScenario::step_count() const {
  return steps_in(duration_s, step_s);
}

void NetworkScenario::validate(const std::string& prefix) const {
  if (uav_count < 2 || uav_count > kMaxNetworkUavs)
    throw InvalidArgument(prefix + "uav_count", std::to_string(uav_count),
                          "must be in [2, " + std::to_string(kMaxNetworkUavs) + "]");
  if (antennas_per_uav < 1 || antennas_per_uav > kMaxAntennasPerUav)
    throw InvalidArgument(prefix + "antennas_per_uav", std::to_string(antennas_per_uav),
                          "must be in [1, " + std::to_string(kMaxAntennasPerUav) + "]");
  require_in(prefix + "duration_s", duration_s, ranges::kDurationS);
  require_in(prefix + "step_s", step_s, ranges::kStepS);
  if (step_count() < 2)
    throw InvalidArgument(prefix + "duration_s", to_text(duration_s),
                          "must hold at least two steps of step_s");
  require_in_range(prefix + "formation_spacing_m", formation_spacing_m, 1.0, 1e4);
  validate_mobility(mobility, step_s, prefix + "mobility.");
  vertical.validate(prefix + "vertical.");
  if (believed_mobility)
    validate_mobility(*believed_mobility, step_s, prefix + "believed_mobility.");
  if (believed_vertical)
    believed_vertical->validate(prefix + "believed_vertical.");
  require_in_range(prefix + "initial_altitude_m", initial_altitude_m, vertical.altitude_min_m,
                   vertical.altitude_max_m);
  antenna.validate(prefix + "antenna.");
  require_in_range(prefix + "max_azimuth_shift_rad", max_azimuth_shift_rad, 0.0, M_PI);
  if (!(max_elevation_shift_rad >= 0.0 && max_elevation_shift_rad < M_PI / 2))
    throw InvalidArgument(prefix + "max_elevation_shift_rad", to_text(max_elevation_shift_rad),
                          "must be in [0, pi/2)");
  if (!fixed_shifts.empty()) {
    if (fixed_shifts.size() != static_cast<std::size_t>(uav_count * antennas_per_uav))
      throw InvalidArgument(prefix + "fixed_shifts", std::to_string(fixed_shifts.size()) + " shifts",
                            "one per antenna: " + std::to_string(uav_count * antennas_per_uav) + ", or none");
    for (std::size_t i = 0; i < fixed_shifts.size(); ++i) {
      const std::string field = prefix + "fixed_shifts[" + std::to_string(i) + "]";
      require_in_range(field + ".azimuth_rad", fixed_shifts[i].azimuth_rad, -max_azimuth_shift_rad,
                       max_azimuth_shift_rad);
      require_in_range(field + ".elevation_rad", fixed_shifts[i].elevation_rad, -max_elevation_shift_rad,
                       max_elevation_shift_rad);
    }
  }
  gps.validate(prefix + "gps.");
  link.validate(prefix + "link.");
  require_in(prefix + "rssi_noise_std_db", rssi_noise_std_db, ranges::kRssiNoiseStdDb);
  require_in_range(prefix + "link_threshold_dbm", link_threshold_dbm, -200.0, 100.0);
}

int pair_index(int uav_count, int i, int j) {
  if (i > j)
    std::swap(i, j);
  // Pairs (a, b), a < b, in rows of a: row a starts after sum_{r < a} (N - 1 - r) pairs.
  return i * (2 * uav_count - i - 1) / 2 + (j - i - 1);
}

std::uint64_t network_stream(int uav, NetworkStream purpose) {
  // Above the simulator's 1..6 and the studies' own ids.
  return 1000u + 8u * static_cast<std::uint64_t>(uav) + static_cast<std::uint64_t>(purpose);
}

}  // namespace acda::sim
