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
struct acda::ChoiceNames<acda::studies::ControlPhaseFit> {
  using Fit = acda::studies::ControlPhaseFit;
  static constexpr std::pair<Fit, std::string_view> entries[] = {{Fit::kFrozen, "frozen"},
                                                                 {Fit::kWithGps, "with-gps"}};
};
template <>
struct acda::ChoiceNames<acda::studies::EnvironmentSource> {
  using Source = acda::studies::EnvironmentSource;
  static constexpr std::pair<Source, std::string_view> entries[] = {{Source::kLearned, "learned"},
                                                                    {Source::kTrue, "true"}};
};
template <>
struct acda::ChoiceNames<acda::studies::RemoteAntennaPlacement> {
  using Placement = acda::studies::RemoteAntennaPlacement;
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
struct acda::ChoiceNames<acda::studies::ControlPreset> {
  using Preset = acda::studies::ControlPreset;
  static constexpr std::pair<Preset, std::string_view> entries[] = {{Preset::kRecommended, "recommended"},
                                                                    {Preset::kPaper, "paper"}};
};

namespace acda::studies {

/// The [control] table of the config file. Default-constructed: the recommended preset.
struct ControlSettings {
  /// The preset the other fields started from (a config file's `control.preset`, read before its other keys).
  ControlPreset preset = ControlPreset::kRecommended;
  /// newton, ceres, ceres-huber, ceres-cauchy. Default ceres: over 50 realisations the paper's three-sample
  /// Newton fit ends the learning phase 0.32 rad off theta_env on average (its fits jump between the bounds
  /// under 2 dB RSSI noise), Ceres on a 20-sample window 0.13 rad.
  std::string fitter = "ceres";
  std::string optimizer = "LN_BOBYQA";  ///< an NLopt algorithm name, golden_section, dense_grid
  std::string backend = "mpcm";         ///< mpcm, monte-carlo, unscented: the remote's new maneuver
  int backend_points = 3;               ///< mpcm: points per input; monte-carlo: samples
  int look_ahead_steps = 5;             ///< N of eq. (25)
  double discount = 0.9;                ///< alpha of eq. (25)
  /// The own antenna over the window after the first step: held (eq. 25 as written, u held) or track (a
  /// rollout: then towards the predicted optimum at the motor limit; control::WindowPolicy). Default
  /// track: over 200 paired realisations learned-fused - oracle -1.05 +- 0.05 dB against -1.47 +- 0.12
  /// held (a held rate is stuck on the back lobe after some close passes: -16 dB on such a seed).
  control::WindowPolicy window_policy = control::WindowPolicy::kTrackOptimum;
  double learning_duration_s = 15.0;  ///< the learning phase (GPS available, Section III-A)
  double probe_amplitude_rad = 0.0;   ///< probing sweep of the learning phase (0: off)
  double probe_period_s = 7.0;
  /// Opening lobes (beyond the paper): the first opening_lobe_steps commands of the learning phase point
  /// the antenna opening_lobe_amplitude_rad (in [0, pi/2)) either side of the derived optimum, UAV 1 + - + -,
  /// UAV 2 + + - -, so that the first samples tell the fitter theta_env's sign (0 steps: off). Default 4 x
  /// 0.2 rad: over 200 paired realisations learned-fused - oracle -0.67 +- 0.02 dB against -1.05 +- 0.05.
  int opening_lobe_steps = 4;
  double opening_lobe_amplitude_rad = 0.2;
  /// frozen (the paper: the model is fixed after the learning phase) or with-gps (refit on the sliding
  /// window on every control-phase step with GPS: learned-fused). Default with-gps: over 200 paired
  /// realisations learned-fused gains 0.21 +- 0.04 dB (learned-rssi, GPS-denied, is unchanged).
  ControlPhaseFit control_phase_fit = ControlPhaseFit::kWithGps;
  /// learned (the paper: fitted online) or true (an ablation: each learned controller is given its own
  /// antenna's true G_max, G_min and theta_env and fits nothing, so Table II shows what learning costs).
  /// Over 200 paired realisations learned-fused - oracle is -0.79 +- 0.03 dB learned, -0.12 +- 0.01 true.
  EnvironmentSource environment_parameters = EnvironmentSource::kLearned;
  /// ceres: sd (dB) of a prior on G_min at the datasheet's -10 dBi (0: none). Default 3: G_min stays near
  /// -10 instead of on its -40 bound, theta_env ends less biased; +0.16 +- 0.05 dB for learned-fused over
  /// 200 paired realisations (on top of with-gps); sd 1 or 6 dB does the same.
  double gain_min_prior_sd_db = 3.0;
  /// Sequential lobing (control/lobing.hpp) on control steps without GPS, rad in [0, pi/2): UAV 1 + - + -,
  /// UAV 2 + + - - (0: the paper's policy). Default 0.2, scaled down to 3 standard deviations of the
  /// estimate's bearing (lobe_bearing_sigmas). Over 200 paired realisations with the held window policy,
  /// learned-rssi - GPS alignment (dB) with no lobing / fixed 0.2 rad / these defaults: 40 m apart -3.79 /
  /// -2.04 / -2.03, 200 m -2.12 / -0.37 / -0.25, 1 km +0.74 / +0.13 / +0.65. One code on both UAVs loses most
  /// of the gain.
  double lobe_amplitude_rad = 0.2;
  double lobe_bearing_sigmas = 3.0;  ///< >= 0 (0: always lobe_amplitude_rad)
  /// The search for a lost remote on control steps without GPS (control/remote_search.hpp): it starts when
  /// the estimate moves further in a step than the remote can fly by more than max(search_floor_m,
  /// search_spread_sigmas x its position spread); 0: no search. Default 4 and 60 m: over 20 day-long
  /// flights learned-rssi - GPS alignment -2.71 dB on average against -8.60 without (3 flights of 20 end
  /// far below GPS alignment against 5); Table II unchanged (-0.01 +- 0.07 dB, 200 paired).
  double search_spread_sigmas = 4.0;
  double search_floor_m = 60.0;  ///< > 0
  /// Both beyond the paper, and won together: learned-rssi - GPS alignment over 1000 fresh paired
  /// realisations (seeds 5001-6000) +0.72 +- 0.04 dB with these defaults, -0.65 +- 0.12 with 0 and optimum;
  /// the particle filter alone (10^4) -0.03 +- 0.10, sent-aim alone (UKF, seeds 1-200) -0.49 +- 0.25.
  /// > 0: a particle filter of this many particles tracks the remote beside the MPCM-UKF and its estimate
  /// drives the control phase (0: the MPCM-UKF, the paper's), for the controllers that may lack GPS after
  /// learning: learned-rssi, and learned-fused when the scenario has GPS-denied windows.
  int particle_filter_particles = 2000;
  /// The remote's antenna in the remote estimators' RSSI update: optimum (the paper: on its optimum) or
  /// sent-aim (along the aim the remote sends over the link each step, its heading less its learned
  /// theta_env).
  RemoteAntennaPlacement remote_antenna = RemoteAntennaPlacement::kSentAim;
  /// paper (eq. 24) or moment-matched
  estimation::CovarianceMixing covariance_mixing = estimation::CovarianceMixing::kMomentMatched;
  /// prior (the paper) or posterior
  estimation::BranchWeighting branch_weighting = estimation::BranchWeighting::kPosterior;
  int ceres_window = 20;      ///< samples of the Ceres sliding window
  int metrics_from_step = 0;  ///< Table II averages steps [from, K)
  /// Throws InvalidArgument naming "control.<field>" (names checked by making each once from its registry,
  /// so the solver back-ends must be registered: acda::solvers::register_solvers(); the controller's options
  /// by validating them for `scenario`).
  void validate(const sim::Scenario& scenario) const;
};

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
