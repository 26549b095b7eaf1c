#pragma once
// The paper's controller (Section III): RSSI-model learning, remote-state estimation and policy iteration on
// the value function of eq. (25), all on one UAV's own observations (decentralised: its input holds no
// truth). The paper's sequence within one realisation:
//   learning phase (t < learning_duration_s, Section III-A): GPS is used; the own state comes from the local
//     UKF (own GPS + known maneuver), the remote's from the MPCM-UKF on its GPS; every step feeds the fitter
//     a sample (estimated positions, own antenna heading, measured RSSI) and the policy uses the model
//     learned so far (eq. 26's z_{j,R});
//   control phase (Section III-B): the learned model is frozen and also drives the remote estimator's RSSI
//     measurement: `fused` uses GPS and RSSI, `rssi` is GPS-denied (own GPS and the remote's ignored: the own
//     state is dead-reckoned from the known maneuver, the remote's tracked from RSSI alone).
//     `keep_learning_with_gps` keeps feeding the fitter on every control step with both GPS fixes (so
//     `fused`, not `rssi`): the policy then uses the model refitted on the sliding window, while the remote
//     estimator's RSSI measurement keeps the model frozen at the end of the learning phase.
// GPS-denied windows of the scenario remove GPS from the observations whatever the phase.
// Default-constructed options are the paper's controller, every addition of acda off; acda's recommended
// settings, for a scenario and a UAV, are studies::learned_options of studies::ControlSettings (their one
// home). Beyond the paper: `particle_filter_particles` > 0
// runs a particle filter beside the MPCM-UKF whose estimate drives the control phase, and
// `use_remote_antenna_aim` puts the remote antenna, in the RSSI update, along the aim the remote sends over
// the link (antenna_aim_rad: its heading less its learned theta_env) instead of on its optimum. With the
// paper's tracker a GPS-denied pair loses each other together: one estimate drifts, its antenna swings off,
// the RSSI falls at both ends, and the other estimator reads the fall as distance; the aim explains the fall,
// the particle filter carries the multimodal belief a close pass leaves (README, Table II).
// `lobing` (control/lobing.hpp, beyond the paper): on control-phase steps without both GPS fixes (all of
// them for `rssi`), the command points the antenna at the derived optimum plus the lobe's offset instead of
// the policy's maximiser, so that the RSSI carries the bearing. The optimum is the one predicted for the
// next step, when the antenna gets there and the next RSSI is measured (PreparedValue::
// optimal_heading_next_rad; centred on the current one, the lobes lag a bearing that turns: over 200
// paired realisations learned-rssi - GPS alignment -1.68 +- 0.41 dB against -1.07 +- 0.31).
// Identifiability (learning/rssi_model.hpp): an antenna held at its estimated optimum excites theta_env and
// G_min little. `probe_amplitude_rad` > 0 adds a probing sweep during the learning phase: the policy
// maximises the value of pointing amplitude * sin(2 pi t / period) off the predicted optimum (off by
// default). `opening_lobe_steps` > 0 (beyond the paper) lobes the first commands of the learning phase
// instead, with the lobing's code: AF is even, so samples from an antenna on the line of sight fit
// +theta_env and -theta_env alike, and the fit's first sign, warm-started from then on, was wrong for a
// quarter of the antennas; lobes in the two UAVs' orthogonal codes tell the sign from the first samples.
// A probing sweep with one phase for both UAVs does not (README, Table II).
//
// The fitter and the policy optimiser are handed in (solvers/ implement them); each controller owns its
// own, so controllers of different realisations share no mutable state.
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "acda/control/antenna_controller.hpp"
#include "acda/control/lobing.hpp"
#include "acda/control/policy_iteration.hpp"
#include "acda/control/remote_search.hpp"
#include "acda/control/value_function.hpp"
#include "acda/estimation/local_filter.hpp"
#include "acda/estimation/remote_estimator.hpp"
#include "acda/estimation/switching_estimator.hpp"
#include "acda/learning/environment_fitter.hpp"

