#pragma once
// The settings of the learned controllers (the [control] table of a config file), in two named presets:
// acda's recommended settings (the defaults) and the paper's method as printed (with the corrections of
// the paper's notes). The controller's options are built from them and the scenario (learned_options), so
// that the step length, the motor limits and the remote's mobility are given once, by the scenario. The
// fitter, the policy optimiser and the uncertainty backend are named, and made from their registries.
#include <memory>
#include <string>
#include <vector>

#include "acda/choice.hpp"
#include "acda/control/learned_controller.hpp"
#include "acda/control/policy_optimizer.hpp"
#include "acda/learning/fitter_registry.hpp"
#include "acda/sim/scenario.hpp"
#include "acda/uq/point_set.hpp"

namespace acda::studies {

/// Whether a learned controller keeps fitting after the learning phase.
enum class ControlPhaseFit {
  kFrozen,   ///< the paper: the model is fixed after the learning phase
  kWithGps,  ///< refit on the sliding window on every control-phase step with GPS
};
/// Where a learned controller's environment parameters come from.
enum class EnvironmentSource {
  kLearned,  ///< the paper: fitted online
  kTrue,     ///< an ablation: its own antenna's true G_max, G_min and theta_env, nothing fitted
};
/// Where the remote estimators' RSSI update puts the remote antenna.
enum class RemoteAntennaPlacement {
  kOptimum,  ///< the paper: on its optimum
  kSentAim,  ///< along the aim the remote sends over the link each step
};

}  // namespace acda::studies

template <>
/// The names of ControlPhaseFit's forms, as a config writes them.
struct acda::ChoiceNames<acda::studies::ControlPhaseFit> {
  /// The enum.
  using Fit = acda::studies::ControlPhaseFit;
  /// Each form with its name.
  static constexpr std::pair<Fit, std::string_view> entries[] = {{Fit::kFrozen, "frozen"},
                                                                 {Fit::kWithGps, "with-gps"}};
};
template <>
/// The names of EnvironmentSource's forms, as a config writes them.
struct acda::ChoiceNames<acda::studies::EnvironmentSource> {
  /// The enum.
  using Source = acda::studies::EnvironmentSource;
  /// Each form with its name.
  static constexpr std::pair<Source, std::string_view> entries[] = {{Source::kLearned, "learned"},
                                                                    {Source::kTrue, "true"}};
};
template <>
/// The names of RemoteAntennaPlacement's forms, as a config writes them.
struct acda::ChoiceNames<acda::studies::RemoteAntennaPlacement> {
  /// The enum.
  using Placement = acda::studies::RemoteAntennaPlacement;
  /// Each form with its name.
  static constexpr std::pair<Placement, std::string_view> entries[] = {{Placement::kOptimum, "optimum"},
                                                                       {Placement::kSentAim, "sent-aim"}};
};

namespace acda::studies {

/// The named presets of ControlSettings.
enum class ControlPreset {
  kRecommended,  ///< acda's settings: the defaults of ControlSettings
  kPaper,        ///< the paper's method as printed: Newton on three samples, eq. (24), prior weights, ...
};

}  // namespace acda::studies

template <>
/// The names of ControlPreset's forms, as a config writes them.
struct acda::ChoiceNames<acda::studies::ControlPreset> {
  /// The enum.
  using Preset = acda::studies::ControlPreset;
  /// Each form with its name.
  static constexpr std::pair<Preset, std::string_view> entries[] = {{Preset::kRecommended, "recommended"},
                                                                    {Preset::kPaper, "paper"}};
};

