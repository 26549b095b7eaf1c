#pragma once
// The solver comparison (`acda compare-solvers`): the runs, repetition by repetition, so that the repetitions
// can run on threads and on MPI ranks: repetition r (seed r + 1) of every environment fitter on every data
// setting, and value function r of every policy optimiser. The tables' rows come from the runs of all
// repetitions merged in repetition order: the same, bit for bit, whatever the threads and ranks (wall times
// aside). The fitters and optimisers are those registered when it runs (the solver back-ends:
// acda::solvers::register_solvers(); and any a user adds).
// - Fitters: a stream of synthetic samples of UAV 1's link (its antenna in the config is the truth; the own
//   antenna sweeps across its beam, learning/synthetic_samples.hpp) for each setting of data_settings(), the
//   same seeds for every fitter. Reported: the final estimate's error against the truth, iterations and time
//   per update, failures.
// - Policy optimisers: value functions of eq. (25) on random geometries, each against a reference maximiser
//   (a dense grid refined by golden section). Reported: rate error, value shortfall, evaluations and time per
//   call, failures.
#include <string>
#include <vector>

#include "acda/sim/parallel.hpp"
#include "acda/sim/scenario.hpp"
#include "acda/studies/performance_profile.hpp"

namespace acda::studies {

/// The settings of the solver comparison (`acda compare-solvers`).
struct SolverComparisonSettings {
  int samples = 60;       ///< per fitter run, >= 3
  int repetitions = 20;   ///< seeds per data setting (fitters) and value functions (optimisers), >= 1
  int ceres_window = 20;  ///< samples of the Ceres fitters' sliding window (at least 3 are used)
  /// A policy optimiser's call is a wrong answer when its value falls short of the reference maximum by more
  /// than value_tolerance x max(|maximum|, 1 dBm): relative, > 0 and < 1.
  double value_tolerance = 1e-6;
  int jobs = 0;  ///< threads (0: every core); the tables do not depend on it
  /// Throws acda::InvalidArgument naming `prefix` + the field (the command line's "--": --samples, ...,
  /// --value-tolerance).
  void validate(const std::string& prefix = "solver_comparison.") const;
};

/// One setting of the fitters' synthetic data.
struct DataSetting {
  std::string name;            ///< its label in the table
  double noise_db;             ///< the RSSI noise's standard deviation (dB)
  double outlier_probability;  ///< of each sample, in [0, 1]
};
/// RSSI noise 0..4 dB, then 2 dB with 10 % outliers.
std::vector<DataSetting> data_settings();

/// One fitter on one repetition of one data setting.
struct FitterRun {
  ///@{
  /// |final - truth| of G_max (dBi), G_min (dBi) and theta_env (rad).
  double gain_max_error_dbi = 0.0, gain_min_error_dbi = 0.0, shift_error_rad = 0.0;
  ///@}
  double seconds = 0.0;  ///< in update() over the run
  ///@{
  /// Over the run: the back-end's iterations, the updates that fitted, those that failed (FitterTotals), the
  /// steps on a (near) singular system.
  long iterations = 0, updates = 0, failures = 0, ill_conditioned_steps = 0;
  ///@}
};

/// One policy optimiser on one value function, against the reference maximiser.
struct OptimizerCall {
  ///@{
  /// |rate - the reference's| (rad/s), max(reference value - value, 0) (dBm), the call's wall time (s).
  double rate_error_radps = 0.0, value_shortfall = 0.0, seconds = 0.0;
  ///@}
  long evaluations = 0;       ///< of the value function
  bool failed = false;        ///< the optimiser reported failure (its own error code)
  bool wrong_answer = false;  ///< its value short of the reference's beyond settings.value_tolerance
};

/// Every run of some repetitions of the solver comparison.
struct SolverComparisonRuns {
  std::vector<std::vector<FitterRun>> fitters;         ///< [data setting x fitter name][repetition]
  std::vector<std::vector<OptimizerCall>> optimizers;  ///< [optimizer name][repetition]
};

/// Repetitions [first_repetition, first_repetition + count) of every fitter and optimiser, on
/// settings.jobs threads; `progress` (completed, total) after each fitter run and optimiser call.
SolverComparisonRuns run_solver_comparison(const sim::Scenario& scenario,
                                           const SolverComparisonSettings& settings, int first_repetition,
                                           int count, const sim::IndexProgress& progress = {});

/// Consecutive blocks of repetitions run apart (e.g. on MPI ranks), as one: `parts` in repetition order.
/// Throws std::invalid_argument for no parts or parts of different solvers.
SolverComparisonRuns merge_solver_comparison_runs(std::vector<SolverComparisonRuns> parts);

/// One row of the fitters' table: one fitter on one data setting over every repetition.
struct FitterRow {
  ///@{
  /// The fitter's name and the data setting's.
  std::string fitter, data;
  ///@}
  ///@{
  /// |final - truth| of G_max (dBi), G_min (dBi) and theta_env (rad), mean over runs.
  double gain_max_error_dbi = 0.0, gain_min_error_dbi = 0.0, shift_error_rad = 0.0;
  ///@}
  ///@{
  /// The back-end's iterations per fitting update, and the wall time per sample fed (us).
  double iterations_per_update = 0.0, time_per_update_us = 0.0;
  ///@}
  ///@{
  /// Over every run: the updates that fitted, those that failed, the steps on a (near) singular system.
  long updates = 0, failures = 0, ill_conditioned_steps = 0;
  ///@}
};

/// One row of the optimisers' table: one policy optimiser over every value function.
struct OptimizerRow {
  std::string optimizer;  ///< its name
  ///@{
  /// The mean and largest |rate - the reference's| (rad/s), and the mean value shortfall (dBm).
  double mean_rate_error_radps = 0.0, max_rate_error_radps = 0.0, mean_value_shortfall = 0.0;
  ///@}
  ///@{
  /// Evaluations of the value function and wall time (us) per call.
  double evaluations_per_call = 0.0, time_per_call_us = 0.0;
  ///@}
  ///@{
  /// The calls that failed (the optimiser's own error codes), and all calls.
  int failures = 0, calls = 0;
  ///@}
  /// The calls that returned, without failing, a value short of the reference's
  /// (OptimizerCall::wrong_answer).
  int wrong_answers = 0;
};

/// The tables' rows from every repetition's runs, summed in repetition order.
std::vector<FitterRow> fitter_rows(const SolverComparisonRuns& runs, int samples);
/// The optimisers' rows from every repetition's runs, in repetition order.
std::vector<OptimizerRow> optimizer_rows(const SolverComparisonRuns& runs);

/// The optimisers' performance profile over the value functions, in evaluations: a call that failed or gave a
/// wrong answer did not solve its problem. Solvers in the order of optimizer_rows.
PerformanceProfile optimizer_profile(const SolverComparisonRuns& runs);

}  // namespace acda::studies