namespace acda::estimation {
class ParticleFilter;
}

namespace acda::control {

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
  double opening_lobe_amplitude_rad = 0.0;
  bool keep_learning_with_gps = false;  ///< fit on control-phase steps with both GPS fixes too.
  /// false: nothing is fitted, the fitter's first guess is the model throughout (an ablation: given the true
  /// parameters as that guess, the controller shows what learning them costs).
  bool learn_environment = true;
  double rate_limit_radps = 1.5707963267948966;  ///< the motor limit, the policy search's range, > 0.
  double rssi_noise_std_db = 2.0;                ///< assumed by the remote estimator's RSSI update, > 0.
  SequentialLobing lobing;                       ///< off by default (amplitude 0).
  RemoteSearchOptions search;                    ///< off by default (spread_sigmas 0).
  ValueFunctionOptions value;
  PolicyIterationOptions policy_iteration;
  /// The remote estimator (its `mobility` holds the remote's pdfs; `rssi` is replaced by the learned model).
  estimation::SwitchingEstimatorOptions remote_estimator;
  /// Beyond the paper: > 0 runs a bootstrap particle filter of this many particles beside the MPCM-UKF from
  /// the first fix on (estimation/particle_filter.hpp: the remote's true random-switching model from
  /// `remote_estimator.mobility`, the same GPS model, the learned RSSI model from the control phase on, its
  /// generator seeded with `particle_filter_seed` at every initialisation); from the control phase on its
  /// estimate, not the UKF's, is what the controller uses (and the UKF is no longer stepped). 0: the
  /// MPCM-UKF alone (the paper).
  int particle_filter_particles = 0;
  std::uint64_t particle_filter_seed = 1;
  /// Beyond the paper: the remote estimators' RSSI update takes the remote antenna along the aim the remote
  /// sends over the link (ControllerInput::remote_antenna_aim_rad), when it sends one, instead of on its
  /// optimum. false: on its optimum, as the paper (which has no such message).
  bool use_remote_antenna_aim = false;
  estimation::LocalFilterOptions local_filter;
  /// Throws InvalidArgument naming the field and its range.
  void validate(const std::string& prefix = "controller.") const;
};

/// One step of a learned controller, for Figs. 5, 6 and 8.
struct LearnedControlStep {
  int step = 0;
  double time_s = 0.0;
  bool learning = true;      ///< in the learning phase.
  bool initialized = false;  ///< the estimators had their two first fixes (else the command holds).
  bool gps_used = false;
  learning::EnvironmentParameters parameters;  ///< the learned model after this step's update.
  learning::FitTermination fit = learning::FitTermination::waiting_for_samples;
  model::UavState local_estimate = model::UavState::Zero();
  model::UavState remote_estimate = model::UavState::Zero();
  double derived_optimal_heading_rad = 0.0;  ///< gamma at step k from the estimates and the learned shift.
  /// A lobed step's centre: gamma predicted for step k + 1, when the command has brought the antenna there
  /// (NaN on the policy's steps).
  double lobe_centre_rad = std::numeric_limits<double>::quiet_NaN();
  double commanded_rate_radps = 0.0;
  PolicyIterationTermination policy = PolicyIterationTermination::converged;
  int policy_iterations = 0;
  int value_evaluations = 0;
};

struct LearnedControllerTotals {
  long steps = 0;
  long held_steps = 0;  ///< not yet initialised, a non-finite or stale input: the world heading held.
  long non_finite_commands = 0;   ///< replaced by the hold command.
  long policy_not_converged = 0;  ///< steps whose policy iteration hit its cap.
  long optimizer_failures = 0;
  long stale_inputs = 0;  ///< time_s not after the previous input's (duplicated, out of order) or NaN: held.
  long lobed_commands = 0;          ///< commands of the sequential lobing (not the policy's).
  long opening_lobed_commands = 0;  ///< commands of the learning phase's opening lobes.
  long search_commands = 0;         ///< commands of the search for a lost remote (remote_search.hpp).
  long searches = 0;  ///< its scans, each ending with the estimate put on the strongest heading.
};

