#include "acda/sim/climb_intention_study.hpp"

#include <cmath>

#include "acda/memory.hpp"
#include "acda/model/gps_3d.hpp"
#include "acda/model/mobility.hpp"
#include "acda/random.hpp"
#include "acda/require.hpp"
#include "acda/sim/experiment.hpp"
#include "acda/sim/parallel.hpp"
#include "acda/sim/scenario.hpp"

namespace acda::sim {

namespace {

constexpr int kUav = 1;  // the remote of UAV 0

struct FlightEstimates {
  std::optional<estimation::ClimbIntentionEstimate> vertical;
  estimation::IntentionEstimate horizontal;
};

/// UAV 1's flight of `options.duration_s` under `scenario`, its GPS fixes into the two estimators.
FlightEstimates estimate_flight(const NetworkScenario& scenario, const ClimbIntentionStudyOptions& options,
                                std::uint64_t seed) {
  const int steps = steps_in(options.duration_s, scenario.step_s);
  Rng maneuver_stream = make_stream(seed, network_stream(kUav, NetworkStream::kManeuvers));
  Rng climb_stream = make_stream(seed, network_stream(kUav, NetworkStream::kClimbs));
  Rng gps_stream = make_stream(seed, network_stream(kUav, NetworkStream::kGps));
  const model::ManeuverSchedule maneuvers =
      model::sample_maneuver_schedule(scenario.mobility, steps, scenario.step_s, maneuver_stream);
  const model::ClimbSchedule climbs =
      model::sample_climb_schedule(scenario.vertical, steps, scenario.step_s, climb_stream);
  estimation::ClimbIntentionEstimator estimator(scenario.step_s, options.estimator);
  estimation::IntentionEstimator horizontal(scenario.step_s, options.horizontal);
  model::UavState3d state(0.0, 0.0, 0.0, scenario.initial_altitude_m);
  for (int k = 0; k < steps; ++k) {
    const auto index = static_cast<std::size_t>(k);
    const std::optional<Eigen::Vector3d> fix =
        model::measure_gps_3d(state, scenario.gps, k * scenario.step_s, gps_stream);
    if (fix) {
      estimator.add_altitude((*fix)[2]);
      horizontal.add_position(fix->head<2>());
    } else {
      estimator.add_missing();
      horizontal.add_missing();
    }
    state = model::step_flight_3d(state, maneuvers.maneuvers[index], climbs.climb_rates_mps[index],
                                  scenario.vertical, scenario.step_s);
  }
  return {estimator.estimate(), horizontal.estimate()};
}

IntentionRow row_of(const char* quantity, const char* symbol, const char* unit, double truth,
                    const std::vector<double>& values) {
  return IntentionRow{quantity, symbol, unit, truth, mean_with_error(values)};
}

}  // namespace

void ClimbIntentionStudyOptions::validate(const std::string& prefix) const {
  if (realizations < 1)
    throw InvalidArgument(prefix + "realizations", std::to_string(realizations), "must be >= 1");
  require_seed_range(prefix + "first_seed", first_seed, realizations);
  require_positive(prefix + "duration_s", duration_s);
  resolve_jobs(jobs, prefix + "jobs");
  estimator.validate(prefix + "estimator.");
  horizontal.validate();
}

ClimbIntentionStudyResult run_climb_intention_study(const NetworkScenario& scenario,
                                                    const ClimbIntentionStudyOptions& options) {
  scenario.validate();
  options.validate();
  const std::shared_ptr<const uq::Distribution> climb_pdf = scenario.vertical.climb_rate_distribution();
  ClimbIntentionStudyResult result;
  const auto realizations = static_cast<std::size_t>(options.realizations);
  result.estimates.resize(realizations);
  result.horizontal_estimates.resize(realizations);
  for (int r = 0; r < options.realizations; ++r)
    result.seeds.push_back(options.first_seed + static_cast<std::uint64_t>(r));
  for_each_index(options.realizations, resolve_jobs(options.jobs), [&](int r) {
    const auto index = static_cast<std::size_t>(r);
    FlightEstimates flight = estimate_flight(scenario, options, result.seeds[index]);
    result.estimates[index] = flight.vertical;
    result.horizontal_estimates[index] = flight.horizontal;
  });
  result.horizontal_rows = intention_rows(scenario.mobility, result.horizontal_estimates);
  std::vector<double> means, variances, rates, noises;
  for (const auto& estimate : result.estimates) {
    if (!estimate)
      continue;
    means.push_back(estimate->climb_rate_mean_mps);
    variances.push_back(estimate->climb_rate_variance);
    noises.push_back(estimate->altitude_noise_variance_m2);
    if (estimate->switch_rate_per_s)
      rates.push_back(*estimate->switch_rate_per_s);
    else
      ++result.without_switch_rate;
  }
  const double noise_std_m = scenario.gps.vertical_noise_std_m;
  result.rows = {
      row_of("climb rate mean", "mu_c", "m/s", climb_pdf->mean(), means),
      row_of("climb rate variance", "sigma_c^2", "m^2/s^2", climb_pdf->variance(), variances),
      row_of("climb switch rate", "lambda_v", "1/s", scenario.vertical.switch_rate_per_s, rates),
      row_of("altitude noise variance", "r", "m^2", noise_std_m * noise_std_m, noises),
  };
  return result;
}

model::VerticalMobility estimated_vertical_mobility(const ClimbIntentionStudyResult& result,
                                                    const model::VerticalMobility& limits) {
  if (result.rows.size() != kClimbQuantities || result.without_switch_rate == std::ssize(result.seeds))
    throw InvalidArgument("estimated vertical mobility", "no switch rate",
                          "needs a realisation whose estimate has a switch rate");
  const auto mean = [&](ClimbQuantity quantity) { return result.row(quantity).estimated.mean; };
  estimation::ClimbIntentionEstimate estimate;
  estimate.climb_rate_mean_mps = mean(ClimbQuantity::kClimbRateMean);
  estimate.climb_rate_variance = mean(ClimbQuantity::kClimbRateVariance);
  estimate.switch_rate_per_s = mean(ClimbQuantity::kSwitchRate);
  return estimate.to_vertical_mobility(limits);
}

NetworkScenario with_estimated_pdfs(const NetworkScenario& scenario,
                                    const ClimbIntentionStudyResult& result) {
  NetworkScenario believed = scenario;
  believed.believed_mobility = estimated_mobility(result.horizontal_rows);
  believed.believed_vertical = estimated_vertical_mobility(result, scenario.vertical);
  believed.validate();
  return believed;
}

}  // namespace acda::sim
