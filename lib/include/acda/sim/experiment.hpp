#pragma once
// Experiments over many realisations (Section V, Table II): R realisations with seeds s..s+R-1 of several
// controllers ("arms") on the same seeds, so that their metrics are paired. Every realisation gets freshly
// made controllers: its result depends on its seed alone, and realisations share no mutable state (they
// may run in any order, or in parallel).
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "acda/control/antenna_controller.hpp"
#include "acda/sim/metrics.hpp"
#include "acda/sim/scenario.hpp"
#include "acda/sim/simulator.hpp"

namespace acda::sim {

/// Makes the controller of UAV `uav` (0 or 1) for one realisation of `scenario`.
using ControllerFactory =
    std::function<std::unique_ptr<control::AntennaController>(const Scenario& scenario, int uav)>;

/// One controller design, run on both UAVs (each UAV its own instance).
struct ExperimentArm {
  std::string name;        ///< the arm's name in tables ("oracle", "learned-fused")
  ControllerFactory make;  ///< makes each UAV's controller
};

/// The options of an experiment over many realisations.
struct ExperimentOptions {
  std::uint64_t first_seed = 1;  ///< s: the seeds are s..s+R-1
  int realizations = 10;         ///< R, >= 1 (the paper: 10).
  int metrics_from_step = 0;     ///< the metrics average steps [from, K), >= 0.
  int jobs = 1;                  ///< threads (0: every core); the result does not depend on it.
  /// Throws acda::InvalidArgument naming `prefix` + the field (the seeds must not pass 2^64 - 1).
  void validate(const std::string& prefix = "experiment.") const;
};

/// One realisation with its controllers, which keep what they recorded (traces of learned controllers).
struct RealizationRun {
  Realization realization;  ///< the simulated realisation
  std::array<std::unique_ptr<control::AntennaController>, kUavCount> controllers;  ///< UAV 1's and UAV 2's
};
/// The realisation of `seed` simulated with fresh controllers of `arm` on both UAVs. Validates nothing.
RealizationRun run_realization(const Scenario& scenario, const ExperimentArm& arm, std::uint64_t seed);

/// A mean over realisations with its standard error.
struct MeanWithError {
  double mean = 0.0;            ///< the sample mean
  double standard_error = 0.0;  ///< of the mean: sample standard deviation / sqrt(R); 0 for R = 1.
};
/// The mean of `values` and its standard error (both 0 for no values).
MeanWithError mean_with_error(const std::vector<double>& values);

/// One arm's metrics over the realisations (Table II's row).
struct ArmSummary {
  std::string name;                                        ///< the arm's name
  MeanWithError rssi_true_dbm;                             ///< the noise-free RSSI (dBm)
  std::array<MeanWithError, kUavCount> rssi_measured_dbm;  ///< at each receiver, with its noise (dBm)
  std::array<MeanWithError, kUavCount> antenna_error_rad;  ///< each UAV's mean antenna error (rad)
  MeanWithError antenna_error_both_rad;                    ///< of the per-realisation mean over both UAVs.
};

/// An experiment's metrics: every arm on every realisation, and the arms' summaries.
struct ExperimentResult {
  std::vector<std::string> arms;                         ///< the arms' names, in order
  std::vector<std::uint64_t> seeds;                      ///< of the realisations, in order
  std::vector<std::vector<RealizationMetrics>> metrics;  ///< [arm][realisation]
  std::vector<ArmSummary> summaries;                     ///< [arm]
  double time_s = 0.0;                                   ///< wall time (s)

  /// The index of the arm named `name`; throws std::out_of_range when there is none.
  std::size_t arm_index(const std::string& name) const;
  /// Arm a's mean noise-free RSSI minus arm b's, realisation by realisation (paired), with its error.
  MeanWithError paired_rssi_difference(std::size_t a, std::size_t b) const;
  std::string report() const;  ///< a table, one line per arm.
};
/// Writes result.report().
std::ostream& operator<<(std::ostream& out, const ExperimentResult& result);

/// Called after each realisation of each arm, one call at a time: (completed, total).
using ExperimentProgress = std::function<void(int completed, int total)>;

/// Runs every arm on seeds first_seed .. first_seed + R - 1, on options.jobs threads (the factories and
/// controllers must then share no mutable state). Validates the scenario and the options.
ExperimentResult run_experiment(const Scenario& scenario, const std::vector<ExperimentArm>& arms,
                                const ExperimentOptions& options, const ExperimentProgress& progress = {});

/// The experiment of consecutive blocks of seeds run apart (e.g. on MPI ranks), as one: `parts` in seed
/// order, with the same arms. Throws std::invalid_argument for no parts or different arms.
ExperimentResult merge_experiment_results(std::vector<ExperimentResult> parts);

}  // namespace acda::sim