namespace acda::studies {

/// The [control] table of the config file. Default-constructed: the recommended preset.
struct ControlSettings {
  /// The preset the other fields started from (a config file's `control.preset`, read before its other keys).
  ControlPreset preset = ControlPreset::kRecommended;
  // The defaults are acda's recommended settings; what was measured to choose them is in
  // papers/liu2020/FINDINGS.md.
  std::string fitter = "ceres";         ///< a registered fitter (acda list fitters)
  std::string optimizer = "LN_BOBYQA";  ///< a registered policy optimiser (acda list optimizers)
  std::string backend = "mpcm";         ///< a registered uncertainty backend: the remote's new maneuver
  int backend_points = 3;               ///< the backend's size: mpcm points per input, monte-carlo samples
  int look_ahead_steps = 5;             ///< N of eq. (25), [0, 10000]
  double discount = 0.9;                ///< alpha of eq. (25), (0, 1]
  /// The own antenna over the window after the first step: held (eq. 25 as written, u held) or track (a
  /// rollout: then towards the predicted optimum at the motor limit; control::WindowPolicy).
  control::WindowPolicy window_policy = control::WindowPolicy::kTrackOptimum;
  double learning_duration_s = 15.0;  ///< the learning phase (GPS available, Section III-A), >= 0
  double probe_amplitude_rad = 0.0;   ///< probing sweep of the learning phase (0: off)
  double probe_period_s = 7.0;        ///< the probing sweep's period (s), > 0
  /// Opening lobes (beyond the paper): the first opening_lobe_steps commands of the learning phase point
  /// the antenna opening_lobe_amplitude_rad (in [0, pi/2)) either side of the derived optimum, UAV 1 + - + -,
  /// UAV 2 + + - -, so that the first samples tell the fitter theta_env's sign (0 steps: off).
  int opening_lobe_steps = 4;
  double opening_lobe_amplitude_rad = 0.2;  ///< rad, in [0, pi/2)
  /// frozen (the paper: the model is fixed after the learning phase) or with-gps (refit on the sliding
  /// window on every control-phase step with GPS).
  ControlPhaseFit control_phase_fit = ControlPhaseFit::kWithGps;
  /// learned (the paper: fitted online) or true (an ablation: each learned controller is given its own
  /// antenna's true G_max, G_min and theta_env and fits nothing, so Table II shows what learning costs).
  EnvironmentSource environment_parameters = EnvironmentSource::kLearned;
  /// Fitters that take a prior (Ceres): sd (dB, >= 0) of a prior on G_min at the datasheet's -10 dBi (0:
  /// none).
  double gain_min_prior_sd_db = 3.0;
  /// Sequential lobing (control/lobing.hpp) on control steps without GPS, rad in [0, pi/2): UAV 1 + - + -,
  /// UAV 2 + + - - (0: the paper's policy), scaled down to lobe_bearing_sigmas standard deviations of the
  /// estimate's bearing.
  double lobe_amplitude_rad = 0.2;
  double lobe_bearing_sigmas = 3.0;  ///< >= 0 (0: always lobe_amplitude_rad)
  /// The search for a lost remote on control steps without GPS (control/remote_search.hpp): it starts when
  /// the estimate moves further in a step than the remote can fly by more than max(search_floor_m,
  /// search_spread_sigmas x its position spread); 0: no search.
  double search_spread_sigmas = 4.0;
  double search_floor_m = 60.0;  ///< > 0
  /// > 0 (beyond the paper): a particle filter of this many particles tracks the remote beside the
  /// MPCM-UKF and its estimate drives the control phase (0: the MPCM-UKF, the paper's), for the controllers
  /// that may lack GPS after learning: learned-rssi, and learned-fused when the scenario has GPS-denied
  /// windows.
  int particle_filter_particles = 2000;
  /// The remote's antenna in the remote estimators' RSSI update: optimum (the paper: on its optimum) or
  /// sent-aim (along the aim the remote sends over the link each step, its heading less its learned
  /// theta_env).
  RemoteAntennaPlacement remote_antenna = RemoteAntennaPlacement::kSentAim;
  /// paper (eq. 24) or moment-matched
  estimation::CovarianceMixing covariance_mixing = estimation::CovarianceMixing::kMomentMatched;
  /// prior (the paper) or posterior
  estimation::BranchWeighting branch_weighting = estimation::BranchWeighting::kPosterior;
  int ceres_window = 20;      ///< samples of a sliding-window fitter (Ceres), >= 3
  int metrics_from_step = 0;  ///< Table II averages steps [from, K)
  /// Throws InvalidArgument naming "control.<field>" (names checked by making each once from its registry,
  /// so the solver back-ends must be registered: acda::solvers::register_solvers(); the controller's options
  /// by validating them for `scenario`).
  void validate(const sim::Scenario& scenario) const;
};

/// Table II's window [control.metrics_from_step, K) of `scenario`'s K steps holds a step. Throws
/// InvalidArgument naming the key, the steps, duration_s and step_s.
void require_metrics_window(const ControlSettings& settings, const sim::Scenario& scenario);

/// A learned controller flying `scenario` reaches its control phase: control.learning_duration_s is at most
/// the last step's time. Throws InvalidArgument naming the key and duration_s.
void require_control_phase(const ControlSettings& settings, const sim::Scenario& scenario);

/// The settings of `preset`.
ControlSettings control_preset(ControlPreset preset);

/// What the settings' fitter is made with: `setup`, the Ceres window and the prior on G_min.
learning::FitterRequest fitter_request(const ControlSettings& settings, const learning::FitSetup& setup);
/// The settings' uncertainty backend of the remote's new maneuver, from the backend registry.
std::shared_ptr<const uq::PointSetBackend> maneuver_backend(const ControlSettings& settings);

/// The fitter's setup for UAV `uav` of `scenario`: its radio, its antenna's shape, the remote antenna of
/// the same type, the paper's bounds, the datasheet pattern as the first guess (with `true_guess`: the
/// UAV's true environment parameters instead).
learning::FitSetup fit_setup(const sim::Scenario& scenario, int uav, bool true_guess = false);

/// The learned controller's options for UAV `uav` of `scenario` in `mode` (kRssi or kFused after learning).
control::LearnedControllerOptions learned_options(const ControlSettings& settings,
                                                  const sim::Scenario& scenario, int uav,
                                                  estimation::MeasurementMode mode);

}  // namespace acda::studies
