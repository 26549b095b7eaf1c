#include "acda/sim/long_flight.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "acda/control/learned_controller.hpp"
#include "acda/error.hpp"
#include "acda/estimation/imm_estimator.hpp"
#include "acda/estimation/particle_filter.hpp"
#include "acda/estimation/switching_estimator.hpp"

namespace acda::sim {

std::vector<std::string> LongFlightOptions::default_long_flight_estimators() {
  return {"mpcm-ukf paper",
          "mpcm-ukf moment-matched",
          "mpcm-ukf moment-matched monte carlo",
          "mpcm-ukf moment-matched unscented",
          "imm",
          "raw gps"};
}

namespace {

constexpr const char* kLocalFilter = kLocalFilterLabel;

bool is_remote_estimator(const std::string& label) {
  for (const EstimationRowKey& key : estimation_rows())
    if (key.estimator == label && label != kLocalFilter)
      return true;
  return false;
}

bool finite(double value) {
  return std::isfinite(value);
}

bool learned_step_finite(const control::LearnedControlStep& t) {
  return t.local_estimate.allFinite() && t.remote_estimate.allFinite() && finite(t.commanded_rate_radps) &&
         finite(t.parameters.gain_max_dbi) && finite(t.parameters.gain_min_dbi) &&
         finite(t.parameters.environment_shift_rad) &&
         (!t.initialized || finite(t.derived_optimal_heading_rad));
}

ArmHealth fly_arm(const Scenario& scenario, const ExperimentArm& arm, std::uint64_t seed) {
  const RealizationRun run = run_realization(scenario, arm, seed);
  ArmHealth health;
  health.arm = arm.name;
  const std::vector<StepRecord>& steps = run.realization.steps;
  health.steps = static_cast<long>(steps.size());
  std::array<const control::LearnedController*, kUavCount> learned{};
  for (std::size_t uav = 0; uav < kUavCount; ++uav)
    learned[uav] = dynamic_cast<const control::LearnedController*>(run.controllers[uav].get());
  // The flight itself is finite (simulate throws NonFiniteResult otherwise): what is counted is the learned
  // controllers' own estimates and commands.
  for (std::size_t k = 0; k < steps.size(); ++k) {
    bool ok = true;
    for (const control::LearnedController* controller : learned)
      if (controller != nullptr && k < controller->trace().size())
        ok = ok && learned_step_finite(controller->trace()[k]);
    health.non_finite_steps += ok ? 0 : 1;
  }
  health.metrics = realization_metrics(run.realization);
  return health;
}

/// The estimator's own counts: the UKF's repairs, resets, gatings and recoveries, the RSSI values screened.
void add_estimator_counts(const estimation::RemoteEstimator& estimator, EstimatorHealth& health) {
  estimation::UkfSummary ukf;
  if (const auto* mpcm = dynamic_cast<const estimation::RandomSwitchingEstimator*>(&estimator)) {
    ukf = mpcm->summary().ukf;
    health.screened_rssi = mpcm->summary().screened_rssi;
  } else if (const auto* imm = dynamic_cast<const estimation::ImmEstimator*>(&estimator)) {
    ukf = imm->summary().ukf;
    health.screened_rssi = imm->summary().screened_rssi;
  } else if (const auto* pf = dynamic_cast<const estimation::ParticleFilter*>(&estimator)) {
    ukf.gated_measurements = pf->summary().gated_measurements;
    ukf.gate_recoveries = pf->summary().gate_recoveries;
    health.screened_rssi = pf->summary().screened_rssi;
  }
  health.covariance_repairs = ukf.covariance_repairs;
  health.covariance_resets = ukf.covariance_resets;
  health.gated_measurements = ukf.gated_measurements;
  health.gate_recoveries = ukf.gate_recoveries;
}

/// Counts one estimate into `health`.
void check_estimate(const model::UavState& state, const Eigen::Matrix3d& covariance,
                    EstimatorHealth& health) {
  ++health.steps;
  if (!state.allFinite() || !covariance.allFinite()) {
    ++health.non_finite_steps;
    ++health.not_positive_definite_steps;
    return;
  }
  const Eigen::Matrix3d symmetric = 0.5 * (covariance + covariance.transpose());
  const Eigen::Vector3d eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(symmetric, Eigen::EigenvaluesOnly).eigenvalues();
  health.not_positive_definite_steps += eigenvalues.minCoeff() > 0.0 ? 0 : 1;
  health.min_eigenvalue = std::min(health.min_eigenvalue, eigenvalues.minCoeff());
  health.max_eigenvalue = std::max(health.max_eigenvalue, eigenvalues.maxCoeff());
}

EstimatorHealth run_estimator(const Scenario& scenario, const LongFlightOptions& options, std::uint64_t seed,
                              const EstimationRowKey& key, const EstimationInputs& inputs,
                              const EstimatorStepObserver& observer) {
  const auto estimator = make_study_estimator(key.estimator, scenario, options.estimation, seed);
  EstimatorHealth health{key, estimator->name()};
  const auto& observations = inputs.observations[key.mode != estimation::MeasurementMode::kRssi ? 1 : 0];
  estimator->initialize(inputs.initial_mean, inputs.initial_covariance);
  double error_sum = 0.0;
  long error_steps = 0;  // with a finite estimate: a non-finite one is counted, not averaged
  for (std::size_t k = 0; k <= observations.size(); ++k) {
    if (k > 0) {
      estimator->step(estimation::restrict_to(observations[k - 1], key.mode));
      const double error = (estimator->state().head<2>() - inputs.remote_truth[k].head<2>()).norm();
      if (finite(error)) {
        error_sum += error;
        ++error_steps;
      }
    }
    const model::UavState state = estimator->state();
    const Eigen::Matrix3d covariance = estimator->covariance();
    check_estimate(state, covariance, health);
    if (observer)
      observer(health, static_cast<int>(k), state, covariance);
  }
  health.mean_error_m = error_steps == 0 ? 0.0 : error_sum / static_cast<double>(error_steps);
  if (!finite(health.min_eigenvalue))  // no finite covariance at all: every step is counted non-finite
    health.min_eigenvalue = 0.0;
  add_estimator_counts(*estimator, health);
  return health;
}

long non_finite_of(const std::vector<model::UavState>& track) {
  return static_cast<long>(
      std::count_if(track.begin(), track.end(), [](const model::UavState& s) { return !s.allFinite(); }));
}

}  // namespace

void LongFlightOptions::validate(const std::string& prefix) const {
  for (const std::string& label : estimators)
    if (!is_remote_estimator(label))
      throw InvalidArgument(prefix + "estimators", label,
                            "must be a remote estimator of Table I (mpcm-ukf paper, mpcm-ukf moment-matched, "
                            "mpcm-ukf moment-matched monte carlo, mpcm-ukf moment-matched unscented, imm, "
                            "particle filter, raw gps)");
  estimation.validate(prefix + "estimation.");
}

long LongFlightHealth::non_finite_steps() const {
  long count = local_filter_non_finite_steps;
  for (const ArmHealth& arm : arms)
    count += arm.non_finite_steps;
  for (const EstimatorHealth& e : estimators)
    count += e.non_finite_steps;
  return count;
}

long LongFlightHealth::not_positive_definite_steps() const {
  long count = 0;
  for (const EstimatorHealth& e : estimators)
    count += e.not_positive_definite_steps;
  return count;
}

std::string LongFlightHealth::report() const {
  std::ostringstream out;
  char line[320];
  out << steps << " steps, seed " << seed << ", " << time_s << " s: " << non_finite_steps()
      << " non-finite steps, " << not_positive_definite_steps() << " covariances not positive definite\n";
  for (const ArmHealth& a : arms) {
    std::snprintf(line, sizeof line, "%-24s %8ld steps %6ld non-finite  mean RSSI %.3f dBm\n", a.arm.c_str(),
                  a.steps, a.non_finite_steps, a.metrics.rssi_true_mean_dbm);
    out << line;
  }
  for (const EstimatorHealth& e : estimators) {
    std::snprintf(line, sizeof line,
                  "%-36s %-5s %8ld steps %6ld non-finite %6ld not PD  eigenvalues [%.3g, %.3g]  "
                  "repairs %ld resets %ld  gated %ld recoveries %ld screened %ld  error %.3f m\n",
                  e.key.estimator.c_str(), mode_label(e.key).c_str(), e.steps, e.non_finite_steps,
                  e.not_positive_definite_steps, e.min_eigenvalue, e.max_eigenvalue, e.covariance_repairs,
                  e.covariance_resets, e.gated_measurements, e.gate_recoveries, e.screened_rssi,
                  e.mean_error_m);
    out << line;
  }
  return out.str();
}

LongFlightHealth check_long_flight(const Scenario& scenario, std::uint64_t seed,
                                   const std::vector<ExperimentArm>& arms, const LongFlightOptions& options,
                                   const EstimatorStepObserver& observer) {
  scenario.validate();
  options.validate();
  validate_estimation_scenario(scenario, options.estimation, "long_flight.estimation.");
  const auto start = std::chrono::steady_clock::now();
  LongFlightHealth health;
  health.seed = seed;
  health.steps = scenario.step_count();
  for (const ExperimentArm& arm : arms)
    health.arms.push_back(fly_arm(scenario, arm, seed));
  const EstimationInputs inputs = make_estimation_inputs(scenario, options.estimation, seed);
  health.local_filter_non_finite_steps =
      non_finite_of(inputs.local_track[0]) + non_finite_of(inputs.local_track[1]);
  for (const EstimationRowKey& key : estimation_rows())
    if (std::find(options.estimators.begin(), options.estimators.end(), key.estimator) !=
        options.estimators.end())
      health.estimators.push_back(run_estimator(scenario, options, seed, key, inputs, observer));
  health.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return health;
}

}  // namespace acda::sim