class LearnedController final : public AntennaController {
 public:
  /// Validates `options`; `fitter` and `optimizer` must not be null. The value function's RSSI model is the
  /// fitter's (`fitter->setup().model`), its remote mobility `options.remote_estimator.mobility`.
  LearnedController(LearnedControllerOptions options, std::unique_ptr<learning::EnvironmentFitter> fitter,
                    std::unique_ptr<PolicyOptimizer> optimizer);
  ~LearnedController() override;

  std::string name() const override;  ///< "learned-fused", "learned-rssi", "learned-gps".
  void reset() override;
  double command(const ControllerInput& input) override;
  /// The heading less the learned theta_env.
  double antenna_aim_rad(double antenna_heading_rad) const override;

  const std::vector<LearnedControlStep>& trace() const { return trace_; }
  const LearnedControllerTotals& totals() const { return totals_; }
  const learning::EnvironmentFitter& fitter() const { return *fitter_; }
  const estimation::LocalUavFilter& local_filter() const { return local_; }
  /// The MPCM-UKF of the remote (the same one through both phases; it stops where the particle filter
  /// takes over).
  const estimation::RandomSwitchingEstimator& remote_estimator() const { return *remote_; }
  /// The estimator whose estimate the controller uses now: the particle filter from the control phase on
  /// when `particle_filter_particles` > 0, else the MPCM-UKF.
  const estimation::RemoteEstimator& tracking_estimator() const;
  const LookAheadValueFunction& value_function() const { return value_; }

 private:
  struct Fix {
    Eigen::Vector2d own_m, remote_m;
    model::Maneuver own_maneuver;
  };
  bool initialize(const std::optional<Eigen::Vector2d>& own_gps,
                  const std::optional<Eigen::Vector2d>& remote_gps, const ControllerInput& input);
  void start_control_phase();
  estimation::RemoteEstimator& mutable_tracking_estimator();
  /// The remote's maneuver by the tracking estimator: Remark 1's, or the particles' mean.
  model::Maneuver tracked_maneuver() const;
  /// This step's observation for an estimator whose last estimate is `remote` moving by `maneuver`.
  estimation::RemoteObservation observation(const std::optional<Eigen::Vector2d>& remote_gps,
                                            const ControllerInput& input, const model::UavState& remote,
                                            const model::Maneuver& maneuver) const;
  double hold(const ControllerInput& input, LearnedControlStep& record);
  /// The search's command on a GPS-denied control step (NaN: none); a finished scan moves the estimate.
  double search_command(const ControllerInput& input);
  /// The command that turns the antenna to `offset_rad` off the optimum predicted for the next step;
  /// counted in `commands`, or held if it is not finite.
  double lobed_command(const ControllerInput& input, const PreparedValue& value, double offset_rad,
                       long& commands, LearnedControlStep& record);
  /// The remote estimate put on `antenna_heading_rad` (less the learned shift) at the range the RSSI
  /// `rssi_dbm` implies with both antennas on their optimum, with a wide spread.
  void put_estimate_on(double antenna_heading_rad, double rssi_dbm);

  LearnedControllerOptions options_;
  std::unique_ptr<learning::EnvironmentFitter> fitter_;
  std::unique_ptr<PolicyOptimizer> optimizer_;
  LookAheadValueFunction value_;
  estimation::LocalUavFilter local_;
  std::unique_ptr<estimation::RandomSwitchingEstimator> remote_;
  std::unique_ptr<estimation::ParticleFilter> particle_filter_;  // null when the option is 0
  std::optional<Fix> first_fix_;
  bool initialized_ = false, control_phase_ = false;
  long lobed_commands_ = 0;
  RemoteSearch search_;
  model::Maneuver previous_own_maneuver_;
  double previous_rate_radps_ = 0.0;
  std::optional<double> last_time_s_;  // of the last input accepted
  std::vector<LearnedControlStep> trace_;
  LearnedControllerTotals totals_;
};

}  // namespace acda::control
