// The particle-filter ceiling against the MPCM-UKF on the same Table I realisations (issue 4's figure):
// each benchmark runs one estimator over seeds 1..50 of the default study (one 44-step track per
// iteration) and reports its time per step and its mean distance error over those realisations.
//   us_per_step: CPU time of one step in microseconds (printed with an "s" suffix by Google Benchmark's
//   inverted rate); error_m: mean over the 50 realisations of the mean distance error.
// The particle filter's count is the argument (error vs count: where it flattens is its ceiling).
// BM_ParticleFilterStep times the step alone (the filter built and initialised outside the timed loop), the
// figure to set beside ../shared/anchors/pf_numpy.py's step in one run: rssi_anchor_model is the anchor's
// model (noise on the heading alone), rssi the study's filter (roughening on all five components).
// BM_NeighbourParticleFilterStep times a step of the swarm's 3-D filter as its predictors take one (predict,
// a fix or an RSSI reading with the neighbour's aim, the position one step on), beside the 2-D step.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "acda/estimation/neighbour_particle_filter.hpp"
#include "acda/estimation/particle_filter.hpp"
#include "acda/sim/estimation_study.hpp"

namespace {

using acda::estimation::MeasurementMode;
constexpr int kRealisations = 50;

const std::vector<acda::sim::EstimationInputs>& study_inputs() {
  static const std::vector<acda::sim::EstimationInputs> inputs = [] {
    std::vector<acda::sim::EstimationInputs> all;
    for (int seed = 1; seed <= kRealisations; ++seed)
      all.push_back(acda::sim::make_estimation_inputs({}, {}, static_cast<std::uint64_t>(seed)));
    return all;
  }();
  return inputs;
}

void BM_Estimator(benchmark::State& state, const char* estimator, MeasurementMode mode) {
  acda::sim::EstimationStudyOptions options;
  if (state.range(0) > 0)
    options.particle_count = static_cast<int>(state.range(0));
  const std::size_t with_gps = mode != MeasurementMode::kRssi ? 1 : 0;
  double error_sum = 0.0;
  long steps = 0;
  int index = 0;
  for (auto _ : state) {
    const acda::sim::EstimationInputs& inputs =
        study_inputs()[static_cast<std::size_t>(index % kRealisations)];
    const auto filter = acda::sim::make_study_estimator(estimator, {}, options, inputs.realization.seed);
    const auto track = acda::estimation::estimate_track(
        *filter, inputs.initial_mean, inputs.initial_covariance, inputs.observations[with_gps], mode);
    double error = 0.0;
    for (std::size_t k = 1; k < track.size(); ++k)
      error += (track[k] - inputs.remote_truth[k]).head<2>().norm() / static_cast<double>(track.size() - 1);
    error_sum += error;
    steps += static_cast<long>(track.size()) - 1;
    ++index;
  }
  state.counters["error_m"] = error_sum / index;
  state.counters["us_per_step"] = benchmark::Counter(
      static_cast<double>(steps) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void particle_counts(benchmark::internal::Benchmark* b) {
  for (int count : {1000, 2000, 4000, 10000, 32000})
    b->Arg(count);
  b->Iterations(kRealisations)->Unit(benchmark::kMillisecond);
}
void fixed(benchmark::internal::Benchmark* b) {
  b->Arg(0)->Iterations(kRealisations)->Unit(benchmark::kMillisecond);
}

/// The particle filter as the study makes it (its roughening on all five components).
std::unique_ptr<acda::estimation::RemoteEstimator> study_filter(int particles, std::uint64_t seed) {
  acda::sim::EstimationStudyOptions options;
  options.particle_count = particles;
  return acda::sim::make_study_estimator("particle filter", {}, options, seed);
}

/// The particle filter of ../shared/anchors/pf_numpy.py's model: the study's scenario, with noise on the
/// heading alone (0.01 rad a step, the anchor's), so that both draw the same random numbers per particle.
std::unique_ptr<acda::estimation::RemoteEstimator> anchor_model_filter(int particles, std::uint64_t seed) {
  const acda::sim::Scenario scenario;
  const acda::sim::UavConfig& remote = scenario.uavs[1];  // UAV 2
  acda::estimation::ParticleFilterOptions options;
  options.mobility = remote.mobility;
  options.step_s = scenario.step_s;
  options.particle_count = particles;
  options.gps_noise_std_m = remote.gps.noise_std_m;
  options.rssi = acda::sim::scenario_rssi(scenario);
  options.roughening = {0.0, 0.01, 0.0, 0.0};
  options.seed = seed;
  return std::make_unique<acda::estimation::ParticleFilter>(options);
}

using FilterFactory = std::unique_ptr<acda::estimation::RemoteEstimator> (*)(int, std::uint64_t);

/// One step of the particle filter on realisation 1's observations, in order; at the track's end the filter
/// is initialised again with the timer paused.
void BM_ParticleFilterStep(benchmark::State& state, MeasurementMode mode, FilterFactory make_filter) {
  const acda::sim::EstimationInputs& inputs = study_inputs().front();
  const std::size_t with_gps = mode != MeasurementMode::kRssi ? 1 : 0;
  std::vector<acda::estimation::RemoteObservation> observations;
  for (const auto& observation : inputs.observations[with_gps])
    observations.push_back(acda::estimation::restrict_to(observation, mode));
  const auto filter = make_filter(static_cast<int>(state.range(0)), inputs.realization.seed);
  filter->initialize(inputs.initial_mean, inputs.initial_covariance);
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == observations.size()) {
      state.PauseTiming();
      filter->initialize(inputs.initial_mean, inputs.initial_covariance);
      k = 0;
      state.ResumeTiming();
    }
    filter->step(observations[k++]);
    benchmark::DoNotOptimize(filter->state());
  }
  state.counters["us_per_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

/// One neighbour's 3-D flight of the swarm's default processes (44 steps from (40, 0, 100) heading +y) and
/// its fixes, from seed 1.
struct NeighbourFlight {
  std::vector<Eigen::Vector3d> truth;
  std::vector<Eigen::Vector3d> fixes;
};

NeighbourFlight neighbour_flight(const acda::estimation::NeighbourParticleFilterOptions& options) {
  acda::Rng maneuvers = acda::make_stream(1, 1), climbs = acda::make_stream(1, 2),
            gps = acda::make_stream(1, 3);
  constexpr int kSteps = 44;
  const auto schedule =
      acda::model::sample_maneuver_schedule(options.mobility, kSteps, options.step_s, maneuvers);
  const auto climb = acda::model::sample_climb_schedule(options.vertical, kSteps, options.step_s, climbs);
  NeighbourFlight flight;
  acda::model::UavState3d state(40.0, 0.0, M_PI / 2, 100.0);
  for (int k = 0; k < kSteps; ++k) {
    const auto index = static_cast<std::size_t>(k);
    flight.truth.push_back(acda::model::position_of(state));
    flight.fixes.push_back(*acda::model::measure_gps_3d(state, options.gps, k * options.step_s, gps));
    state = acda::model::step_flight_3d(state, schedule.maneuvers[index], climb.climb_rates_mps[index],
                                        options.vertical, options.step_s);
  }
  return flight;
}

/// A step of the swarm's neighbour filter: predict, a fix (gps) or an RSSI reading with the neighbour's aim
/// (rssi), the position one step on; re-initialised with the timer paused at the flight's end.
void BM_NeighbourParticleFilterStep(benchmark::State& state, bool rssi) {
  acda::estimation::NeighbourParticleFilterOptions options;
  options.vertical.climb_rate_std_mps = 1.0;  // the swarm's climbs
  options.particle_count = static_cast<int>(state.range(0));
  const NeighbourFlight flight = neighbour_flight(options);
  const acda::model::PanTiltAntenna antenna;
  const acda::model::LinkBudget link;
  const Eigen::Vector3d here(0.0, 0.0, 100.0);
  acda::estimation::NeighbourParticleFilter filter(options);
  const auto start = [&] {
    filter.initialize(acda::model::UavState(40.0, 0.0, M_PI / 2),
                      Eigen::Vector3d(1.0, 1.0, 0.01).asDiagonal(), 100.0, 4.0);
  };
  start();
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == flight.truth.size()) {
      state.PauseTiming();
      start();
      k = 0;
      state.ResumeTiming();
    }
    filter.predict();
    if (rssi) {
      const acda::model::Pointing axis = acda::model::direction_to(here, flight.truth[k]);
      const acda::model::Pointing back = acda::model::direction_to(flight.truth[k], here);
      const double reading =
          acda::model::rssi_dbm(link, {here, axis, &antenna}, {flight.truth[k], back, &antenna});
      filter.update_rssi(reading, {here, axis, &antenna, &antenna.pattern, &link, back});
    } else {
      filter.update_gps(flight.fixes[k]);
    }
    benchmark::DoNotOptimize(filter.predicted_position());
    ++k;
  }
  state.counters["us_per_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK_CAPTURE(BM_NeighbourParticleFilterStep, gps, false)
    ->Arg(2000)
    ->Arg(10000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_NeighbourParticleFilterStep, rssi, true)
    ->Arg(2000)
    ->Arg(10000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ParticleFilterStep, rssi, MeasurementMode::kRssi, study_filter)
    ->Arg(1000)
    ->Arg(2000)
    ->Arg(10000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ParticleFilterStep, rssi_anchor_model, MeasurementMode::kRssi, anchor_model_filter)
    ->Arg(2000)
    ->Arg(10000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ParticleFilterStep, gps, MeasurementMode::kGps, study_filter)
    ->Arg(2000)
    ->Arg(10000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Estimator, mpcm_ukf_mpcm_gps, "mpcm-ukf moment-matched", MeasurementMode::kGps)
    ->Apply(fixed);
BENCHMARK_CAPTURE(BM_Estimator, mpcm_ukf_monte_carlo_gps, "mpcm-ukf moment-matched monte carlo",
                  MeasurementMode::kGps)
    ->Apply(fixed);
BENCHMARK_CAPTURE(BM_Estimator, mpcm_ukf_unscented_gps, "mpcm-ukf moment-matched unscented",
                  MeasurementMode::kGps)
    ->Apply(fixed);
BENCHMARK_CAPTURE(BM_Estimator, mpcm_ukf_paper_gps, "mpcm-ukf paper", MeasurementMode::kGps)->Apply(fixed);
BENCHMARK_CAPTURE(BM_Estimator, particle_filter_gps, "particle filter", MeasurementMode::kGps)
    ->Apply(particle_counts);
// RSSI only: the GPS-denied learned controller's tracker after learning (control.particle_filter_particles).
BENCHMARK_CAPTURE(BM_Estimator, mpcm_ukf_mpcm_rssi, "mpcm-ukf moment-matched", MeasurementMode::kRssi)
    ->Apply(fixed);
BENCHMARK_CAPTURE(BM_Estimator, particle_filter_rssi, "particle filter", MeasurementMode::kRssi)
    ->Apply(particle_counts);
BENCHMARK_CAPTURE(BM_Estimator, mpcm_ukf_mpcm_fused, "mpcm-ukf moment-matched", MeasurementMode::kFused)
    ->Apply(fixed);
BENCHMARK_CAPTURE(BM_Estimator, particle_filter_fused, "particle filter", MeasurementMode::kFused)
    ->Apply(particle_counts);
