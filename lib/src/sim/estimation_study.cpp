#include "acda/sim/estimation_study.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <boost/random/normal_distribution.hpp>

#include "acda/control/antenna_controller.hpp"
#include "acda/estimation/imm_estimator.hpp"
#include "acda/estimation/local_filter.hpp"
#include "acda/estimation/maneuver_uncertainty.hpp"
#include "acda/estimation/particle_filter.hpp"
#include "acda/estimation/raw_gps.hpp"
#include "acda/estimation/switching_estimator.hpp"
#include "acda/memory.hpp"
#include "acda/parameter_ranges.hpp"
#include "acda/require.hpp"
#include "acda/uq/backend_registry.hpp"

namespace acda::sim {

using estimation::MeasurementMode;

namespace {

constexpr const char* kLocalFilter = kLocalFilterLabel;
constexpr int kLocalUav = 0;
constexpr int kRemoteUav = 1;

std::vector<model::UavState> uav_truth(const Realization& realization, int uav) {
  std::vector<model::UavState> truth;
  for (const StepRecord& record : realization.steps)
    truth.push_back(record.true_state[static_cast<std::size_t>(uav)]);
  return truth;
}

/// The local filter over the realisation, with or without its GPS.
std::vector<model::UavState> local_track(const Scenario& scenario, const Realization& realization,
                                         bool with_gps) {
  estimation::LocalFilterOptions options;
  options.step_s = scenario.step_s;
  options.gps_noise_std_m = scenario.uavs[kLocalUav].gps.noise_std_m;
  estimation::LocalUavFilter filter(options);
  filter.initialize(realization.steps[0].true_state[kLocalUav], Eigen::Vector3d(1.0, 1.0, 0.01).asDiagonal());
  std::vector<model::UavState> track{filter.state()};
  for (std::size_t k = 1; k < realization.steps.size(); ++k) {
    const StepRecord& record = realization.steps[k];
    filter.step(realization.steps[k - 1].maneuver[kLocalUav],
                with_gps ? record.gps_m[kLocalUav] : std::nullopt);
    track.push_back(filter.state());
  }
  return track;
}

/// What the local UAV has of the remote one at steps 1..K-1, the RSSI geometry from `local`.
std::vector<estimation::RemoteObservation> remote_observations(const Realization& realization,
                                                               const std::vector<model::UavState>& local) {
  std::vector<estimation::RemoteObservation> observations;
  for (std::size_t k = 1; k < realization.steps.size(); ++k) {
    const StepRecord& record = realization.steps[k];
    estimation::RemoteObservation observation;
    observation.gps_m = record.gps_m[kRemoteUav];
    observation.rssi_dbm = record.rssi_measured_dbm[kLocalUav];
    observation.geometry = {local[k].head<2>(), record.antenna_heading_rad[kLocalUav],
                            record.antenna_heading_rad[kRemoteUav]};
    observations.push_back(observation);
  }
  return observations;
}

double mean_distance_error(const std::vector<model::UavState>& track,
                           const std::vector<model::UavState>& truth) {
  double sum = 0.0;
  for (std::size_t k = 1; k < truth.size(); ++k)
    sum += (track[k] - truth[k]).head<2>().norm();
  return sum / static_cast<double>(truth.size() - 1);
}

double mean_separation(const Realization& realization) {
  double sum = 0.0;
  for (std::size_t k = 1; k < realization.steps.size(); ++k) {
    const StepRecord& record = realization.steps[k];
    sum += (record.true_state[kRemoteUav] - record.true_state[kLocalUav]).head<2>().norm();
  }
  return sum / static_cast<double>(realization.steps.size() - 1);
}

// Every estimate a table scores is finite (the estimators recover their numeric trouble; long-flight counts
// what they did not): throws NonFiniteResult naming the realisation, the estimator, the step and the
// quantity.
void require_finite_track(const std::vector<model::UavState>& track, const std::string& description,
                          std::uint64_t seed) {
  static const char* const kQuantities[] = {"x_m", "y_m", "heading_rad"};
  for (std::size_t k = 0; k < track.size(); ++k)
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(track[k][i]))
        throw NonFiniteResult("seed " + std::to_string(seed) + ", step " + std::to_string(k),
                              description + " estimate " + kQuantities[i], to_text(track[k][i]));
}

RowRealization score(const std::string& description, std::vector<model::UavState> track,
                     const std::vector<model::UavState>& truth, double separation, double seconds,
                     bool keep_estimates, std::uint64_t seed) {
  require_finite_track(track, description, seed);
  RowRealization row;
  row.description = description;
  row.mean_error_m = mean_distance_error(track, truth);
  const double relative = row.mean_error_m / separation;
  row.relative_error = std::isfinite(relative) ? relative : INFINITY;
  row.seconds = seconds;
  if (keep_estimates)
    row.estimates = std::move(track);
  return row;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The MPCM-UKF: the paper's form (eq. 24, prior weights), or the working form (moment-matched mixture,
/// posterior weights). Its new-maneuver points: the estimator's default MPCM 3x3 when `backend` is empty,
/// else the registered backend of that name at estimation.monte_carlo_points (a size the unscented
/// transform ignores).
RemoteEstimatorFactory switching_estimator(bool paper_form, const std::string& backend) {
  return {
      [paper_form, backend](const RemoteEstimatorRequest& r) -> std::unique_ptr<estimation::RemoteEstimator> {
        const UavConfig& remote = r.scenario.uavs[kRemoteUav];
        estimation::SwitchingEstimatorOptions mpcm;
        mpcm.mobility = r.believed_mobility;
        mpcm.step_s = r.scenario.step_s;
        mpcm.gps_noise_std_m = remote.gps.noise_std_m;
        mpcm.rssi = scenario_rssi(r.scenario);
        mpcm.covariance_mixing =
            paper_form ? estimation::CovarianceMixing::kPaper : estimation::CovarianceMixing::kMomentMatched;
        mpcm.branch_weighting =
            paper_form ? estimation::BranchWeighting::kPrior : estimation::BranchWeighting::kPosterior;
        if (!backend.empty())
          mpcm.backend = uq::make_backend(backend, {r.options.monte_carlo_points, 1}, "estimation.backend",
                                          "estimation.monte_carlo_points");
        return std::make_unique<estimation::RandomSwitchingEstimator>(mpcm);
      }};
}

void register_builtin_estimators(RemoteEstimatorRegistry& registry) {
  const std::vector<std::string>& names = table1_estimators();
  registry.add(names[0], "the MPCM-UKF as printed: MPCM 3x3, eq. (24)'s mixing, prior weights",
               switching_estimator(true, ""));
  registry.add(names[1], "the MPCM-UKF, moment-matched mixture, posterior weights, MPCM 3x3",
               switching_estimator(false, ""));
  registry.add(names[2], "the moment-matched MPCM-UKF on Monte Carlo points (estimation.monte_carlo_points)",
               switching_estimator(false, "monte-carlo"));
  registry.add(names[3], "the moment-matched MPCM-UKF on the unscented transform's points",
               switching_estimator(false, "unscented"));
  registry.add(names[4], "reference: IMM of constant-velocity and coordinated-turn UKFs",
               {[](const RemoteEstimatorRequest& r) -> std::unique_ptr<estimation::RemoteEstimator> {
                 estimation::ImmOptions imm;
                 imm.step_s = r.scenario.step_s;
                 imm.mobility = r.believed_mobility;
                 imm.gps_noise_std_m = r.scenario.uavs[kRemoteUav].gps.noise_std_m;
                 imm.rssi = scenario_rssi(r.scenario);
                 return std::make_unique<estimation::ImmEstimator>(imm);
               }});
  registry.add(names[5], "reference: bootstrap particle filter (estimation.particle_count particles)",
               {[](const RemoteEstimatorRequest& r) -> std::unique_ptr<estimation::RemoteEstimator> {
                 estimation::ParticleFilterOptions pf;
                 pf.mobility = r.believed_mobility;
                 pf.step_s = r.scenario.step_s;
                 pf.particle_count = r.options.particle_count;
                 pf.resample_threshold = r.options.particle_resample_threshold;
                 pf.gps_noise_std_m = r.scenario.uavs[kRemoteUav].gps.noise_std_m;
                 pf.rssi = scenario_rssi(r.scenario);
                 pf.seed =
                     make_stream(r.seed, static_cast<std::uint64_t>(EstimationStream::kParticleFilter))();
                 return std::make_unique<estimation::ParticleFilter>(pf);
               }});
  // Refuses fixes beyond the airframe's speed, not a belief's.
  registry.add(names[6], "reference: the raw GPS fix (gps mode only)",
               {[](const RemoteEstimatorRequest& r) -> std::unique_ptr<estimation::RemoteEstimator> {
                  const UavConfig& remote = r.scenario.uavs[kRemoteUav];
                  return std::make_unique<estimation::RawGpsReference>(
                      remote.gps.noise_std_m, remote.mobility.speed_support().upper, r.scenario.step_s);
                },
                {MeasurementMode::kGps}});
}

}  // namespace

void EstimationStudyOptions::validate(const std::string& prefix) const {
  if (realizations < 1)
    throw InvalidArgument(prefix + "realizations", std::to_string(realizations), "must be >= 1");
  require_seed_range(prefix + "first_seed", first_seed, realizations);
  if (traced_realization < 0 || traced_realization >= realizations)
    throw InvalidArgument(prefix + "traced_realization", std::to_string(traced_realization),
                          "must be in [0, realizations - 1 = " + std::to_string(realizations - 1) + "]");
  if (particle_count < 1)
    throw InvalidArgument(prefix + "particle_count", std::to_string(particle_count), "must be >= 1");
  require_fits_in_memory(prefix + "particle_count", particle_count,
                         estimation::ParticleFilter::kBytesPerParticle, "the particle filter's particles");
  require_in(prefix + "particle_resample_threshold", particle_resample_threshold, ranges::kFraction);
  // The Monte Carlo backend's own range, under this key (make_backend names the size field).
  uq::make_backend("monte-carlo", {monte_carlo_points, 1}, prefix + "monte_carlo_points",
                   prefix + "monte_carlo_points");
  // The Monte Carlo backend's set of the maneuver: speed, curvature and a weight per point.
  require_fits_in_memory(prefix + "monte_carlo_points", monte_carlo_points, 3 * sizeof(double),
                         "the Monte Carlo points");
  require_in(prefix + "initial_position_std_m", initial_position_std_m, ranges::kInitialPositionStdM);
  require_in(prefix + "initial_heading_std_rad", initial_heading_std_rad, ranges::kInitialHeadingStdRad);
  resolve_jobs(jobs, prefix + "jobs");
  if (remote_mobility_belief)
    remote_mobility_belief->validate(prefix + "remote_mobility_belief.");
  for (std::size_t i = 0; i < remote_estimators.size(); ++i) {
    const std::string field = prefix + "remote_estimators[" + std::to_string(i) + "]";
    remote_estimator_registry().factory(field, remote_estimators[i]);
    for (std::size_t j = 0; j < i; ++j)
      if (remote_estimators[j] == remote_estimators[i])
        throw InvalidArgument(field, "\"" + remote_estimators[i] + "\"", "must name each estimator once");
  }
}

void validate_estimation_scenario(const Scenario& scenario, const EstimationStudyOptions& options,
                                  const std::string& prefix) {
  if (scenario.step_count() < 2)
    throw InvalidArgument("duration_s", to_text(scenario.duration_s),
                          "must hold at least two steps of step_s = " + to_text(scenario.step_s) +
                              ": the estimators' errors are scored over steps 1..K-1");
  if (options.remote_mobility_belief)
    estimation::validate_new_maneuver_pdf(prefix + "remote_mobility_belief.",
                                          *options.remote_mobility_belief);
  else
    estimation::validate_new_maneuver_pdf(uav_key(kRemoteUav) + ".mobility.",
                                          scenario.uavs[kRemoteUav].mobility);
}

std::string mode_label(const EstimationRowKey& key) {
  if (key.estimator == kLocalFilter)
    return key.mode == MeasurementMode::kRssi ? "no gps" : "own gps";
  return estimation::to_string(key.mode);
}

std::vector<EstimationRowKey> estimation_rows(const EstimationStudyOptions& options) {
  std::vector<EstimationRowKey> rows;
  for (const std::string& estimator : options.remote_estimators)
    for (const MeasurementMode mode :
         remote_estimator_registry().factory("estimation.remote_estimators", estimator).modes)
      rows.push_back({estimator, mode});
  rows.push_back({kLocalFilter, MeasurementMode::kGps});
  rows.push_back({kLocalFilter, MeasurementMode::kRssi});
  return rows;
}

const std::vector<EstimationRowKey>& estimation_rows() {
  static const std::vector<EstimationRowKey> rows = estimation_rows(EstimationStudyOptions{});
  return rows;
}

const std::vector<std::string>& table1_estimators() {
  static const std::vector<std::string> names = {"mpcm-ukf paper",
                                                 "mpcm-ukf moment-matched",
                                                 "mpcm-ukf moment-matched monte carlo",
                                                 "mpcm-ukf moment-matched unscented",
                                                 "imm",
                                                 "particle filter",
                                                 "raw gps"};
  return names;
}

estimation::RssiModel scenario_rssi(const Scenario& scenario) {
  estimation::RssiModel rssi;
  rssi.link = scenario.link;
  rssi.local_antenna = scenario.uavs[kLocalUav].antenna;
  rssi.remote_antenna = scenario.uavs[kRemoteUav].antenna;
  rssi.noise_std_db = scenario.rssi_noise_std_db;
  return rssi;
}

RemoteEstimatorRegistry& remote_estimator_registry() {
  static RemoteEstimatorRegistry registry("remote estimator", register_builtin_estimators);
  return registry;
}

std::unique_ptr<estimation::RemoteEstimator> make_study_estimator(const std::string& label,
                                                                  const Scenario& scenario,
                                                                  const EstimationStudyOptions& options,
                                                                  std::uint64_t seed) {
  const model::MobilityModel& believed =
      options.remote_mobility_belief.value_or(scenario.uavs[kRemoteUav].mobility);
  return remote_estimator_registry()
      .factory("estimation.remote_estimators", label)
      .make(RemoteEstimatorRequest{scenario, options, seed, believed});
}

EstimationInputs make_estimation_inputs(const Scenario& scenario, const EstimationStudyOptions& options,
                                        std::uint64_t seed) {
  control::OracleController oracles[kUavCount] = {
      control::OracleController(scenario.uavs[kLocalUav].antenna.environment_shift_rad),
      control::OracleController(scenario.uavs[kRemoteUav].antenna.environment_shift_rad)};
  EstimationInputs inputs;
  inputs.realization = simulate(scenario, seed, {&oracles[0], &oracles[1]});
  inputs.local_truth = uav_truth(inputs.realization, kLocalUav);
  inputs.remote_truth = uav_truth(inputs.realization, kRemoteUav);
  inputs.mean_separation_m = mean_separation(inputs.realization);
  // The local filter without its GPS (mode rssi: GPS-denied) and with it (gps, fused), timed.
  for (std::size_t with_gps = 0; with_gps < 2; ++with_gps) {
    const auto start = std::chrono::steady_clock::now();
    inputs.local_track[with_gps] = local_track(scenario, inputs.realization, with_gps != 0);
    inputs.local_seconds[with_gps] = seconds_since(start);
    inputs.observations[with_gps] = remote_observations(inputs.realization, inputs.local_track[with_gps]);
  }
  Rng rng = make_stream(seed, static_cast<std::uint64_t>(EstimationStream::kInitialEstimate));
  boost::random::normal_distribution<double> normal;
  const Eigen::Vector3d initial_std(options.initial_position_std_m, options.initial_position_std_m,
                                    options.initial_heading_std_rad);
  // Named draws: the order of a constructor's arguments is unspecified (GCC drew the last first, clang the
  // first), and a realisation must not depend on the compiler. This is GCC's order, the published numbers'.
  const double heading_draw = normal(rng);
  const double y_draw = normal(rng);
  const double x_draw = normal(rng);
  inputs.initial_mean =
      inputs.remote_truth[0] + initial_std.cwiseProduct(Eigen::Vector3d(x_draw, y_draw, heading_draw));
  inputs.initial_mean[model::kStateHeading] = model::wrap_angle(inputs.initial_mean[model::kStateHeading]);
  inputs.initial_covariance = initial_std.cwiseAbs2().asDiagonal();
  return inputs;
}

RealizationEstimates run_estimation_realization(const Scenario& scenario,
                                                const EstimationStudyOptions& options, std::uint64_t seed,
                                                bool keep_estimates, Realization* realization_out) {
  const EstimationInputs inputs = make_estimation_inputs(scenario, options, seed);
  RealizationEstimates result;
  result.seed = seed;
  result.steps = static_cast<int>(inputs.realization.steps.size());
  for (const EstimationRowKey& key : estimation_rows(options)) {
    const std::size_t with_gps = key.mode != MeasurementMode::kRssi ? 1 : 0;
    if (key.estimator == kLocalFilter) {
      result.rows.push_back(
          score(with_gps ? "local ukf (own maneuver, own gps)" : "local ukf (own maneuver, no gps)",
                inputs.local_track[with_gps], inputs.local_truth, inputs.mean_separation_m,
                inputs.local_seconds[with_gps], keep_estimates, seed));
      continue;
    }
    const auto estimator = make_study_estimator(key.estimator, scenario, options, seed);
    const auto start = std::chrono::steady_clock::now();
    auto track = estimation::estimate_track(*estimator, inputs.initial_mean, inputs.initial_covariance,
                                            inputs.observations[with_gps], key.mode);
    result.rows.push_back(score(estimator->name(), std::move(track), inputs.remote_truth,
                                inputs.mean_separation_m, seconds_since(start), keep_estimates, seed));
  }
  if (realization_out != nullptr)
    *realization_out = inputs.realization;
  return result;
}

const EstimationRow& EstimationStudyResult::row(const EstimationRowKey& key) const {
  for (const EstimationRow& r : rows)
    if (r.key == key)
      return r;
  throw std::out_of_range("no estimation row " + key.estimator + " / " + mode_label(key));
}

std::string EstimationStudyResult::report() const {
  std::ostringstream out;
  out << "estimation study: " << seeds.size() << " realisations, " << time_s << " s\n";
  for (const EstimationRow& r : rows) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "%-36s %-8s mean error %7.3f m  se %6.3f  worst/separation %6.3f  %8.2f us/step\n",
                  r.key.estimator.c_str(), mode_label(r.key).c_str(), r.error_m.mean,
                  r.error_m.standard_error, r.worst_relative_error, r.seconds_per_step * 1e6);
    out << line;
  }
  return out.str();
}

