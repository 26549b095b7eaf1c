#pragma once
// One long flight checked for numerical health (by default 24 hours, 86,400 steps at 1 s): every
// closed-loop arm flies the flight of one seed, and the study's remote estimators (estimation_study.hpp)
// run on its oracle-driven observations. At every step the states, antenna headings, RSSI, commands and the
// learned controllers' estimates must be finite, and every estimator's covariance positive definite: the
// smallest eigenvalue of its symmetric part > 0 (a non-finite covariance counts as not positive definite).
// Memory: one arm's realisation at a time (its step records and, for a learned controller, its trace) and
// the estimators' inputs, O(steps) of a few hundred bytes per step; per-step estimates are not kept but
// handed to an observer (to stream them to a file).
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "acda/sim/estimation_study.hpp"
#include "acda/sim/experiment.hpp"
#include "acda/sim/metrics.hpp"
#include "acda/sim/scenario.hpp"

namespace acda::sim {

/// The options of the long-flight health check.
struct LongFlightOptions {
  /// Estimator labels of estimation_rows() (not the local filter), each run in every mode it has there.
  std::vector<std::string> estimators = default_long_flight_estimators();
  EstimationStudyOptions estimation;  ///< initial errors, Monte Carlo points (first_seed etc. unused)
  /// Throws acda::InvalidArgument naming `prefix` + the field (an unknown estimator label).
  void validate(const std::string& prefix = "long_flight.") const;
  /// Every remote estimator of Table I that carries a covariance but the particle filter, whose 10,000
  /// particles a step cost far more than the others over a day-long flight (papers/liu2020/FINDINGS.md).
  static std::vector<std::string> default_long_flight_estimators();
};

/// One closed-loop arm over the flight.
struct ArmHealth {
  std::string arm;             ///< the arm's name
  long steps = 0;              ///< steps flown
  long non_finite_steps = 0;   ///< steps with a non-finite learned estimate or command (the flight is finite)
  RealizationMetrics metrics;  ///< the flight's metrics (Table II's, over all steps)
};

/// One estimator in one mode over the flight.
struct EstimatorHealth {
  EstimationRowKey key;                  ///< the estimator and mode
  std::string description;               ///< the estimator's name()
  long steps = 0;                        ///< steps estimated
  long non_finite_steps = 0;             ///< a non-finite state or covariance
  long not_positive_definite_steps = 0;  ///< smallest eigenvalue <= 0, or not finite
  /// Over every step's finite covariance (0 when none is: every step is then counted non-finite).
  double min_eigenvalue = std::numeric_limits<double>::infinity();
  double max_eigenvalue = 0.0;  ///< the largest eigenvalue over every step's finite covariance
  /// The UKF's own counts of repairs and resets (0 for filters without).
  long covariance_repairs = 0, covariance_resets = 0;  ///< the UKF's own counts (0 for filters without)
  /// The innovation gate's counts of gated parts and recoveries (innovation_gate.hpp).
  long gated_measurements = 0, gate_recoveries = 0;  ///< the innovation gate's (innovation_gate.hpp)
  long screened_rssi = 0;                            ///< RSSI values the outlier screen dropped
  double mean_error_m = 0.0;  ///< over the steps 1..K-1 with a finite estimate (0 when none has one)
};

/// The health of one long flight: every arm and every estimator.
struct LongFlightHealth {
  std::uint64_t seed = 0;                    ///< the flight's seed
  int steps = 0;                             ///< K of the flight
  std::vector<ArmHealth> arms;               ///< in the order of the arms given
  std::vector<EstimatorHealth> estimators;   ///< in row order
  long local_filter_non_finite_steps = 0;    ///< of the local UAV's own filter, with and without GPS
  double time_s = 0.0;                       ///< wall time (s)
  long non_finite_steps() const;             ///< over arms, estimators and the local filter
  long not_positive_definite_steps() const;  ///< over estimators
  /// No non-finite step and no covariance that is not positive definite.
  bool healthy() const { return non_finite_steps() == 0 && not_positive_definite_steps() == 0; }
  std::string report() const;  ///< one line per arm and per estimator
};

/// Called for every estimator and step 0..K-1 with its estimate, in row order then step order.
using EstimatorStepObserver =
    std::function<void(const EstimatorHealth& row, int step, const model::UavState& estimate,
                       const Eigen::Matrix3d& covariance)>;

/// Flies every arm on `seed`, then runs options.estimators on the flight. Validates the scenario and the
/// options.
LongFlightHealth check_long_flight(const Scenario& scenario, std::uint64_t seed,
                                   const std::vector<ExperimentArm>& arms, const LongFlightOptions& options,
                                   const EstimatorStepObserver& observer = {});

}  // namespace acda::sim
