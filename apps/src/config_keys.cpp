#include "config_keys.hpp"

#include <algorithm>
#include <numeric>

#include "acda/parameter_ranges.hpp"

namespace acda::app {
namespace {

// A key's doc with the range its validate() checks: "...; in [-50, 60]".
std::string ranged(const std::string& doc, const ValueRange& range) {
  return doc + "; in " + range.text();
}

// Adds the keys of one table, each named `prefix` + its name.
struct TableKeys {
  std::vector<ConfigKey>& keys;
  std::string prefix;
  void operator()(const std::string& name, const std::string& doc,
                  std::function<ConfigField(Config&)> field) const {
    keys.push_back({prefix + name, doc, std::move(field)});
  }
};

// The keys of a radio's link budget (eq. 10) under `prefix` ("link."), `link` its field.
void add_link_keys(std::vector<ConfigKey>& keys, const std::string& prefix,
                   const std::function<model::LinkBudget&(Config&)>& link) {
  const TableKeys add{keys, prefix};
  add("tx_power_dbm", ranged("dBm: P_t, the transmit power (eq. 10)", ranges::kTxPowerDbm),
      [link](Config& c) { return &link(c).tx_power_dbm; });
  add("carrier_frequency_hz",
      ranged("Hz: carrier frequency; sets the wavelength of eqs. (10)-(11)", ranges::kCarrierFrequencyHz),
      [link](Config& c) { return &link(c).carrier_frequency_hz; });
  add("min_distance_m",
      ranged("m: distances below this are clamped in the Friis term (far field only)", ranges::kMinDistanceM),
      [link](Config& c) { return &link(c).min_distance_m; });
}

// The keys of a maneuver model's pdfs (eqs. 2-3) under `prefix` ("uav1.mobility."), `model` its field.
void add_maneuver_pdf_keys(std::vector<ConfigKey>& keys, const std::string& prefix,
                           const std::function<model::MobilityModel&(Config&)>& model) {
  const TableKeys add{keys, prefix};
  add("speed_min_mps", ranged("m/s: lower bound of the uniform speed pdf (eq. 2)", ranges::kSpeedMps),
      [model](Config& c) { return &model(c).speed_min_mps; });
  add("speed_max_mps", ranged("m/s: upper bound of the uniform speed pdf (eq. 2)", ranges::kSpeedMps),
      [model](Config& c) { return &model(c).speed_max_mps; });
  add("curvature_mean_per_m",
      ranged("1/m: mean of the Gaussian curvature pdf (eq. 3; 0 = straight on average)",
             ranges::kCurvatureMeanPerM),
      [model](Config& c) { return &model(c).curvature_mean_per_m; });
  add("curvature_std_per_m",
      ranged("1/m: standard deviation of the Gaussian curvature pdf (eq. 3; > 0 for the remote estimators)",
             ranges::kCurvatureStdPerM),
      [model](Config& c) { return &model(c).curvature_std_per_m; });
  add("speed_pdf",
      "any other pdf of a new maneuver's speed (m/s): uniform:LO,HI, beta:A,B,LO,HI, "
      "truncated_normal:MU,SIGMA,LO,HI, "
      "...; \"\": U[speed_min_mps, speed_max_mps]; its mean in " +
          ranges::kSpeedMps.text() + ", its standard deviation at most " + to_text(ranges::kSpeedMps.hi),
      [model](Config& c) { return &model(c).speed_pdf; });
  add("curvature_pdf",
      "any other pdf of a new maneuver's curvature (1/m), as speed_pdf; \"\": N(curvature_mean_per_m, "
      "curvature_std_per_m^2); its mean in " +
          ranges::kCurvatureMeanPerM.text() + ", its standard deviation at most " +
          to_text(ranges::kCurvatureStdPerM.hi),
      [model](Config& c) { return &model(c).curvature_pdf; });
}

// The keys of an antenna's pattern (eq. 11) under `prefix` ("uav1.antenna."), `pattern` its field.
void add_pattern_keys(std::vector<ConfigKey>& keys, const std::string& prefix,
                      const std::function<model::AntennaPattern&(Config&)>& pattern) {
  const TableKeys add{keys, prefix};
  add("element_count",
      ranged("n, the number of elements of the end-fire array (eq. 11)", ranges::kElementCount),
      [pattern](Config& c) { return &pattern(c).element_count; });
  add("element_spacing_wavelengths",
      ranged("d_a / lambda: spacing of the array's elements (eq. 11)", ranges::kElementSpacingWavelengths),
      [pattern](Config& c) { return &pattern(c).element_spacing_wavelengths; });
  add("gain_max_dbi", ranged("dBi: G_max, the gain on the beam axis (eq. 11)", ranges::kGainDbi),
      [pattern](Config& c) { return &pattern(c).gain_max_dbi; });
  add("gain_min_dbi", ranged("dBi: G_min of eq. (11); sets the beamwidth; < gain_max_dbi", ranges::kGainDbi),
      [pattern](Config& c) { return &pattern(c).gain_min_dbi; });
}

// The keys of one UAV (index 0 or 1), prefixed "uav1." or "uav2.".
void add_uav_keys(std::vector<ConfigKey>& keys, int uav) {
  const std::string prefix = sim::uav_key(uav) + ".";
  const auto add = [&](const std::string& name, const std::string& doc,
                       std::function<ConfigField(sim::UavConfig&)> field) {
    keys.push_back(
        {prefix + name, doc, [uav, field](Config& config) { return field(config.scenario.uavs[uav]); }});
  };
  add("initial_state",
      "[x_m, y_m, heading_rad]: the UAV's position and heading at t = 0; x_m and y_m in " +
          ranges::kPositionM.text() + ", heading_rad in " + ranges::kHeadingRad.text(),
      [](sim::UavConfig& u) { return &u.initial_state; });
  add("antenna_initial_heading_rad",
      ranged("rad: where the antenna points at t = 0 (world frame)", ranges::kHeadingRad),
      [](sim::UavConfig& u) { return &u.antenna_initial_heading_rad; });
  add("antenna_max_rate_radps",
      ranged("rad/s: the antenna motor's rate limit |omega'| (eq. 8)", ranges::kAntennaRateRadps),
      [](sim::UavConfig& u) { return &u.antenna_max_rate_radps; });

  add_maneuver_pdf_keys(keys, prefix + "mobility.",
                        [uav](Config& c) -> model::MobilityModel& { return c.scenario.uavs[uav].mobility; });
  add("mobility.process",
      "how the UAV's maneuvers unfold in the simulated flight (acda list processes): \"smooth-turn\" (the "
      "paper's random switching) or \"gauss-markov\" (speed and curvature drift every step); the estimators "
      "assume random switching whatever flies",
      [](sim::UavConfig& u) { return &u.maneuver_process; });
  add("mobility.switch_rate_per_s",
      ranged(
          "1/s: maneuver switching rate lambda (eq. 1); mean maneuver duration 1/lambda; lambda step_s <= 1",
          ranges::kSwitchRatePerS),
      [](sim::UavConfig& u) { return &u.mobility.switch_rate_per_s; });

  add_pattern_keys(keys, prefix + "antenna.", [uav](Config& c) -> model::AntennaPattern& {
    return c.scenario.uavs[uav].antenna.pattern;
  });
  add("antenna.environment_shift_rad",
      ranged("rad: theta_env, the shift of the best direction from the line of sight",
             ranges::kEnvironmentShiftRad),
      [](sim::UavConfig& u) { return &u.antenna.environment_shift_rad; });

  add("gps.noise_std_m", ranged("m: GPS noise standard deviation per axis (eq. 9)", ranges::kGpsNoiseStdM),
      [](sim::UavConfig& u) { return &u.gps.noise_std_m; });
  add("gps.denied_windows",
      "[[begin_s, end_s], ...]: half-open time intervals without GPS; begin_s < end_s, both in " +
          ranges::kTimeS.text(),
      [](sim::UavConfig& u) { return &u.gps.denied_windows; });
}

// The [control] table: the learned controllers' solvers and settings (studies::ControlSettings).
void add_control_keys(std::vector<ConfigKey>& keys) {
  const auto add = [&](const std::string& name, const std::string& doc,
                       std::function<ConfigField(studies::ControlSettings&)> field) {
    keys.push_back({"control." + name, doc, [field](Config& config) { return field(config.control); }});
  };
  add("preset",
      "recommended (acda's settings) or paper (the paper's method as printed): what every other key of "
      "[control] starts from",
      [](studies::ControlSettings& c) { return ChoiceField(&c.preset); });
  add("fitter", "environment fitter: newton (the paper's, 3 samples), ceres, ceres-huber, ceres-cauchy",
      [](studies::ControlSettings& c) { return &c.fitter; });
  add("optimizer",
      "policy improvement (eq. 27): an NLopt algorithm (LN_BOBYQA, GN_DIRECT_L, LD_MMA, ...), "
      "golden_section or dense_grid",
      [](studies::ControlSettings& c) { return &c.optimizer; });
  add("backend", "point set of the remote's new maneuver: mpcm, monte-carlo or unscented",
      [](studies::ControlSettings& c) { return &c.backend; });
  add("backend_points", "mpcm: points per input (3: the paper's 3x3); monte-carlo: samples",
      [](studies::ControlSettings& c) { return &c.backend_points; });
  add("look_ahead_steps", ranged("N, the look-ahead window of eq. (25)", ranges::kLookAheadSteps),
      [](studies::ControlSettings& c) { return &c.look_ahead_steps; });
  add("discount", ranged("alpha, the discount of eq. (25)", ranges::kDiscount),
      [](studies::ControlSettings& c) { return &c.discount; });
  add("window_policy",
      "the own antenna over the look-ahead window after its first step: held (eq. 25, the rate held) or "
      "track (a rollout: then towards the predicted optimum at the motor limit)",
      [](studies::ControlSettings& c) { return ChoiceField(&c.window_policy); });
  add("learning_duration_s",
      ranged("s: the learning phase with GPS (Section III-A); then fused or GPS-denied (III-B)",
             ranges::kTimeS),
      [](studies::ControlSettings& c) { return &c.learning_duration_s; });
  add("probe_amplitude_rad",
      ranged("rad: probing sweep of the learning phase (0: off)", ranges::kAntennaOffsetRad),
      [](studies::ControlSettings& c) { return &c.probe_amplitude_rad; });
  add("probe_period_s", ranged("s: period of the probing sweep", ranges::kDurationS),
      [](studies::ControlSettings& c) { return &c.probe_period_s; });
  add("opening_lobe_steps",
      ">= 0: the first this many commands of the learning phase lobe either side of the derived optimum, "
      "uav1 + - + -, uav2 + + - - (beyond the paper: they tell the fitter theta_env's sign; 0: off)",
      [](studies::ControlSettings& c) { return &c.opening_lobe_steps; });
  add("opening_lobe_amplitude_rad", ranged("rad: the opening lobes' offset", ranges::kAntennaOffsetRad),
      [](studies::ControlSettings& c) { return &c.opening_lobe_amplitude_rad; });
  add("control_phase_fit",
      "after the learning phase: frozen (the paper) or with-gps (refit on every step with GPS: "
      "learned-fused)",
      [](studies::ControlSettings& c) { return ChoiceField(&c.control_phase_fit); });
  add("environment_parameters",
      "learned (the paper) or true (an ablation: each learned controller is given its antenna's true G_max, "
      "G_min, theta_env and fits nothing)",
      [](studies::ControlSettings& c) { return ChoiceField(&c.environment_parameters); });
  add("gain_min_prior_sd_db",
      ranged("dB: ceres fitters (newton has none), sd of a prior on G_min at -10 dBi (the datasheet's 45 deg "
             "-3 dB beamwidth; 0: none)",
             ranges::kPriorSdDb),
      [](studies::ControlSettings& c) { return &c.gain_min_prior_sd_db; });
  add("lobe_amplitude_rad",
      ranged("rad: sequential lobing of the antenna on control steps without GPS, uav1 + - + -, uav2 "
             "+ + - - (0: off, the paper's policy)",
             ranges::kAntennaOffsetRad),
      [](studies::ControlSettings& c) { return &c.lobe_amplitude_rad; });
  add("lobe_bearing_sigmas",
      ranged("the lobes shrink to this many standard deviations of the estimate's bearing (0: always "
             "lobe_amplitude_rad)",
             ranges::kSigmas),
      [](studies::ControlSettings& c) { return &c.lobe_bearing_sigmas; });
  add("search_spread_sigmas",
      ranged("the search for a lost remote without GPS starts when the estimate moves further in a step than "
             "the remote can fly by more than this many of its position spreads (and search_floor_m); 0: off",
             ranges::kSigmas),
      [](studies::ControlSettings& c) { return &c.search_spread_sigmas; });
  add("search_floor_m", ranged("m: the least such excess", ranges::kSearchFloorM),
      [](studies::ControlSettings& c) { return &c.search_floor_m; });
  add("particle_filter_particles",
      ">= 0: a particle filter of this many particles tracks the remote beside the MPCM-UKF and drives the "
      "control phase of learned-rssi, and of learned-fused when GPS has denied windows (beyond the paper; 0: "
      "the MPCM-UKF)",
      [](studies::ControlSettings& c) { return &c.particle_filter_particles; });
  add("remote_antenna",
      "the remote's antenna in the remote estimators' RSSI update: optimum (the paper: on its optimum) or "
      "sent-aim (beyond the paper: along the aim the remote sends over the link, its heading less its "
      "learned theta_env)",
      [](studies::ControlSettings& c) { return ChoiceField(&c.remote_antenna); });
  add("covariance_mixing", "remote estimator, Step 5: paper (eq. 24) or moment-matched",
      [](studies::ControlSettings& c) { return ChoiceField(&c.covariance_mixing); });
  add("branch_weighting", "remote estimator: prior (the paper) or posterior branch weights",
      [](studies::ControlSettings& c) { return ChoiceField(&c.branch_weighting); });
  add("ceres_window", "samples in the Ceres fitter's sliding window, >= 3",
      [](studies::ControlSettings& c) { return &c.ceres_window; });
  add("metrics_from_step", "Table II averages the steps from this one to the end, >= 0",
      [](studies::ControlSettings& c) { return &c.metrics_from_step; });
}

// The keys of `acda estimate`'s estimators (sim::EstimationStudyOptions; seeds and R are its options).
void add_estimation_keys(std::vector<ConfigKey>& keys) {
  const auto add = [&](const std::string& name, const std::string& doc,
                       std::function<ConfigField(sim::EstimationStudyOptions&)> field) {
    keys.push_back({"estimation." + name, doc, [field](Config& config) { return field(config.estimation); }});
  };
  add("particle_count", "particles of the particle-filter reference (the accuracy ceiling), >= 1",
      [](sim::EstimationStudyOptions& e) { return &e.particle_count; });
  add("particle_resample_threshold",
      ranged("resample when the effective sample size < this fraction", ranges::kFraction),
      [](sim::EstimationStudyOptions& e) { return &e.particle_resample_threshold; });
  add("monte_carlo_points", "points of the MPCM-UKF's Monte Carlo backend (Step 4), >= 1",
      [](sim::EstimationStudyOptions& e) { return &e.monte_carlo_points; });
  add("initial_position_std_m",
      ranged("m: std of the remote estimators' initial position error (drawn, per axis)",
             ranges::kInitialPositionStdM),
      [](sim::EstimationStudyOptions& e) { return &e.initial_position_std_m; });
  add("initial_heading_std_rad",
      ranged("rad: std of the remote estimators' initial heading error (drawn)",
             ranges::kInitialHeadingStdRad),
      [](sim::EstimationStudyOptions& e) { return &e.initial_heading_std_rad; });
}

// The [network] table: the swarm of `acda network` (sim::NetworkScenario).
void add_network_keys(std::vector<ConfigKey>& keys) {
  const TableKeys add{keys, "network."};
  add("uav_count", "N, the UAVs of the swarm, in [2, " + std::to_string(sim::kMaxNetworkUavs) + "]",
      [](Config& c) { return &c.network.uav_count; });
  add("antennas_per_uav",
      "K, the pan-tilt antennas of each UAV, in [1, " + std::to_string(sim::kMaxAntennasPerUav) +
          "]; K >= N - 1 serves every link",
      [](Config& c) { return &c.network.antennas_per_uav; });
  add("duration_s", ranged("s: T, the length of one realisation (at least two steps)", ranges::kDurationS),
      [](Config& c) { return &c.network.duration_s; });
  add("step_s", ranged("s: delta, the sampling period", ranges::kStepS),
      [](Config& c) { return &c.network.step_s; });
  add("formation_spacing_m",
      "m: the start, the UAVs evenly on a horizontal circle this far apart, all heading +x; in [1, 10000]",
      [](Config& c) { return &c.network.formation_spacing_m; });
  add("initial_altitude_m", "m: every UAV's altitude at t = 0, within vertical's altitude limits",
      [](Config& c) { return &c.network.initial_altitude_m; });
  add("max_azimuth_shift_rad",
      "rad: each antenna's theta_env in azimuth drawn per realisation, uniform in [-max, max]; max in [0, "
      "pi]",
      [](Config& c) { return &c.network.max_azimuth_shift_rad; });
  add("max_elevation_shift_rad", "rad: the same in elevation; max in [0, pi/2)",
      [](Config& c) { return &c.network.max_elevation_shift_rad; });
  add("fixed_shifts",
      "[[azimuth_rad, elevation_rad], ...]: every antenna's theta_env fixed instead, UAV-major (N K pairs, "
      "within the max above); []: drawn",
      [](Config& c) { return &c.network.fixed_shifts; });
  add("link_threshold_dbm", "dBm: a link is up while its noise-free RSSI is at least this; in [-200, 100]",
      [](Config& c) { return &c.network.link_threshold_dbm; });
  add("rssi_noise_std_db", ranged("dB: the RSSI's noise at each receiver", ranges::kRssiNoiseStdDb),
      [](Config& c) { return &c.network.rssi_noise_std_db; });
  add_maneuver_pdf_keys(keys, "network.mobility.",
                        [](Config& c) -> model::MobilityModel& { return c.network.mobility; });
  add("mobility.switch_rate_per_s",
      ranged("1/s: every UAV's maneuver switching rate lambda (eq. 1); lambda step_s <= 1",
             ranges::kSwitchRatePerS),
      [](Config& c) { return &c.network.mobility.switch_rate_per_s; });
  add("vertical.climb_rate_mean_mps",
      "m/s: mean of the normal pdf of a new climb rate (up > 0); in [-50, 50]",
      [](Config& c) { return &c.network.vertical.climb_rate_mean_mps; });
  add("vertical.climb_rate_std_mps",
      "m/s: its standard deviation, in [0, 50]; 0 with mean 0: level flight (the horizontal cut)",
      [](Config& c) { return &c.network.vertical.climb_rate_std_mps; });
  add("vertical.climb_rate_pdf",
      "any other pdf of a new climb rate (m/s), as mobility.speed_pdf; \"\": the normal",
      [](Config& c) { return &c.network.vertical.climb_rate_pdf; });
  add("vertical.switch_rate_per_s",
      ranged("1/s: lambda_v, the climb rate's switching rate (as eq. 1)", ranges::kSwitchRatePerS),
      [](Config& c) { return &c.network.vertical.switch_rate_per_s; });
  add("vertical.altitude_min_m", ranged("m: the lowest altitude flown", ranges::kPositionM),
      [](Config& c) { return &c.network.vertical.altitude_min_m; });
  add("vertical.altitude_max_m",
      ranged("m: the highest altitude flown, > altitude_min_m", ranges::kPositionM),
      [](Config& c) { return &c.network.vertical.altitude_max_m; });
  add_pattern_keys(keys, "network.antenna.",
                   [](Config& c) -> model::AntennaPattern& { return c.network.antenna.pattern; });
  add("antenna.max_pan_rate_radps", ranged("rad/s: the pan motor's rate limit", ranges::kAntennaRateRadps),
      [](Config& c) { return &c.network.antenna.limits.max_pan_rate_radps; });
  add("antenna.max_tilt_rate_radps", ranged("rad/s: the tilt motor's rate limit", ranges::kAntennaRateRadps),
      [](Config& c) { return &c.network.antenna.limits.max_tilt_rate_radps; });
  add("antenna.tilt_min_rad", "rad: the tilt's lowest, in [-pi/2, tilt_max_rad)",
      [](Config& c) { return &c.network.antenna.limits.tilt_min_rad; });
  add("antenna.tilt_max_rad", "rad: the tilt's highest, in (tilt_min_rad, pi/2]",
      [](Config& c) { return &c.network.antenna.limits.tilt_max_rad; });
  add("gps.noise_std_m",
      ranged("m: every UAV's horizontal GPS noise per axis (eq. 9)", ranges::kGpsNoiseStdM),
      [](Config& c) { return &c.network.gps.horizontal.noise_std_m; });
  add("gps.vertical_noise_std_m", ranged("m: its altitude's noise", ranges::kGpsNoiseStdM),
      [](Config& c) { return &c.network.gps.vertical_noise_std_m; });
  add("gps.denied_windows", "[[begin_s, end_s], ...]: every UAV's half-open intervals without GPS",
      [](Config& c) { return &c.network.gps.horizontal.denied_windows; });
  add_link_keys(keys, "network.link.", [](Config& c) -> model::LinkBudget& { return c.network.link; });
}

std::vector<ConfigKey> make_config_keys() {
  std::vector<ConfigKey> keys = {
      {"duration_s", ranged("s: T, the length of one realisation", ranges::kDurationS),
       [](Config& c) { return &c.scenario.duration_s; }},
      {"step_s", ranged("s: delta, the sampling period; <= duration_s", ranges::kStepS),
       [](Config& c) { return &c.scenario.step_s; }},
      {"rssi_noise_std_db",
       ranged("dB: standard deviation of the RSSI measurement noise at each receiver",
              ranges::kRssiNoiseStdDb),
       [](Config& c) { return &c.scenario.rssi_noise_std_db; }},
  };
  add_link_keys(keys, "link.", [](Config& c) -> model::LinkBudget& { return c.scenario.link; });
  for (int uav = 0; uav < sim::kUavCount; ++uav)
    add_uav_keys(keys, uav);
  add_estimation_keys(keys);
  add_control_keys(keys);
  add_network_keys(keys);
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

// Which of `names` are the closest spellings of `name`, if at most a third of its letters are wrong.
std::vector<bool> closest_spellings(std::string_view name, const std::vector<std::string>& names) {
  std::vector<std::size_t> distances;
  for (const std::string& candidate : names)
    distances.push_back(edit_distance(name, candidate));
  const std::size_t closest = *std::min_element(distances.begin(), distances.end());
  const bool typo = closest <= std::max<std::size_t>(1, name.size() / 3);
  std::vector<bool> chosen;
  for (const std::size_t distance : distances)
    chosen.push_back(typo && distance == closest);
  return chosen;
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
  // A typo: the closest spellings. A misplaced key: the same leaf in another table.
  std::vector<std::string> names;
  for (const ConfigKey& key : config_keys())
    names.push_back(key.name);
  const std::vector<bool> typo = closest_spellings(name, names);
  std::vector<std::string> similar;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (typo[i] || leaf_of(name) == config_keys()[i].leaf())
      similar.push_back(names[i]);
  return similar;
}

std::vector<std::string> similar_config_tables(std::string_view name) {
  std::vector<std::string> tables;
  for (const ConfigKey& key : config_keys())
    for (std::size_t dot = key.name.find('.'); dot != std::string::npos; dot = key.name.find('.', dot + 1))
      if (std::find(tables.begin(), tables.end(), key.name.substr(0, dot)) == tables.end())
        tables.push_back(key.name.substr(0, dot));
  const std::vector<bool> typo = closest_spellings(name, tables);
  std::vector<std::string> similar;
  for (std::size_t i = 0; i < tables.size(); ++i)
    if (typo[i])
      similar.push_back(tables[i]);
  return similar;
}

}  // namespace acda::app
