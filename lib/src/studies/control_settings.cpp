#include "acda/studies/control_settings.hpp"

#include <algorithm>

#include "acda/control/optimizer_registry.hpp"
#include "acda/error.hpp"
#include "acda/estimation/maneuver_uncertainty.hpp"
#include "acda/parameter_ranges.hpp"
#include "acda/require.hpp"
#include "acda/uq/backend_registry.hpp"

namespace acda::studies {

ControlSettings control_preset(ControlPreset preset) {
  ControlSettings settings;  // the recommended preset
  if (preset == ControlPreset::kRecommended)
    return settings;
  // The paper's method as printed (Sections III-A2, III-B, IV; the corrections of its notes): Newton on the
  // latest three samples, the model frozen after the learning phase, eq. (25) with the rate held over the
  // window, the MPCM-UKF with eq. (24)'s mixing and prior weights, the remote antenna on its optimum; none
  // of acda's additions (opening lobes, lobing, search, particle filter, prior on G_min).
  settings.preset = ControlPreset::kPaper;
  settings.fitter = "newton";
  settings.window_policy = control::WindowPolicy::kHeld;
  settings.opening_lobe_steps = 0;
  settings.control_phase_fit = ControlPhaseFit::kFrozen;
  settings.gain_min_prior_sd_db = 0.0;
  settings.lobe_amplitude_rad = 0.0;
  settings.search_spread_sigmas = 0.0;
  settings.particle_filter_particles = 0;
  settings.remote_antenna = RemoteAntennaPlacement::kOptimum;
  settings.covariance_mixing = estimation::CovarianceMixing::kPaper;
  settings.branch_weighting = estimation::BranchWeighting::kPrior;
  return settings;
}

learning::FitterRequest fitter_request(const ControlSettings& settings, const learning::FitSetup& setup) {
  learning::FitterRequest request;
  request.setup = setup;
  request.window_length = static_cast<std::size_t>(std::max(settings.ceres_window, 3));
  request.gain_min_prior_sd_db = settings.gain_min_prior_sd_db;
  return request;
}

std::shared_ptr<const uq::PointSetBackend> maneuver_backend(const ControlSettings& settings) {
  return uq::make_backend(settings.backend, {settings.backend_points, 1}, "control.backend",
                          "control.backend_points");
}

void ControlSettings::validate(const sim::Scenario& scenario) const {
  require_in("control.look_ahead_steps", look_ahead_steps, ranges::kLookAheadSteps);
  require_in("control.discount", discount, ranges::kDiscount);
  require_in("control.learning_duration_s", learning_duration_s, ranges::kTimeS);
  require_in("control.gain_min_prior_sd_db", gain_min_prior_sd_db, ranges::kPriorSdDb);
  control::SequentialLobing{.amplitude_rad = lobe_amplitude_rad, .bearing_sigmas = lobe_bearing_sigmas}
      .validate("control.lobe_");  // names control.lobe_amplitude_rad, control.lobe_bearing_sigmas
  control::RemoteSearchOptions{.spread_sigmas = search_spread_sigmas, .floor_m = search_floor_m}.validate(
      "control.search_");  // names control.search_spread_sigmas, control.search_floor_m
  learning::make_fitter(fitter, fitter_request(*this, learning::FitSetup{}), "control.fitter");
  control::make_optimizer(optimizer, {}, "control.optimizer");
  maneuver_backend(*this);
  if (ceres_window < 3)
    throw InvalidArgument("control.ceres_window", std::to_string(ceres_window), "must be >= 3");
  // Each UAV is the other's remote: its new-maneuver pdf is checked under its own keys before the learned
  // controllers' remote estimators check their copy of it.
  for (int uav = 0; uav < sim::kUavCount; ++uav)
    estimation::validate_new_maneuver_pdf(sim::uav_key(uav) + ".mobility.",
                                          scenario.uavs[static_cast<std::size_t>(uav)].mobility);
  // The probing sweep's and the opening lobes' keys are checked here, under the same names.
  for (int uav = 0; uav < sim::kUavCount; ++uav)
    for (const auto mode : {estimation::MeasurementMode::kFused, estimation::MeasurementMode::kRssi})
      learned_options(*this, scenario, uav, mode).validate("control.");
  if (metrics_from_step < 0)
    throw InvalidArgument("control.metrics_from_step", std::to_string(metrics_from_step), "must be >= 0");
}

void require_metrics_window(const ControlSettings& settings, const sim::Scenario& scenario) {
  const int steps = scenario.step_count();
  if (settings.metrics_from_step >= steps)
    throw InvalidArgument("control.metrics_from_step", std::to_string(settings.metrics_from_step),
                          "must be below the flight's " + std::to_string(steps) + " steps (duration_s = " +
                              to_text(scenario.duration_s) + ", step_s = " + to_text(scenario.step_s) + ")");
}

void require_control_phase(const ControlSettings& settings, const sim::Scenario& scenario) {
  const double last_step_s = (scenario.step_count() - 1) * scenario.step_s;
  if (settings.learning_duration_s > last_step_s)
    throw InvalidArgument("control.learning_duration_s", to_text(settings.learning_duration_s),
                          "must be at most the last step's time, " + to_text(last_step_s) +
                              " s (duration_s = " + to_text(scenario.duration_s) +
                              "): a learned controller's control phase would never run");
}

learning::FitSetup fit_setup(const sim::Scenario& scenario, int uav, bool true_guess) {
  const sim::UavConfig& own = scenario.uavs[static_cast<std::size_t>(uav)];
  const sim::UavConfig& remote = scenario.uavs[static_cast<std::size_t>(1 - uav)];
  learning::FitSetup setup;
  setup.model.link = scenario.link;
  setup.model.own_pattern_shape = own.antenna.pattern;
  setup.model.remote_model = learning::RemoteAntennaModel::same_type;
  setup.model.remote_antenna.pattern = remote.antenna.pattern;  // its shape; the gains are learned
  setup.rssi_noise_sigma_db = scenario.rssi_noise_std_db > 0.0 ? scenario.rssi_noise_std_db : 1.0;
  if (true_guess)
    setup.initial_guess = {own.antenna.pattern.gain_max_dbi, own.antenna.pattern.gain_min_dbi,
                           own.antenna.environment_shift_rad};
  return setup;
}

control::LearnedControllerOptions learned_options(const ControlSettings& settings,
                                                  const sim::Scenario& scenario, int uav,
                                                  estimation::MeasurementMode mode) {
  const sim::UavConfig& own = scenario.uavs[static_cast<std::size_t>(uav)];
  const sim::UavConfig& remote = scenario.uavs[static_cast<std::size_t>(1 - uav)];
  control::LearnedControllerOptions options;
  options.mode_after_learning = mode;
  options.learning_duration_s = settings.learning_duration_s;
  options.probe_amplitude_rad = settings.probe_amplitude_rad;
  options.probe_period_s = settings.probe_period_s;
  options.opening_lobe_steps = settings.opening_lobe_steps;
  options.opening_lobe_amplitude_rad = settings.opening_lobe_amplitude_rad;
  options.keep_learning_with_gps = settings.control_phase_fit == ControlPhaseFit::kWithGps;
  options.learn_environment = settings.environment_parameters == EnvironmentSource::kLearned;
  options.rate_limit_radps = own.antenna_max_rate_radps;
  options.lobing.amplitude_rad = settings.lobe_amplitude_rad;
  options.lobing.bearing_sigmas = settings.lobe_bearing_sigmas;
  options.lobing.code = uav == 0 ? control::LobeCode::kAlternate : control::LobeCode::kPairs;
  options.search.spread_sigmas = settings.search_spread_sigmas;
  options.search.floor_m = settings.search_floor_m;
  options.search.slot = uav;
  options.rssi_noise_std_db = scenario.rssi_noise_std_db > 0.0 ? scenario.rssi_noise_std_db : 1.0;
  options.value.window.steps = settings.look_ahead_steps;
  options.value.window.discount = settings.discount;
  options.value.window.step_s = scenario.step_s;
  options.value.window_policy = settings.window_policy;
  options.value.motor_limit_radps = own.antenna_max_rate_radps;
  options.value.backend = maneuver_backend(settings);
  estimation::SwitchingEstimatorOptions& estimator = options.remote_estimator;
  estimator.mobility = remote.mobility;
  estimator.step_s = scenario.step_s;
  estimator.backend = options.value.backend;
  estimator.gps_noise_std_m = remote.gps.noise_std_m;
  estimator.covariance_mixing = settings.covariance_mixing;
  estimator.branch_weighting = settings.branch_weighting;
  // The particle filter where GPS can be missing after learning: it changes nothing with GPS on every step
  // (learned-fused - oracle -0.79 +- 0.03 dB either way, 200 paired) and costs 0.50 ms a step at 2000
  // particles, RSSI only, against 17 us for the MPCM-UKF (bench_estimation_particle_filter).
  bool denied_windows = false;
  for (const sim::UavConfig& uav : scenario.uavs)
    denied_windows = denied_windows || !uav.gps.denied_windows.empty();
  if (mode == estimation::MeasurementMode::kRssi || denied_windows)
    options.particle_filter_particles = settings.particle_filter_particles;
  options.use_remote_antenna_aim = settings.remote_antenna == RemoteAntennaPlacement::kSentAim;
  options.local_filter.step_s = scenario.step_s;
  options.local_filter.gps_noise_std_m = own.gps.noise_std_m;
  return options;
}

}  // namespace acda::studies