EstimationStudyResult run_estimation_study(const Scenario& scenario, const EstimationStudyOptions& options,
                                           const EstimationProgress& progress) {
  scenario.validate();
  options.validate();
  validate_estimation_scenario(scenario, options);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<EstimationRowKey> keys = estimation_rows(options);
  EstimationStudyResult result;
  // Each realisation keeps only what the tables need -- per row its error, relative error and wall time --
  // written into its own slot (the estimators' descriptions from realisation 0, the estimates from the
  // traced one): memory grows by a few hundred bytes per realisation, not by its estimates.
  const auto realizations = static_cast<std::size_t>(options.realizations);
  const std::vector<double> slots(realizations, 0.0);
  result.errors_m.assign(keys.size(), slots);
  std::vector<std::vector<double>> relative_errors(keys.size(), slots), seconds(keys.size(), slots);
  std::vector<std::string> descriptions(keys.size());
  std::vector<long> steps_run(realizations, 0);
  result.traced_estimates.resize(keys.size());
  for_each_index(
      options.realizations, options.jobs,
      [&](int r) {
        const bool traced = r == options.traced_realization;
        RealizationEstimates estimates =
            run_estimation_realization(scenario, options, options.first_seed + static_cast<std::uint64_t>(r),
                                       traced, traced ? &result.traced : nullptr);
        const auto slot = static_cast<std::size_t>(r);
        for (std::size_t i = 0; i < keys.size(); ++i) {
          RowRealization& row = estimates.rows[i];
          result.errors_m[i][slot] = row.mean_error_m;
          relative_errors[i][slot] = row.relative_error;
          seconds[i][slot] = row.seconds;
          if (r == 0)
            descriptions[i] = row.description;
          if (traced)
            result.traced_estimates[i] = std::move(row.estimates);
        }
        steps_run[slot] = estimates.steps - 1;
      },
      progress);
  for (int r = 0; r < options.realizations; ++r)
    result.seeds.push_back(options.first_seed + static_cast<std::uint64_t>(r));
  long steps = 0;
  for (long s : steps_run)
    steps += s;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    EstimationRow row{keys[i], descriptions[i], mean_with_error(result.errors_m[i]), 0.0, 0, 0.0};
    double row_seconds = 0.0;
    for (std::size_t r = 0; r < realizations; ++r) {
      row.worst_relative_error = std::max(row.worst_relative_error, relative_errors[i][r]);
      row.diverged_realizations += relative_errors[i][r] >= 1.0 ? 1 : 0;
      row_seconds += seconds[i][r];
    }
    row.seconds_per_step = row_seconds / static_cast<double>(steps);
    result.rows.push_back(row);
  }
  result.time_s = seconds_since(start);
  return result;
}

