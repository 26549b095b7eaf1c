#include "config_keys.hpp"

#include <algorithm>
#include <numeric>

namespace acda::app {
namespace {

// The keys of one UAV (index 0 or 1), prefixed "uav1." or "uav2.".
void add_uav_keys(std::vector<ConfigKey>& keys, int uav) {
  const std::string prefix = sim::uav_key(uav) + ".";
  const auto add = [&](const std::string& name, const std::string& doc,
                       std::function<ConfigField(sim::UavConfig&)> field) {
    keys.push_back(
        {prefix + name, doc, [uav, field](Config& config) { return field(config.scenario.uavs[uav]); }});
  };
  add("initial_state", "[x_m, y_m, heading_rad]: the UAV's position and heading at t = 0",
      [](sim::UavConfig& u) { return &u.initial_state; });
  add("antenna_initial_heading_rad", "rad: where the antenna points at t = 0 (world frame)",
      [](sim::UavConfig& u) { return &u.antenna_initial_heading_rad; });
  add("antenna_max_rate_radps", "rad/s: the antenna motor's rate limit |omega'| (eq. 8)",
      [](sim::UavConfig& u) { return &u.antenna_max_rate_radps; });

  add("mobility.speed_min_mps", "m/s: lower bound of the uniform speed pdf (eq. 2)",
      [](sim::UavConfig& u) { return &u.mobility.speed_min_mps; });
  add("mobility.speed_max_mps", "m/s: upper bound of the uniform speed pdf (eq. 2)",
      [](sim::UavConfig& u) { return &u.mobility.speed_max_mps; });
  add("mobility.curvature_mean_per_m",
      "1/m: mean of the Gaussian curvature pdf (eq. 3; 0 = straight on average)",
      [](sim::UavConfig& u) { return &u.mobility.curvature_mean_per_m; });
  add("mobility.curvature_std_per_m", "1/m: standard deviation of the Gaussian curvature pdf (eq. 3)",
      [](sim::UavConfig& u) { return &u.mobility.curvature_std_per_m; });
  add("mobility.switch_rate_per_s",
      "1/s: maneuver switching rate lambda (eq. 1); mean maneuver duration 1/lambda",
      [](sim::UavConfig& u) { return &u.mobility.switch_rate_per_s; });

  add("antenna.element_count", "n, the number of elements of the end-fire array (eq. 11)",
      [](sim::UavConfig& u) { return &u.antenna.pattern.element_count; });
  add("antenna.element_spacing_wavelengths", "d_a / lambda: spacing of the array's elements (eq. 11)",
      [](sim::UavConfig& u) { return &u.antenna.pattern.element_spacing_wavelengths; });
  add("antenna.gain_max_dbi", "dBi: G_max, the gain on the beam axis (eq. 11)",
      [](sim::UavConfig& u) { return &u.antenna.pattern.gain_max_dbi; });
  add("antenna.gain_min_dbi", "dBi: G_min of eq. (11); sets the beamwidth",
      [](sim::UavConfig& u) { return &u.antenna.pattern.gain_min_dbi; });
  add("antenna.environment_shift_rad",
      "rad: theta_env, the shift of the best direction from the line of sight",
      [](sim::UavConfig& u) { return &u.antenna.environment_shift_rad; });

  add("gps.noise_std_m", "m: GPS noise standard deviation per axis (eq. 9)",
      [](sim::UavConfig& u) { return &u.gps.noise_std_m; });
  add("gps.denied_windows", "[[begin_s, end_s], ...]: half-open time intervals without GPS",
      [](sim::UavConfig& u) { return &u.gps.denied_windows; });
}

std::vector<ConfigKey> make_config_keys() {
  std::vector<ConfigKey> keys = {
      {"duration_s", "s: T, the length of one realisation", [](Config& c) { return &c.scenario.duration_s; }},
      {"step_s", "s: delta, the sampling period", [](Config& c) { return &c.scenario.step_s; }},
      {"rssi_noise_std_db", "dB: standard deviation of the RSSI measurement noise at each receiver",
       [](Config& c) { return &c.scenario.rssi_noise_std_db; }},
      {"link.tx_power_dbm", "dBm: P_t, the transmit power (eq. 10)",
       [](Config& c) { return &c.scenario.link.tx_power_dbm; }},
      {"link.carrier_frequency_hz", "Hz: carrier frequency; sets the wavelength of eqs. (10)-(11)",
       [](Config& c) { return &c.scenario.link.carrier_frequency_hz; }},
      {"link.min_distance_m", "m: distances below this are clamped in the Friis term (far field only)",
       [](Config& c) { return &c.scenario.link.min_distance_m; }},
  };
  for (int uav = 0; uav < sim::kUavCount; ++uav)
    add_uav_keys(keys, uav);
  return keys;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

std::string_view leaf_of(std::string_view name) {
  const std::size_t dot = name.rfind('.');
  return dot == std::string_view::npos ? name : name.substr(dot + 1);
}

}  // namespace

std::string ConfigKey::table() const {
  const std::size_t dot = name.rfind('.');
  return dot == std::string::npos ? std::string() : name.substr(0, dot);
}

std::string ConfigKey::leaf() const {
  return std::string(leaf_of(name));
}

const std::vector<ConfigKey>& config_keys() {
  static const std::vector<ConfigKey> keys = make_config_keys();
  return keys;
}

const ConfigKey* find_config_key(std::string_view name) {
  const auto& keys = config_keys();
  const auto found =
      std::find_if(keys.begin(), keys.end(), [&](const ConfigKey& key) { return key.name == name; });
  return found == keys.end() ? nullptr : &*found;
}

bool is_config_table(std::string_view name) {
  return std::any_of(config_keys().begin(), config_keys().end(), [&](const ConfigKey& key) {
    return key.name.size() > name.size() && key.name.starts_with(name) && key.name[name.size()] == '.';
  });
}

std::vector<std::string> similar_config_keys(std::string_view name) {
  // A typo: the closest spellings, if at most a third of the letters are wrong. A misplaced key: the same
  // leaf in another table.
  std::vector<std::size_t> distances;
  for (const ConfigKey& key : config_keys())
    distances.push_back(edit_distance(name, key.name));
  const std::size_t closest = *std::min_element(distances.begin(), distances.end());
  const bool typo = closest <= std::max<std::size_t>(1, name.size() / 3);
  std::vector<std::string> similar;
  for (std::size_t i = 0; i < distances.size(); ++i) {
    const ConfigKey& key = config_keys()[i];
    if ((typo && distances[i] == closest) || leaf_of(name) == key.leaf())
      similar.push_back(key.name);
  }
  return similar;
}

}  // namespace acda::app
