#pragma once
// The paper's controller (Section III): RSSI-model learning, remote-state estimation and policy iteration on
// the value function of eq. (25), all on one UAV's own observations (decentralised: its input holds no
// truth). The paper's sequence within one realisation:
//   learning phase (t < learning_duration_s, Section III-A): GPS is used; the own state comes from the local
//     UKF (own GPS + known maneuver), the remote's from the remote tracker on its GPS; every step feeds the
//     environment learner a sample (estimated positions, own antenna heading, measured RSSI) and the policy
//     uses the model learned so far (eq. 26's z_{j,R});
//   control phase (Section III-B): the learned model is frozen and also drives the remote tracker's RSSI
//     measurement: `fused` uses GPS and RSSI, `rssi` is GPS-denied (own GPS and the remote's ignored: the own
//     state is dead-reckoned from the known maneuver, the remote's tracked from RSSI alone).
//     `keep_learning_with_gps` keeps feeding the fitter on every control step with both GPS fixes (so
//     `fused`, not `rssi`): the policy then uses the model refitted on the sliding window, while the remote
//     tracker's RSSI measurement keeps the model frozen at the end of the learning phase.
// GPS-denied windows of the scenario remove GPS from the observations whatever the phase.
//
// One step (command) is a composition of parts with their own interfaces: the local filter and the remote
// tracker (remote_tracker.hpp: the MPCM-UKF, or any estimator, and the hand-over to another from the
// control phase on), the environment learner (environment_learner.hpp: the fitter and when it is fed), the
// search for a lost remote (remote_search.hpp), the excitation (excitation.hpp: probing sweep, opening
// lobes, sequential lobing) and the policy improver (policy_improver.hpp).
//
// Default-constructed options are the paper's controller, every addition of acda off; acda's recommended
// settings, for a scenario and a UAV, are studies::learned_options of studies::ControlSettings (their one
// home). Beyond the paper:
//   `particle_filter_particles` > 0: the default tracker hands over to a particle filter from the control
//     phase on (estimation/particle_filter.hpp);
//   `use_remote_antenna_aim`: the RSSI update takes the remote antenna along the aim the remote sends over
//     the link (antenna_aim_rad: its heading less its learned theta_env) instead of on its optimum;
//   `lobing` (lobing.hpp): on control-phase steps without both GPS fixes (all of them for `rssi`), the
//     antenna points at the optimum predicted for the next step (PreparedValue::optimal_heading_next_rad)
//     plus the lobe's offset instead of the policy's maximiser, so that the RSSI carries the bearing;
//   `probe_amplitude_rad` > 0: during the learning phase the policy maximises the value of pointing
//     amplitude * sin(2 pi t / period) off the predicted optimum, to excite theta_env and G_min
//     (learning/rssi_model.hpp: an antenna held on its optimum excites them little);
//   `opening_lobe_steps` > 0: the first commands of the learning phase are lobes in `lobing.code` (AF is
//     even, so samples from an antenna on the line of sight fit +theta_env and -theta_env alike; lobes in
//     the two UAVs' orthogonal codes tell the sign).
// What each of these measures to is in papers/liu2020/FINDINGS.md.
//
// The fitter and the policy optimiser are handed in (solvers/ implement them), and the remote tracker may
// be; each controller owns its own, so controllers of different realisations share no mutable state.
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "acda/control/antenna_controller.hpp"
#include "acda/control/environment_learner.hpp"
#include "acda/control/excitation.hpp"
#include "acda/control/lobing.hpp"
#include "acda/control/policy_improver.hpp"
#include "acda/control/remote_search.hpp"
#include "acda/control/remote_tracker.hpp"
#include "acda/control/value_function.hpp"
#include "acda/estimation/local_filter.hpp"
#include "acda/estimation/switching_estimator.hpp"
#include "acda/learning/environment_fitter.hpp"

