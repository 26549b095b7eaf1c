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

  add("mobility.speed_min_mps",
      ranged("m/s: lower bound of the uniform speed pdf (eq. 2)", ranges::kSpeedMps),
      [](sim::UavConfig& u) { return &u.mobility.speed_min_mps; });
  add("mobility.speed_max_mps",
      ranged("m/s: upper bound of the uniform speed pdf (eq. 2)", ranges::kSpeedMps),
      [](sim::UavConfig& u) { return &u.mobility.speed_max_mps; });
  add("mobility.curvature_mean_per_m",
      ranged("1/m: mean of the Gaussian curvature pdf (eq. 3; 0 = straight on average)",
             ranges::kCurvatureMeanPerM),
      [](sim::UavConfig& u) { return &u.mobility.curvature_mean_per_m; });
  add("mobility.curvature_std_per_m",
      ranged("1/m: standard deviation of the Gaussian curvature pdf (eq. 3; > 0 for the remote estimators)",
             ranges::kCurvatureStdPerM),
      [](sim::UavConfig& u) { return &u.mobility.curvature_std_per_m; });
  add("mobility.speed_pdf",
      "any other pdf of a new maneuver's speed (m/s): uniform:LO,HI, beta:A,B,LO,HI, "
      "truncated_normal:MU,SIGMA,LO,HI, "
      "...; \"\": U[speed_min_mps, speed_max_mps]; its mean in " +
          ranges::kSpeedMps.text() + ", its standard deviation at most " + to_text(ranges::kSpeedMps.hi),
      [](sim::UavConfig& u) { return &u.mobility.speed_pdf; });
  add("mobility.curvature_pdf",
      "any other pdf of a new maneuver's curvature (1/m), as speed_pdf; \"\": N(curvature_mean_per_m, "
      "curvature_std_per_m^2); its mean in " +
          ranges::kCurvatureMeanPerM.text() + ", its standard deviation at most " +
          to_text(ranges::kCurvatureStdPerM.hi),
      [](sim::UavConfig& u) { return &u.mobility.curvature_pdf; });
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

  add("antenna.element_count",
      ranged("n, the number of elements of the end-fire array (eq. 11)", ranges::kElementCount),
      [](sim::UavConfig& u) { return &u.antenna.pattern.element_count; });
  add("antenna.element_spacing_wavelengths",
      ranged("d_a / lambda: spacing of the array's elements (eq. 11)", ranges::kElementSpacingWavelengths),
      [](sim::UavConfig& u) { return &u.antenna.pattern.element_spacing_wavelengths; });
  add("antenna.gain_max_dbi", ranged("dBi: G_max, the gain on the beam axis (eq. 11)", ranges::kGainDbi),
      [](sim::UavConfig& u) { return &u.antenna.pattern.gain_max_dbi; });
  add("antenna.gain_min_dbi",
      ranged("dBi: G_min of eq. (11); sets the beamwidth; < gain_max_dbi", ranges::kGainDbi),
      [](sim::UavConfig& u) { return &u.antenna.pattern.gain_min_dbi; });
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
      {"link.tx_power_dbm", ranged("dBm: P_t, the transmit power (eq. 10)", ranges::kTxPowerDbm),
       [](Config& c) { return &c.scenario.link.tx_power_dbm; }},
      {"link.carrier_frequency_hz",
       ranged("Hz: carrier frequency; sets the wavelength of eqs. (10)-(11)", ranges::kCarrierFrequencyHz),
       [](Config& c) { return &c.scenario.link.carrier_frequency_hz; }},
      {"link.min_distance_m",
       ranged("m: distances below this are clamped in the Friis term (far field only)",
              ranges::kMinDistanceM),
       [](Config& c) { return &c.scenario.link.min_distance_m; }},
  };
  for (int uav = 0; uav < sim::kUavCount; ++uav)
    add_uav_keys(keys, uav);
  add_estimation_keys(keys);
  add_control_keys(keys);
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
