#include "control_arms.hpp"

#include <algorithm>

#include "acda/control/dense_grid_optimizer.hpp"
#include "acda/control/golden_section_optimizer.hpp"
#include "acda/control/gps_alignment_controller.hpp"
#include "acda/error.hpp"
#include "acda/require.hpp"
#include "acda/uq/monte_carlo.hpp"
#include "acda/uq/mpcm.hpp"
#include "acda/uq/unscented.hpp"
#ifdef ACDA_HAVE_NEWTON
#include "acda/solvers/newton/newton_fitter.hpp"
#endif
#ifdef ACDA_HAVE_CERES
#include "acda/solvers/ceres/ceres_fitter.hpp"
#endif
#ifdef ACDA_HAVE_NLOPT
#include "acda/solvers/nlopt/nlopt_policy_optimizer.hpp"
#endif

namespace acda::app {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names)
    text += (text.empty() ? "" : ", ") + name;
  return text;
}

[[noreturn]] void unknown(const std::string& field, const std::string& value,
                          const std::vector<std::string>& allowed) {
  throw InvalidArgument(field, "\"" + value + "\"", "must be one of " + joined(allowed));
}

}  // namespace

const std::vector<std::string>& fitter_names() {
  static const std::vector<std::string> names = {
#ifdef ACDA_HAVE_NEWTON
      "newton",
#endif
#ifdef ACDA_HAVE_CERES
      "ceres",
      "ceres-huber",
      "ceres-cauchy",
#endif
  };
  return names;
}

std::vector<std::string> optimizer_names() {
  std::vector<std::string> names;
#ifdef ACDA_HAVE_NLOPT
  names = solvers::nlopt::nlopt_algorithm_names();
#endif
  names.push_back("golden_section");
  names.push_back("dense_grid");
  return names;
}

std::unique_ptr<learning::EnvironmentFitter> make_fitter(const std::string& name,
                                                         const learning::FitSetup& setup, int ceres_window,
                                                         double gain_min_prior_sd_db) {
#ifdef ACDA_HAVE_NEWTON
  if (name == "newton") {
    (void)gain_min_prior_sd_db;  // three equations, three unknowns: no room for a prior
    solvers::newton::NewtonFitterOptions options;
    options.setup = setup;
    return std::make_unique<solvers::newton::NewtonFitter>(options);
  }
#endif
#ifdef ACDA_HAVE_CERES
  if (name.rfind("ceres", 0) == 0) {
    solvers::ceres::CeresFitterOptions options;
    options.setup = setup;
    options.window_length = static_cast<std::size_t>(std::max(ceres_window, 3));
    options.gain_min_prior_sd_db = gain_min_prior_sd_db;
    options.loss = solvers::ceres::robust_loss_from_name(
        "control.fitter", name == "ceres" ? "none" : name.substr(std::string("ceres-").size()));
    return std::make_unique<solvers::ceres::CeresFitter>(options);
  }
#endif
  (void)setup;
  (void)ceres_window;
  (void)gain_min_prior_sd_db;
  unknown("control.fitter", name, fitter_names());
}

std::unique_ptr<control::PolicyOptimizer> make_optimizer(const std::string& name) {
  if (name == "golden_section")
    return std::make_unique<control::GoldenSectionOptimizer>();
  if (name == "dense_grid")
    return std::make_unique<control::DenseGridOptimizer>();
#ifdef ACDA_HAVE_NLOPT
  const auto& nlopt = solvers::nlopt::nlopt_algorithm_names();
  if (std::find(nlopt.begin(), nlopt.end(), name) != nlopt.end()) {
    solvers::nlopt::NloptPolicyOptions options;
    options.algorithm = name;
    return std::make_unique<solvers::nlopt::NloptPolicyOptimizer>(options);
  }
#endif
  unknown("control.optimizer", name, optimizer_names());
}

std::shared_ptr<const uq::PointSetBackend> make_backend(const std::string& name, int points) {
  if (points < 1)
    throw InvalidArgument("control.backend_points", std::to_string(points), "must be >= 1");
  if (name == "mpcm") {
    uq::MpcmOptions options;
    options.default_points = points;
    return std::make_shared<uq::MpcmBackend>(options);
  }
  if (name == "monte-carlo")
    return std::make_shared<uq::MonteCarloBackend>(uq::MonteCarloOptions{points, 1});
  if (name == "unscented")
    return std::make_shared<uq::UnscentedBackend>();
  unknown("control.backend", name, {"mpcm", "monte-carlo", "unscented"});
}