namespace acda::control {

/// The options of a LearnedController. Default-constructed: the paper's controller, every addition of acda
/// off (acda's recommended settings: studies::ControlSettings).
struct LearnedControllerOptions {
  /// What the remote estimator uses after the learning phase: kFused (RL-fusion) or kRssi (RL-RSSI,
  /// GPS-denied). kGps is allowed (GPS only, no RSSI in the estimate).
  estimation::MeasurementMode mode_after_learning = estimation::MeasurementMode::kFused;
  double learning_duration_s = 15.0;  ///< >= 0; the first third of Table II's 45 s.
  double probe_amplitude_rad = 0.0;   ///< >= 0, < pi/2; the probing sweep of the learning phase.
  double probe_period_s = 7.0;        ///< > 0.
  /// >= 0: the first this many commands of the learning phase (held steps not counted) point the antenna
  /// `opening_lobe_amplitude_rad` (in [0, pi/2)) either side of the derived optimum, in `lobing.code`
  /// (not when `learn_environment` is false: there is nothing for them to tell).
  int opening_lobe_steps = 0;
  double opening_lobe_amplitude_rad = 0.0;  ///< rad, in [0, pi/2): the opening lobes' offset.
  bool keep_learning_with_gps = false;      ///< fit on control-phase steps with both GPS fixes too.
  /// false: nothing is fitted, the fitter's first guess is the model throughout (an ablation: given the true
  /// parameters as that guess, the controller shows what learning them costs).
  bool learn_environment = true;
  double rate_limit_radps = 1.5707963267948966;  ///< the motor limit, the policy search's range, > 0.
  double rssi_noise_std_db = 2.0;                ///< assumed by the remote estimator's RSSI update, > 0.
  SequentialLobing lobing;                       ///< off by default (amplitude 0).
  RemoteSearchOptions search;                    ///< off by default (spread_sigmas 0).
  ValueFunctionOptions value;                    ///< the value function of eq. (25).
  PolicyIterationOptions policy_iteration;       ///< policy iteration at each step (eqs. 26-27).
  /// The remote estimator (its `mobility` holds the remote's pdfs; `rssi` is replaced by the learned model).
  estimation::SwitchingEstimatorOptions remote_estimator;
  /// Beyond the paper: > 0: the default tracker's particle filter of this many particles, fed beside the
  /// MPCM-UKF from the first fix on and tracking from the control phase on (default_remote_tracker). 0:
  /// the MPCM-UKF alone (the paper).
  int particle_filter_particles = 0;
  std::uint64_t particle_filter_seed = 1;  ///< the particle filter's seed, used at every initialisation.
  /// Beyond the paper: the remote estimators' RSSI update takes the remote antenna along the aim the remote
  /// sends over the link (ControllerInput::remote_antenna_aim_rad), when it sends one, instead of on its
  /// optimum. false: on its optimum, as the paper (which has no such message).
  bool use_remote_antenna_aim = false;
  estimation::LocalFilterOptions local_filter;  ///< the local UAV's own filter.
  /// Throws InvalidArgument naming the field and its range.
  void validate(const std::string& prefix = "controller.") const;
  /// The probing, opening-lobe and lobing fields.
  ExcitationOptions excitation() const;
};

/// One step of a learned controller, for Figs. 5, 6 and 8.
struct LearnedControlStep {
  int step = 0;              ///< k.
  double time_s = 0.0;       ///< t_k (s).
  bool learning = true;      ///< in the learning phase.
  bool initialized = false;  ///< the estimators had their two first fixes (else the command holds).
  /// The own GPS fix was usable at this step (allowed in this phase and mode, finite).
  bool gps_used = false;
  learning::EnvironmentParameters parameters;  ///< the learned model after this step's update.
  /// What this step's fitter update did.
  learning::FitTermination fit = learning::FitTermination::waiting_for_samples;
  /// The local filter's estimate of the own state.
  model::UavState local_estimate = model::UavState::Zero();
  model::UavState remote_estimate = model::UavState::Zero();  ///< the tracked estimate of the remote state.
  double derived_optimal_heading_rad = 0.0;  ///< gamma at step k from the estimates and the learned shift.
  /// A lobed step's centre: gamma predicted for step k + 1, when the command has brought the antenna there
  /// (NaN on the policy's steps).
  double lobe_centre_rad = std::numeric_limits<double>::quiet_NaN();
  double commanded_rate_radps = 0.0;  ///< the command sent out (rad/s).
  /// How this step's policy iteration ended.
  PolicyIterationTermination policy = PolicyIterationTermination::converged;
  int policy_iterations = 0;  ///< its improvements.
  int value_evaluations = 0;  ///< its evaluations of V.
};

/// The counts of a LearnedController since reset().
struct LearnedControllerTotals {
  long steps = 0;       ///< inputs seen.
  long held_steps = 0;  ///< not yet initialised, a non-finite or stale input: the world heading held.
  long non_finite_commands = 0;   ///< replaced by the hold command.
  long policy_not_converged = 0;  ///< steps whose policy iteration hit its cap.
  long optimizer_failures = 0;    ///< improvements whose optimiser reported failure.
  long stale_inputs = 0;  ///< time_s not after the previous input's (duplicated, out of order) or NaN: held.
  long lobed_commands = 0;          ///< commands of the sequential lobing (not the policy's).
  long opening_lobed_commands = 0;  ///< commands of the learning phase's opening lobes.
  long search_commands = 0;         ///< commands of the search for a lost remote (remote_search.hpp).
  long searches = 0;  ///< its scans, each ending with the estimate put on the strongest heading.
};

/// The tracker the options describe: the MPCM-UKF of `remote_estimator`, handing over to a particle
/// filter of `particle_filter_particles` from the control phase on when that is > 0 (the remote's true
/// random-switching model from `remote_estimator.mobility`, the same GPS model, the learned RSSI model, its
/// generator seeded with `particle_filter_seed` at every initialisation). Throws acda::InvalidArgument
/// naming the field when the options are out of range.
RemoteTracker default_remote_tracker(const LearnedControllerOptions& options);

/// The paper's controller (Section III): RSSI-model learning, remote-state estimation and policy iteration
/// on the value function of eq. (25), all on this UAV's own observations; a learning phase, then a control
/// phase (see the header's comment). Owns its fitter, optimiser and tracker: controllers share no state.
class LearnedController final : public AntennaController {
 public:
  /// Validates `options`; `fitter` and `optimizer` must not be null. The value function's RSSI model is the
  /// fitter's (`fitter->setup().model`), its remote mobility `options.remote_estimator.mobility`; the remote
  /// tracker default_remote_tracker(options).
  LearnedController(LearnedControllerOptions options, std::unique_ptr<learning::EnvironmentFitter> fitter,
                    std::unique_ptr<PolicyOptimizer> optimizer);
  /// As above with `tracker` for the remote (its estimators' own options, not `options.remote_estimator`,
  /// say how they estimate; the value function still takes the remote's mobility from the options).
  LearnedController(LearnedControllerOptions options, std::unique_ptr<learning::EnvironmentFitter> fitter,
                    std::unique_ptr<PolicyOptimizer> optimizer, RemoteTracker tracker);
  ~LearnedController() override;