EstimationStudyResult merge_estimation_results(std::vector<EstimationStudyResult> parts) {
  if (parts.empty())
    throw std::invalid_argument("merge_estimation_results: no parts");
  EstimationStudyResult merged = std::move(parts.front());
  double weighted_seconds = static_cast<double>(merged.seeds.size());
  std::vector<double> seconds;
  for (const EstimationRow& row : merged.rows)
    seconds.push_back(row.seconds_per_step * weighted_seconds);
  for (std::size_t p = 1; p < parts.size(); ++p) {
    const EstimationStudyResult& part = parts[p];
    if (part.rows.size() != merged.rows.size())
      throw std::invalid_argument("merge_estimation_results: parts with different rows");
    merged.seeds.insert(merged.seeds.end(), part.seeds.begin(), part.seeds.end());
    for (std::size_t i = 0; i < merged.rows.size(); ++i) {
      EstimationRow& row = merged.rows[i];
      merged.errors_m[i].insert(merged.errors_m[i].end(), part.errors_m[i].begin(), part.errors_m[i].end());
      row.worst_relative_error = std::max(row.worst_relative_error, part.rows[i].worst_relative_error);
      row.diverged_realizations += part.rows[i].diverged_realizations;
      seconds[i] += part.rows[i].seconds_per_step * static_cast<double>(part.seeds.size());
    }
    merged.time_s = std::max(merged.time_s, part.time_s);
    weighted_seconds += static_cast<double>(part.seeds.size());
  }
  for (std::size_t i = 0; i < merged.rows.size(); ++i) {
    merged.rows[i].error_m = mean_with_error(merged.errors_m[i]);
    merged.rows[i].seconds_per_step = seconds[i] / weighted_seconds;
  }
  return merged;
}

}  // namespace acda::sim