void ControlSettings::validate(const sim::Scenario& scenario) const {
  if (look_ahead_steps < 0 || look_ahead_steps > 10000)
    throw InvalidArgument("control.look_ahead_steps", std::to_string(look_ahead_steps),
                          "must be in [0, 10000]");
  if (!(discount > 0.0 && discount <= 1.0))
    throw InvalidArgument("control.discount", to_text(discount), "must be in (0, 1]");
  require_non_negative("control.learning_duration_s", learning_duration_s);
  if (control_phase_fit != "frozen" && control_phase_fit != "with-gps")
    unknown("control.control_phase_fit", control_phase_fit, {"frozen", "with-gps"});
  if (window_policy != "held" && window_policy != "track")
    unknown("control.window_policy", window_policy, {"held", "track"});
  if (environment_parameters != "learned" && environment_parameters != "true")
    unknown("control.environment_parameters", environment_parameters, {"learned", "true"});
  if (remote_antenna != "optimum" && remote_antenna != "sent-aim")
    unknown("control.remote_antenna", remote_antenna, {"optimum", "sent-aim"});
  require_non_negative("control.gain_min_prior_sd_db", gain_min_prior_sd_db);
  control::SequentialLobing{.amplitude_rad = lobe_amplitude_rad, .bearing_sigmas = lobe_bearing_sigmas}
      .validate("control.lobe_");  // names control.lobe_amplitude_rad, control.lobe_bearing_sigmas
  control::RemoteSearchOptions{.spread_sigmas = search_spread_sigmas, .floor_m = search_floor_m}.validate(
      "control.search_");  // names control.search_spread_sigmas, control.search_floor_m
  make_fitter(fitter, learning::FitSetup{}, ceres_window, gain_min_prior_sd_db);
  make_optimizer(optimizer);
  make_backend(backend, backend_points);
  if (covariance_mixing != "paper" && covariance_mixing != "moment-matched")
    unknown("control.covariance_mixing", covariance_mixing, {"paper", "moment-matched"});
  if (branch_weighting != "prior" && branch_weighting != "posterior")
    unknown("control.branch_weighting", branch_weighting, {"prior", "posterior"});
  if (ceres_window < 3)
    throw InvalidArgument("control.ceres_window", std::to_string(ceres_window), "must be >= 3");
  // The probing sweep's and the opening lobes' keys are checked here, under the same names.
  for (int uav = 0; uav < sim::kUavCount; ++uav)
    for (const auto mode : {estimation::MeasurementMode::kFused, estimation::MeasurementMode::kRssi})
      learned_options(*this, scenario, uav, mode).validate("control.");
  if (metrics_from_step < 0)
    throw InvalidArgument("control.metrics_from_step", std::to_string(metrics_from_step), "must be >= 0");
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
  options.keep_learning_with_gps = settings.control_phase_fit == "with-gps";
  options.learn_environment = settings.environment_parameters == "learned";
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
  options.value.window_policy =
      settings.window_policy == "track" ? control::WindowPolicy::kTrackOptimum : control::WindowPolicy::kHeld;
  options.value.motor_limit_radps = own.antenna_max_rate_radps;
  options.value.backend = make_backend(settings.backend, settings.backend_points);
  estimation::SwitchingEstimatorOptions& estimator = options.remote_estimator;
  estimator.mobility = remote.mobility;
  estimator.step_s = scenario.step_s;
  estimator.backend = options.value.backend;
  estimator.gps_noise_std_m = remote.gps.noise_std_m;
  estimator.covariance_mixing = settings.covariance_mixing == "paper"
                                    ? estimation::CovarianceMixing::kPaper
                                    : estimation::CovarianceMixing::kMomentMatched;
  estimator.branch_weighting = settings.branch_weighting == "prior" ? estimation::BranchWeighting::kPrior
                                                                    : estimation::BranchWeighting::kPosterior;
  // The particle filter where GPS can be missing after learning: it changes nothing with GPS on every step
  // (learned-fused - oracle -0.79 +- 0.03 dB either way, 200 paired) and costs 0.50 ms a step at 2000
  // particles, RSSI only, against 17 us for the MPCM-UKF (bench_estimation_particle_filter).
  bool denied_windows = false;
  for (const sim::UavConfig& uav : scenario.uavs)
    denied_windows = denied_windows || !uav.gps.denied_windows.empty();
  if (mode == estimation::MeasurementMode::kRssi || denied_windows)
    options.particle_filter_particles = settings.particle_filter_particles;
  options.use_remote_antenna_aim = settings.remote_antenna == "sent-aim";
  options.local_filter.step_s = scenario.step_s;
  options.local_filter.gps_noise_std_m = own.gps.noise_std_m;
  return options;
}

std::vector<sim::ExperimentArm> table2_arms(const ControlSettings& settings) {
  const auto learned = [settings](estimation::MeasurementMode mode) {
    return [settings, mode](const sim::Scenario& scenario,
                            int uav) -> std::unique_ptr<control::AntennaController> {
      return std::make_unique<control::LearnedController>(
          learned_options(settings, scenario, uav, mode),
          make_fitter(settings.fitter, fit_setup(scenario, uav, settings.environment_parameters == "true"),
                      settings.ceres_window, settings.gain_min_prior_sd_db),
          make_optimizer(settings.optimizer));
    };
  };
  return {
      {"oracle",
       [](const sim::Scenario& scenario, int uav) -> std::unique_ptr<control::AntennaController> {
         return std::make_unique<control::OracleController>(
             scenario.uavs[static_cast<std::size_t>(uav)].antenna.environment_shift_rad);
       }},
      {"learned-rssi", learned(estimation::MeasurementMode::kRssi)},
      {"learned-fused", learned(estimation::MeasurementMode::kFused)},
      {"gps-alignment",
       [](const sim::Scenario&, int) -> std::unique_ptr<control::AntennaController> {
         return std::make_unique<control::GpsAlignmentController>();
       }},
  };
}

}  // namespace acda::app
