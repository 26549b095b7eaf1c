#pragma once
// Bad measurement streams (issue 7): a realistic flight of the Table I study (lib/sim), its remote
// observations corrupted at chosen steps, and a run of a study estimator on them that checks every estimate.
#include <functional>
#include <string>
#include <vector>

#include "acda/estimation/remote_estimator.hpp"
#include "acda/sim/estimation_study.hpp"

namespace acda::hardening {

/// The flight of `seed` over `duration_s` (the default scenario otherwise) and the study's default options.
struct Flight {
  sim::Scenario scenario;
  sim::EstimationStudyOptions options;
  sim::EstimationInputs inputs;
};
Flight make_flight(std::uint64_t seed, double duration_s);

/// What the estimator's own summary counted (0 where it has no such count).
struct Counts {
  long rejected = 0;      ///< NaN/Inf values dropped
  long gated = 0;         ///< beyond the innovation gate (raw GPS: refused as implausible)
  long screened = 0;      ///< RSSI values dropped by the outlier screen
  long recoveries = 0;    ///< gate recoveries
  long predict_only = 0;  ///< steps without a usable measurement
};
Counts counts_of(const estimation::RemoteEstimator& estimator);

/// One run: the distance error at each step 1..K-1, whether every state was finite and every covariance
/// positive definite (an LLT succeeds), and the counts.
struct EstimatorRun {
  std::vector<double> error_m;
  bool all_finite = true;
  bool all_positive_definite = true;
  Counts counts;
  /// The mean error over steps [from, to) of error_m.
  double mean_error_m(std::size_t from, std::size_t to) const;
};

/// The observations of `flight` (with the local filter's GPS track) restricted to `mode`, then `corrupt`
/// applied to them (index i is step i + 1), run through the study's estimator `label`.
EstimatorRun run_estimator(
    const Flight& flight, const std::string& label, estimation::MeasurementMode mode,
    const std::function<void(std::vector<estimation::RemoteObservation>&)>& corrupt = {});

}  // namespace acda::hardening
