#include "acda/control/learned_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include <Eigen/Eigenvalues>

#include "acda/control/scan_fix.hpp"
#include "acda/estimation/particle_filter.hpp"
#include "acda/memory.hpp"
#include "acda/model/angles.hpp"
#include "acda/model/link.hpp"
#include "acda/parameter_ranges.hpp"
#include "acda/require.hpp"

namespace acda::control {

namespace {

std::optional<Eigen::Vector2d> usable(const std::optional<Eigen::Vector2d>& fix, bool allowed) {
  return allowed && fix && fix->allFinite() ? fix : std::nullopt;
}

}  // namespace

void LearnedControllerOptions::validate(const std::string& prefix) const {
  require_in(prefix + "learning_duration_s", learning_duration_s, ranges::kTimeS);
  require_in(prefix + "probe_amplitude_rad", probe_amplitude_rad, ranges::kAntennaOffsetRad);
  require_in(prefix + "probe_period_s", probe_period_s, ranges::kDurationS);
  if (opening_lobe_steps < 0)
    throw InvalidArgument(prefix + "opening_lobe_steps", std::to_string(opening_lobe_steps), "must be >= 0");
  SequentialLobing{.amplitude_rad = opening_lobe_amplitude_rad}.validate(prefix + "opening_lobe_");
  require_positive(prefix + "rate_limit_radps", rate_limit_radps);
  require_positive(prefix + "rssi_noise_std_db", rssi_noise_std_db);
  lobing.validate(prefix + "lobing.");
  search.validate(prefix + "search.");
  value.validate(prefix + "value.", remote_estimator.mobility);
  policy_iteration.validate(prefix + "policy_iteration.");
  remote_estimator.validate(prefix + "remote_estimator.");
  if (particle_filter_particles < 0)
    throw InvalidArgument(prefix + "particle_filter_particles", std::to_string(particle_filter_particles),
                          "must be >= 0");
  require_fits_in_memory(prefix + "particle_filter_particles", particle_filter_particles,
                         estimation::ParticleFilter::kBytesPerParticle,
                         "the hand-over particle filter's particles");
  local_filter.validate(prefix + "local_filter.");
}

ExcitationOptions LearnedControllerOptions::excitation() const {
  return {probe_amplitude_rad, probe_period_s, opening_lobe_steps, opening_lobe_amplitude_rad, lobing};
}

RemoteTracker default_remote_tracker(const LearnedControllerOptions& options) {
  const estimation::SwitchingEstimatorOptions& ukf = options.remote_estimator;
  RemoteEstimatorMaker particle_filter;
  if (options.particle_filter_particles > 0) {
    estimation::ParticleFilterOptions particles;
    particles.mobility = ukf.mobility;
    particles.step_s = ukf.step_s;
    particles.integrator = ukf.integrator;
    particles.gps_noise_std_m = ukf.gps_noise_std_m;
    particles.rssi = ukf.rssi;
    particles.particle_count = options.particle_filter_particles;
    particles.seed = options.particle_filter_seed;
    particle_filter = [particles] { return std::make_unique<estimation::ParticleFilter>(particles); };
  }
  const model::Maneuver mean{ukf.mobility.mean_speed_mps(), ukf.mobility.mean_curvature_per_m()};
  return RemoteTracker([ukf] { return std::make_unique<estimation::RandomSwitchingEstimator>(ukf); },
                       std::move(particle_filter), mean);
}

LearnedController::LearnedController(LearnedControllerOptions options,
                                     std::unique_ptr<learning::EnvironmentFitter> fitter,
                                     std::unique_ptr<PolicyOptimizer> optimizer)
    : LearnedController(options, std::move(fitter), std::move(optimizer),
                        default_remote_tracker((options.validate(), options))) {}

LearnedController::LearnedController(LearnedControllerOptions options,
                                     std::unique_ptr<learning::EnvironmentFitter> fitter,
                                     std::unique_ptr<PolicyOptimizer> optimizer, RemoteTracker tracker)
    : options_((options.validate(), std::move(options))),
      learner_(std::move(fitter), {options_.learn_environment, options_.keep_learning_with_gps}),
      improver_(std::move(optimizer), options_.rate_limit_radps, options_.policy_iteration),
      value_(options_.value, learner_.fitter().setup().model, options_.remote_estimator.mobility),
      local_(options_.local_filter),
      tracker_(std::move(tracker)),
      excitation_(options_.excitation()),
      search_(options_.search) {
  reset();
}

LearnedController::~LearnedController() = default;

std::string LearnedController::name() const {
  return "learned-" + estimation::to_string(options_.mode_after_learning);
}

void LearnedController::reset() {
  learner_.reset();
  tracker_.reset();
  local_ = estimation::LocalUavFilter(options_.local_filter);
  excitation_.reset();
  improver_.reset();
  search_.reset();
  first_fix_.reset();
  initialized_ = control_phase_ = false;
  last_time_s_.reset();
  trace_.clear();
  totals_ = {};
}

bool LearnedController::initialize(const std::optional<Eigen::Vector2d>& own_gps,
                                   const std::optional<Eigen::Vector2d>& remote_gps,
                                   const ControllerInput& input) {
  if (!own_gps || !remote_gps) {
    first_fix_.reset();  // the two fixes must be consecutive
    return false;
  }
  if (!first_fix_) {
    first_fix_ = Fix{*own_gps, *remote_gps, input.own_maneuver};
    return false;
  }
  // Headings from two consecutive fixes (eq. 4: the position moves along the heading at the step's start).
  const double dt = input.step_s;
  const double gps_var = options_.local_filter.gps_noise_std_m * options_.local_filter.gps_noise_std_m;
  const auto heading_variance = [&](const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
    const double travelled = std::max((to - from).norm(), 1.0);
    return 2.0 * gps_var / (travelled * travelled);
  };
  const double own_heading =
      model::wrap_angle(model::optimal_antenna_heading(first_fix_->own_m, *own_gps, 0.0) +
                        first_fix_->own_maneuver.turn_rate_radps() * dt);
  local_.initialize(
      model::UavState(own_gps->x(), own_gps->y(), own_heading),
      Eigen::Vector3d(gps_var, gps_var, heading_variance(first_fix_->own_m, *own_gps)).asDiagonal());
  const model::MobilityModel& remote = options_.remote_estimator.mobility;
  const double turn_std = remote.mean_speed_mps() * remote.curvature_spread_per_m() * dt;
  tracker_.initialize(
      model::UavState(remote_gps->x(), remote_gps->y(),
                      model::optimal_antenna_heading(first_fix_->remote_m, *remote_gps, 0.0)),
      Eigen::Vector3d(gps_var, gps_var,
                      heading_variance(first_fix_->remote_m, *remote_gps) + turn_std * turn_std)
          .asDiagonal());
  return true;
}

void LearnedController::start_control_phase() {
  control_phase_ = true;
  // The same estimators go on with the learned model: new ones would forget the estimates Remark 1 reads
  // the remote's maneuver from (papers/liu2020/FINDINGS.md).
  tracker_.start_control_phase(learner_.estimator_model(options_.rssi_noise_std_db));
}

estimation::RemoteObservation LearnedController::observation(const std::optional<Eigen::Vector2d>& remote_gps,
                                                             const ControllerInput& input,
                                                             const model::UavState& remote,
                                                             const model::Maneuver& maneuver) const {
  estimation::RemoteObservation o;
  o.gps_m = remote_gps;
  if (std::isfinite(input.rssi_measured_dbm))
    o.rssi_dbm = input.rssi_measured_dbm;
  // The remote antenna along the aim it sent, or else on its optimum: along the line of sight from where the
  // remote should be (the estimator's model gives the remote antenna no shift of its own).
  const model::UavState remote_predicted = model::step_smooth_turn(remote, maneuver, input.step_s);
  const bool aim_sent = options_.use_remote_antenna_aim && std::isfinite(input.remote_antenna_aim_rad);
  o.geometry = {
      local_.state().head<2>(), input.antenna_heading_rad,
      aim_sent ? input.remote_antenna_aim_rad
               : model::optimal_antenna_heading(remote_predicted.head<2>(), local_.state().head<2>(), 0.0)};
  return restrict_to(o, control_phase_ ? options_.mode_after_learning : estimation::MeasurementMode::kGps);
}

bool LearnedController::track(const std::optional<Eigen::Vector2d>& own_gps,
                              const std::optional<Eigen::Vector2d>& remote_gps, const ControllerInput& input,
                              LearnedControlStep& record) {
  if (!initialized_) {
    initialized_ = initialize(own_gps, remote_gps, input);
    if (!initialized_)
      return false;
    if (!record.learning)
      start_control_phase();
  } else {
    local_.step(previous_own_maneuver_, own_gps);
    tracker_.step([&](const model::UavState& remote, const model::Maneuver& maneuver) {
      return observation(remote_gps, input, remote, maneuver);
    });
  }
  previous_own_maneuver_ = input.own_maneuver;
  record.initialized = true;
  record.local_estimate = local_.state();
  record.remote_estimate = tracker_.state();
  return true;
}

double LearnedController::command(const ControllerInput& input) {
  ++totals_.steps;
  LearnedControlStep record;
  record.step = input.step;
  record.time_s = input.time_s;
  record.parameters = learner_.parameters();  // a held step reports the model it holds too
  // The filters advance one step per input: a time that does not move forward would advance them twice.
  if (!std::isfinite(input.time_s) || (last_time_s_ && input.time_s <= *last_time_s_)) {
    ++totals_.stale_inputs;
    record.learning = !control_phase_;
    return hold(input, record);
  }
  last_time_s_ = input.time_s;
  record.learning = input.time_s < options_.learning_duration_s;
  if (!record.learning && !control_phase_ && initialized_)
    start_control_phase();
  const bool gps_allowed =
      record.learning || options_.mode_after_learning != estimation::MeasurementMode::kRssi;
  const auto own_gps = usable(input.own_gps_m, gps_allowed);
  const auto remote_gps = usable(input.remote_gps_m, gps_allowed);
  const bool both_gps = own_gps && remote_gps;
  record.gps_used = own_gps.has_value();
  const bool finite_input = std::isfinite(input.antenna_heading_rad) &&
                            std::isfinite(input.own_maneuver.turn_rate_radps()) && input.step_s > 0.0;
  if (!finite_input || !track(own_gps, remote_gps, input, record))
    return hold(input, record);

  record.fit =
      learner_.observe(record.learning, both_gps, local_.state().head<2>(), tracker_.state().head<2>(),
                       input.antenna_heading_rad, input.rssi_measured_dbm);
  record.parameters = learner_.parameters();

  // The search first: a scan that ends moves the estimate, which everything after this step then uses.
  const bool gps_denied_control = control_phase_ && !both_gps;
  if (gps_denied_control && options_.search.enabled() && local_.state().allFinite())
    if (const std::optional<double> rate = search_command(input, record))
      return *rate;

  ValueInputs inputs;
  inputs.local_state = local_.state();
  inputs.local_maneuver = input.own_maneuver;
  inputs.local_antenna_heading_rad = input.antenna_heading_rad;
  inputs.remote_state = tracker_.state();
  inputs.remote_maneuver = tracker_.maneuver();
  inputs.own_parameters = record.parameters;
  inputs.aim_offset_rad = excitation_.probe_offset_rad(record.learning, input.time_s, input.step_s);
  if (!inputs.local_state.allFinite() || !inputs.remote_state.allFinite())
    return hold(input, record);
  const PreparedValue value = value_.prepare(inputs);
  record.derived_optimal_heading_rad = value.optimal_heading_now_rad();
  const auto bearing_std = [this] {
    return bearing_standard_deviation_rad(local_.state().head<2>(), tracker_.state().head<2>(),
                                          tracker_.covariance().topLeftCorner<2, 2>());
  };
  if (const std::optional<Lobe> lobe =
          excitation_.lobe(record.learning && options_.learn_environment, gps_denied_control, bearing_std))
    return lobed_command(input, value, *lobe, record);
  return policy_command(input, value, record);
}

LearnedControllerTotals LearnedController::totals() const {
  LearnedControllerTotals totals = totals_;
  totals.opening_lobed_commands = excitation_.opening_commands();
  return totals;
}

double LearnedController::antenna_aim_rad(double antenna_heading_rad) const {
  return model::wrap_angle(antenna_heading_rad - learner_.parameters().environment_shift_rad);
}

double LearnedController::issue(double rate_radps, LearnedControlStep& record) {
  record.commanded_rate_radps = rate_radps;
  improver_.commanded(rate_radps);
  trace_.push_back(record);
  return rate_radps;
}

double LearnedController::hold(const ControllerInput& input, LearnedControlStep& record) {
  ++totals_.held_steps;
  record.commanded_rate_radps = hold_world_heading_rate(input);
  improver_.commanded(0.0);
  trace_.push_back(record);
  return record.commanded_rate_radps;
}

double LearnedController::policy_command(const ControllerInput& input, const PreparedValue& value,
                                         LearnedControlStep& record) {
  const PolicyIterationSummary policy = improver_.improve(value.objective());
  record.policy = policy.termination;
  record.policy_iterations = policy.iterations;
  record.value_evaluations = policy.evaluations;
  totals_.policy_not_converged += policy.termination == PolicyIterationTermination::converged ? 0 : 1;
  totals_.optimizer_failures += policy.optimizer_failures;
  if (!std::isfinite(policy.rate_radps)) {
    ++totals_.non_finite_commands;
    return hold(input, record);
  }
  return issue(policy.rate_radps, record);
}

double LearnedController::lobed_command(const ControllerInput& input, const PreparedValue& value,
                                        const Lobe& lobe, LearnedControlStep& record) {
  record.lobe_centre_rad = value.optimal_heading_next_rad();
  const double rate = rate_towards(record.lobe_centre_rad + lobe.offset_rad, input.antenna_heading_rad,
                                   input.own_maneuver.turn_rate_radps(), input.step_s);
  if (!std::isfinite(rate)) {
    ++totals_.non_finite_commands;
    return hold(input, record);
  }
  excitation_.commanded(lobe.kind);
  if (lobe.kind == LobeKind::kSequential)
    ++totals_.lobed_commands;
  return issue(rate, record);
}

std::optional<double> LearnedController::search_command(const ControllerInput& input,
                                                        LearnedControlStep& record) {
  const Eigen::Matrix2d covariance = tracker_.covariance().topLeftCorner<2, 2>();
  const double spread =
      std::sqrt(std::max(covariance.selfadjointView<Eigen::Lower>().eigenvalues().maxCoeff(), 0.0));
  const SearchCommand search = search_.step(input.step, tracker_.state().head<2>(), spread,
                                            options_.remote_estimator.mobility.speed_support().upper,
                                            input.step_s, input.antenna_heading_rad, input.rssi_measured_dbm);
  if (search.strongest_heading_rad) {
    ++totals_.searches;
    const ScanFix fix = scan_fix(local_.state().head<2>(), *search.strongest_heading_rad,
                                 search.strongest_rssi_dbm, record.parameters.environment_shift_rad,
                                 learner_.estimator_model(options_.rssi_noise_std_db),
                                 options_.search.scan_steps, tracker_.state());
    tracker_.relocate(fix.state, fix.covariance);
    search_.moved_estimate(fix.state.head<2>(), 0.5 * fix.range_m);
  }
  record.remote_estimate = tracker_.state();
  double rate = std::numeric_limits<double>::quiet_NaN();
  if (search.kind == SearchCommand::Kind::kHold)
    rate = hold_world_heading_rate(input);
  else if (search.kind == SearchCommand::Kind::kTurn)
    rate = rate_towards(search.target_heading_rad, input.antenna_heading_rad,
                        input.own_maneuver.turn_rate_radps(), input.step_s);
  if (!std::isfinite(rate))
    return std::nullopt;
  ++totals_.search_commands;
  record.derived_optimal_heading_rad = model::optimal_antenna_heading(
      local_.state().head<2>(), tracker_.state().head<2>(), record.parameters.environment_shift_rad);
  return issue(rate, record);
}

}  // namespace acda::control
