#include "bad_streams.hpp"

#include <Eigen/Cholesky>

#include "acda/estimation/imm_estimator.hpp"
#include "acda/estimation/particle_filter.hpp"
#include "acda/estimation/raw_gps.hpp"
#include "acda/estimation/switching_estimator.hpp"

namespace acda::hardening {

Flight make_flight(std::uint64_t seed, double duration_s) {
  Flight flight;
  flight.scenario.duration_s = duration_s;
  flight.inputs = sim::make_estimation_inputs(flight.scenario, flight.options, seed);
  return flight;
}

Counts counts_of(const estimation::RemoteEstimator& estimator) {
  using namespace estimation;
  if (const auto* e = dynamic_cast<const RandomSwitchingEstimator*>(&estimator)) {
    const SwitchingEstimatorSummary s = e->summary();
    return {s.rejected_measurements, s.ukf.gated_measurements, s.screened_rssi, s.ukf.gate_recoveries,
            s.predict_only_steps};
  }
  if (const auto* e = dynamic_cast<const ImmEstimator*>(&estimator)) {
    const ImmSummary s = e->summary();
    return {s.rejected_measurements, s.ukf.gated_measurements, s.screened_rssi, s.ukf.gate_recoveries,
            s.predict_only_steps};
  }
  if (const auto* e = dynamic_cast<const ParticleFilter*>(&estimator)) {
    const ParticleFilterSummary s = e->summary();
    return {s.rejected_measurements, s.gated_measurements, s.screened_rssi, s.gate_recoveries,
            s.predict_only_steps};
  }
  if (const auto* e = dynamic_cast<const RawGpsReference*>(&estimator))
    return {e->rejected_fixes(), e->implausible_fixes(), 0, 0, e->held_steps()};
  return {};
}

double EstimatorRun::mean_error_m(std::size_t from, std::size_t to) const {
  double sum = 0.0;
  for (std::size_t k = from; k < to; ++k)
    sum += error_m[k];
  return sum / static_cast<double>(to - from);
}

EstimatorRun run_estimator(const Flight& flight, const std::string& label, estimation::MeasurementMode mode,
                           const std::function<void(std::vector<estimation::RemoteObservation>&)>& corrupt) {
  const sim::EstimationInputs& inputs = flight.inputs;
  // The local filter's track with its GPS, except GPS-denied (rssi), as the study.
  const std::size_t track = mode == estimation::MeasurementMode::kRssi ? 0 : 1;
  std::vector<estimation::RemoteObservation> observations;
  for (const estimation::RemoteObservation& o : inputs.observations[track])
    observations.push_back(estimation::restrict_to(o, mode));
  if (corrupt)
    corrupt(observations);
  const auto estimator = sim::make_study_estimator(label, flight.scenario, flight.options, 1);
  estimator->initialize(inputs.initial_mean, inputs.initial_covariance);
  EstimatorRun result;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    estimator->step(observations[i]);
    const model::UavState state = estimator->state();
    const Eigen::Matrix3d covariance = estimator->covariance();
    result.all_finite = result.all_finite && state.allFinite() && covariance.allFinite();
    result.all_positive_definite =
        result.all_positive_definite && Eigen::LLT<Eigen::Matrix3d>(covariance).info() == Eigen::Success;
    result.error_m.push_back((state.head<2>() - inputs.remote_truth[i + 1].head<2>()).norm());
  }
  result.counts = counts_of(*estimator);
  return result;
}

}  // namespace acda::hardening