  std::string name() const override;  ///< "learned-fused", "learned-rssi", "learned-gps".
  void reset() override;
  double command(const ControllerInput& input) override;
  /// The heading less the learned theta_env.
  double antenna_aim_rad(double antenna_heading_rad) const override;

  /// One record per command since reset().
  const std::vector<LearnedControlStep>& trace() const { return trace_; }
  /// The counts since reset() (the opening lobes' from the excitation, which keeps them).
  LearnedControllerTotals totals() const;
  /// The environment fitter.
  const learning::EnvironmentFitter& fitter() const { return learner_.fitter(); }
  /// The local UAV's own filter.
  const estimation::LocalUavFilter& local_filter() const { return local_; }
  /// The remote tracker (its estimators and the hand-over).
  const RemoteTracker& tracker() const { return tracker_; }
  /// The estimator whose estimate the controller uses now (tracker().tracking()).
  const estimation::RemoteEstimator& tracking_estimator() const { return tracker_.tracking(); }
  /// The value function of eq. (25) with the learned model.
  const LookAheadValueFunction& value_function() const { return value_; }

 private:
  struct Fix {
    Eigen::Vector2d own_m, remote_m;
    model::Maneuver own_maneuver;
  };
  /// Steps the local filter and the remote tracker (initialises them on the second of two consecutive
  /// fixes); false while they are not initialised.
  bool track(const std::optional<Eigen::Vector2d>& own_gps, const std::optional<Eigen::Vector2d>& remote_gps,
             const ControllerInput& input, LearnedControlStep& record);
  bool initialize(const std::optional<Eigen::Vector2d>& own_gps,
                  const std::optional<Eigen::Vector2d>& remote_gps, const ControllerInput& input);
  void start_control_phase();
  /// This step's observation for an estimator whose last estimate is `remote` moving by `maneuver`.
  estimation::RemoteObservation observation(const std::optional<Eigen::Vector2d>& remote_gps,
                                            const ControllerInput& input, const model::UavState& remote,
                                            const model::Maneuver& maneuver) const;
  /// The search's command on a GPS-denied control step (nullopt: none this step); a finished scan moves
  /// the tracker's estimate.
  std::optional<double> search_command(const ControllerInput& input, LearnedControlStep& record);
  /// The command that turns the antenna to the lobe's offset off the optimum predicted for the next step,
  /// or held if it is not finite.
  double lobed_command(const ControllerInput& input, const PreparedValue& value, const Lobe& lobe,
                       LearnedControlStep& record);
  double policy_command(const ControllerInput& input, const PreparedValue& value, LearnedControlStep& record);
  /// Sends `rate_radps` out: recorded, traced, the policy's next warm start.
  double issue(double rate_radps, LearnedControlStep& record);
  double hold(const ControllerInput& input, LearnedControlStep& record);

  LearnedControllerOptions options_;
  EnvironmentLearner learner_;
  PolicyImprover improver_;
  LookAheadValueFunction value_;
  estimation::LocalUavFilter local_;
  RemoteTracker tracker_;
  Excitation excitation_;
  RemoteSearch search_;
  std::optional<Fix> first_fix_;
  bool initialized_ = false, control_phase_ = false;
  model::Maneuver previous_own_maneuver_;
  std::optional<double> last_time_s_;  // of the last input accepted
  std::vector<LearnedControlStep> trace_;
  LearnedControllerTotals totals_;
};

}  // namespace acda::control
