#include "acda/control/learned_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Eigenvalues>

#include "acda/estimation/particle_filter.hpp"
#include "acda/model/angles.hpp"
#include "acda/model/link.hpp"
#include "acda/require.hpp"

namespace acda::control {

namespace {

std::optional<Eigen::Vector2d> usable(const std::optional<Eigen::Vector2d>& fix, bool allowed) {
  return allowed && fix && fix->allFinite() ? fix : std::nullopt;
}

/// The learned model in the estimator's form; the remote antenna at its optimum (shift 0, and the geometry
/// points it along the line of sight).
estimation::RssiModel estimator_rssi_model(const learning::RssiModel& model,
                                           const learning::EnvironmentParameters& parameters,
                                           double noise_std_db) {
  estimation::RssiModel rssi;
  rssi.link = model.link;
  rssi.local_antenna = model.own_antenna(parameters);
  rssi.remote_antenna = model.remote_antenna;
  rssi.remote_antenna.environment_shift_rad = 0.0;
  if (model.remote_model == learning::RemoteAntennaModel::same_type) {
    rssi.remote_antenna.pattern.gain_max_dbi = parameters.gain_max_dbi;
    rssi.remote_antenna.pattern.gain_min_dbi = parameters.gain_min_dbi;
  }
  rssi.noise_std_db = noise_std_db;
  return rssi;
}

}  // namespace

void LearnedControllerOptions::validate(const std::string& prefix) const {
  require_non_negative(prefix + "learning_duration_s", learning_duration_s);
  if (!(probe_amplitude_rad >= 0.0 && probe_amplitude_rad < 0.5 * model::kPi))
    throw InvalidArgument(prefix + "probe_amplitude_rad", to_text(probe_amplitude_rad),
                          "must be in [0, pi/2)");
  require_positive(prefix + "probe_period_s", probe_period_s);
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
  local_filter.validate(prefix + "local_filter.");
}

LearnedController::LearnedController(LearnedControllerOptions options,
                                     std::unique_ptr<learning::EnvironmentFitter> fitter,
                                     std::unique_ptr<PolicyOptimizer> optimizer)
    : options_((options.validate(), std::move(options))),
      fitter_(fitter ? std::move(fitter) : throw InvalidArgument("fitter", "null", "must be given")),
      optimizer_(optimizer ? std::move(optimizer)
                           : throw InvalidArgument("optimizer", "null", "must be given")),
      value_(options_.value, fitter_->setup().model, options_.remote_estimator.mobility),
      local_(options_.local_filter),
      search_(options_.search) {
  reset();
}

LearnedController::~LearnedController() = default;

std::string LearnedController::name() const {
  return "learned-" + estimation::to_string(options_.mode_after_learning);
}

void LearnedController::reset() {
  fitter_->reset(fitter_->setup().initial_guess);
  remote_ = std::make_unique<estimation::RandomSwitchingEstimator>(options_.remote_estimator);
  particle_filter_.reset();
  if (options_.particle_filter_particles > 0) {
    const estimation::SwitchingEstimatorOptions& ukf = options_.remote_estimator;
    estimation::ParticleFilterOptions particles;
    particles.mobility = ukf.mobility;
    particles.step_s = ukf.step_s;
    particles.integrator = ukf.integrator;
    particles.gps_noise_std_m = ukf.gps_noise_std_m;
    particles.rssi = ukf.rssi;
    particles.particle_count = options_.particle_filter_particles;
    particles.seed = options_.particle_filter_seed;
    particle_filter_ = std::make_unique<estimation::ParticleFilter>(particles);
  }
  local_ = estimation::LocalUavFilter(options_.local_filter);
  first_fix_.reset();
  initialized_ = control_phase_ = false;
  lobed_commands_ = 0;
  search_.reset();
  previous_rate_radps_ = 0.0;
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
  remote_->initialize(
      model::UavState(remote_gps->x(), remote_gps->y(),
                      model::optimal_antenna_heading(first_fix_->remote_m, *remote_gps, 0.0)),
      Eigen::Vector3d(gps_var, gps_var,
                      heading_variance(first_fix_->remote_m, *remote_gps) + turn_std * turn_std)
          .asDiagonal());
  if (particle_filter_)
    particle_filter_->initialize(remote_->state(), remote_->covariance());
  return true;
}

void LearnedController::start_control_phase() {
  control_phase_ = true;
  // The same estimator goes on with the learned model: a new one would forget the estimates Remark 1 reads
  // the remote's maneuver from (200 paired realisations: learned-rssi - GPS alignment -1.07 +- 0.31 dB with
  // a new one, -0.95 +- 0.28 with this).
  const estimation::RssiModel learned =
      estimator_rssi_model(fitter_->setup().model, fitter_->parameters(), options_.rssi_noise_std_db);
  remote_->set_rssi_model(learned);
  if (particle_filter_)
    particle_filter_->set_rssi_model(learned);
}

const estimation::RemoteEstimator& LearnedController::tracking_estimator() const {
  if (particle_filter_ && control_phase_)
    return *particle_filter_;
  return *remote_;
}

estimation::RemoteEstimator& LearnedController::mutable_tracking_estimator() {
  return const_cast<estimation::RemoteEstimator&>(std::as_const(*this).tracking_estimator());
}

model::Maneuver LearnedController::tracked_maneuver() const {
  if (particle_filter_ && control_phase_)
    return particle_filter_->mean_maneuver();
  return remote_->last_previous_maneuver();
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

double LearnedController::hold(const ControllerInput& input, LearnedControlStep& record) {
  ++totals_.held_steps;
  record.commanded_rate_radps = hold_world_heading_rate(input);
  previous_rate_radps_ = 0.0;
  trace_.push_back(record);
  return record.commanded_rate_radps;
}

double LearnedController::command(const ControllerInput& input) {
  ++totals_.steps;
  LearnedControlStep record;
  record.step = input.step;
  record.time_s = input.time_s;
  record.parameters = fitter_->parameters();  // a held step reports the model it holds too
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
  record.gps_used = own_gps.has_value();
  const bool finite_input = std::isfinite(input.antenna_heading_rad) &&
                            std::isfinite(input.own_maneuver.turn_rate_radps()) && input.step_s > 0.0;
  if (!finite_input)
    return hold(input, record);

  if (!initialized_) {
    initialized_ = initialize(own_gps, remote_gps, input);
    if (!initialized_)
      return hold(input, record);
    if (!record.learning)
      start_control_phase();
  } else {
    local_.step(previous_own_maneuver_, own_gps);
    if (particle_filter_)
      particle_filter_->step(
          observation(remote_gps, input, particle_filter_->state(), particle_filter_->mean_maneuver()));
    if (&tracking_estimator() == remote_.get())  // once the particle filter tracks, nothing reads the UKF
      remote_->step(observation(remote_gps, input, remote_->state(), remote_->last_previous_maneuver()));
  }
  previous_own_maneuver_ = input.own_maneuver;
  record.initialized = true;
  record.local_estimate = local_.state();
  record.remote_estimate = tracking_estimator().state();

  const bool fit_now = options_.learn_environment &&
                       (record.learning || (options_.keep_learning_with_gps && own_gps && remote_gps));
  if (fit_now && std::isfinite(input.rssi_measured_dbm)) {
    learning::RssiSample sample;
    sample.own_position_m = local_.state().head<2>();
    sample.remote_position_m = tracking_estimator().state().head<2>();
    sample.own_antenna_heading_rad = input.antenna_heading_rad;
    sample.rssi_dbm = input.rssi_measured_dbm;
    record.fit = fitter_->update(sample).termination;
  }
  record.parameters = fitter_->parameters();

  // The search first: a scan that ends moves the estimate, which everything after this step then uses.
  const bool gps_denied_control = control_phase_ && !(own_gps && remote_gps);
  if (gps_denied_control && options_.search.enabled() && local_.state().allFinite()) {
    const double rate = search_command(input);
    record.remote_estimate = tracking_estimator().state();
    if (std::isfinite(rate)) {
      ++totals_.search_commands;
      record.derived_optimal_heading_rad =
          model::optimal_antenna_heading(local_.state().head<2>(), tracking_estimator().state().head<2>(),
                                         record.parameters.environment_shift_rad);
      record.commanded_rate_radps = previous_rate_radps_ = rate;
      trace_.push_back(record);
      return rate;
    }
  }

  ValueInputs inputs;
  inputs.local_state = local_.state();
  inputs.local_maneuver = input.own_maneuver;
  inputs.local_antenna_heading_rad = input.antenna_heading_rad;
  inputs.remote_state = tracking_estimator().state();
  inputs.remote_maneuver = tracked_maneuver();
  inputs.own_parameters = record.parameters;
  if (record.learning && options_.probe_amplitude_rad > 0.0)
    inputs.aim_offset_rad =
        options_.probe_amplitude_rad *
        std::sin(2.0 * model::kPi * (input.time_s + input.step_s) / options_.probe_period_s);
  if (!inputs.local_state.allFinite() || !inputs.remote_state.allFinite())
    return hold(input, record);
  const PreparedValue value = value_.prepare(inputs);
  record.derived_optimal_heading_rad = value.optimal_heading_now_rad();
  if (record.learning && options_.learn_environment &&
      totals_.opening_lobed_commands < options_.opening_lobe_steps &&
      options_.opening_lobe_amplitude_rad > 0.0) {
    const SequentialLobing opening{options_.opening_lobe_amplitude_rad, 0.0, options_.lobing.code};
    return lobed_command(input, value, opening.offset_rad(totals_.opening_lobed_commands, 0.0),
                         totals_.opening_lobed_commands, record);
  }
  if (gps_denied_control && options_.lobing.amplitude_rad > 0.0) {
    const double bearing_std =
        bearing_standard_deviation_rad(local_.state().head<2>(), tracking_estimator().state().head<2>(),
                                       tracking_estimator().covariance().topLeftCorner<2, 2>());
    return lobed_command(input, value, options_.lobing.offset_rad(lobed_commands_++, bearing_std),
                         totals_.lobed_commands, record);
  }
  const PolicyIterationSummary policy =
      iterate_policy(value.objective(), *optimizer_, options_.rate_limit_radps, previous_rate_radps_,
                     options_.policy_iteration);
  record.policy = policy.termination;
  record.policy_iterations = policy.iterations;
  record.value_evaluations = policy.evaluations;
  totals_.policy_not_converged += policy.termination == PolicyIterationTermination::converged ? 0 : 1;
  totals_.optimizer_failures += policy.optimizer_failures;
  if (!std::isfinite(policy.rate_radps)) {
    ++totals_.non_finite_commands;
    return hold(input, record);
  }
  record.commanded_rate_radps = policy.rate_radps;
  previous_rate_radps_ = policy.rate_radps;
  trace_.push_back(record);
  return policy.rate_radps;
}

double LearnedController::antenna_aim_rad(double antenna_heading_rad) const {
  return model::wrap_angle(antenna_heading_rad - fitter_->parameters().environment_shift_rad);
}

double LearnedController::lobed_command(const ControllerInput& input, const PreparedValue& value,
                                        double offset_rad, long& commands, LearnedControlStep& record) {
  record.lobe_centre_rad = value.optimal_heading_next_rad();
  const double rate = rate_towards(record.lobe_centre_rad + offset_rad, input.antenna_heading_rad,
                                   input.own_maneuver.turn_rate_radps(), input.step_s);
  if (!std::isfinite(rate)) {
    ++totals_.non_finite_commands;
    return hold(input, record);
  }
  ++commands;
  record.commanded_rate_radps = previous_rate_radps_ = rate;
  trace_.push_back(record);
  return rate;
}

double LearnedController::search_command(const ControllerInput& input) {
  const Eigen::Matrix2d covariance = tracking_estimator().covariance().topLeftCorner<2, 2>();
  const double spread =
      std::sqrt(std::max(covariance.selfadjointView<Eigen::Lower>().eigenvalues().maxCoeff(), 0.0));
  const SearchCommand search = search_.step(input.step, tracking_estimator().state().head<2>(), spread,
                                            options_.remote_estimator.mobility.speed_support().upper,
                                            input.step_s, input.antenna_heading_rad, input.rssi_measured_dbm);
  if (search.strongest_heading_rad) {
    ++totals_.searches;
    put_estimate_on(*search.strongest_heading_rad, search.strongest_rssi_dbm);
  }
  switch (search.kind) {
    case SearchCommand::Kind::kHold:
      return hold_world_heading_rate(input);
    case SearchCommand::Kind::kTurn:
      return rate_towards(search.target_heading_rad, input.antenna_heading_rad,
                          input.own_maneuver.turn_rate_radps(), input.step_s);
    case SearchCommand::Kind::kNone:
      break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

void LearnedController::put_estimate_on(double antenna_heading_rad, double rssi_dbm) {
  const learning::EnvironmentParameters parameters = fitter_->parameters();
  const double bearing = antenna_heading_rad - parameters.environment_shift_rad;
  const Eigen::Vector2d own = local_.state().head<2>(), along(std::cos(bearing), std::sin(bearing));
  // The range from the RSSI's value at 100 m on this line with both antennas on their optimum.
  const estimation::RssiModel rssi =
      estimator_rssi_model(fitter_->setup().model, parameters, options_.rssi_noise_std_db);
  constexpr double kReference_m = 100.0;
  const Eigen::Vector2d reference = own + kReference_m * along;
  const double at_reference = estimation::predicted_rssi_dbm(
      rssi, {own, antenna_heading_rad, model::optimal_antenna_heading(reference, own, 0.0)}, reference);
  const double range = range_from_rssi_m(rssi_dbm, at_reference, kReference_m);
  // Spread: half the range along the line of sight (the remote antenna need not have been on its
  // optimum), the scan's heading spacing across it (uniform over +-pi/scan_steps), the heading unknown.
  const double across = range * model::kPi / options_.search.scan_steps / std::sqrt(3.0);
  Eigen::Matrix2d rotation;
  rotation << along.x(), -along.y(), along.y(), along.x();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  covariance.topLeftCorner<2, 2>() =
      rotation * Eigen::Vector2d(0.25 * range * range, across * across).asDiagonal() * rotation.transpose();
  covariance(2, 2) = 1.0;
  model::UavState state = tracking_estimator().state();
  state.head<2>() = own + range * along;
  mutable_tracking_estimator().initialize(state, covariance);
  search_.moved_estimate(state.head<2>(), 0.5 * range);
}

}  // namespace acda::control
