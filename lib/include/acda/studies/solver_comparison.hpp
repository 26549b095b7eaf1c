#pragma once
// The solver comparison (`acda compare-solvers`): the runs, repetition by repetition, so that the repetitions
// can run on threads and on MPI ranks: repetition r (seed r + 1) of every environment fitter on every data
// setting, and problem r of every problem set for every policy optimiser from every start. The tables' rows
// come from the runs of all repetitions merged in repetition order: the same, bit for bit, whatever the
// threads and ranks (wall times aside). The fitters and optimisers are those registered when it runs (the
// solver back-ends: acda::solvers::register_solvers(); and any a user adds).
// - Fitters: a stream of synthetic samples of UAV 1's link (its antenna in the config is the truth,
//   learning/synthetic_samples.hpp) for each setting of data_settings(): RSSI noise and outliers with the
//   antenna sweeping across its beam, and at 2 dB geometries that identify less (a narrow sweep, a steady aim
//   at the line of sight or at the optimum); the same seeds for every fitter. Each run is judged on its last
//   window of samples against that window's global least-squares minimum
//   (learning/least_squares_minimum.hpp): the estimator's error (minimum - truth) apart from the solver's
//   (estimate - minimum); the run solves its problem when its RMS residual is within fit_tolerance_db of the
//   minimum's. Robust fitters (Huber, Cauchy) minimise another cost: against the least-squares minimum their
//   difference is their estimator's.
// - Policy optimisers: value functions of eq. (25) from policy_problems.hpp (random geometries and the
// study's
//   flights, at several look-ahead lengths and backends), each against a verified reference maximum, every
//   optimiser from each start of start_fractions.
#include <string>
#include <vector>

#include "acda/sim/parallel.hpp"
#include "acda/sim/scenario.hpp"
#include "acda/studies/performance_profile.hpp"
#include "acda/studies/policy_problems.hpp"

namespace acda::studies {

/// The settings of the solver comparison (`acda compare-solvers`).
struct SolverComparisonSettings {
  int samples = 60;      ///< per fitter run, >= 3
  int repetitions = 20;  ///< seeds per data setting (fitters) and problems per problem set (optimisers), >= 1
  int ceres_window = 20;  ///< samples of the Ceres fitters' sliding window (at least 3 are used)
  /// A policy optimiser's call is a wrong answer when its value falls short of the reference maximum by more
  /// than value_tolerance x max(|maximum|, 1 dBm): relative, > 0 and < 1. Also the tolerance within which
  /// the reference's grid and its check must agree.
  double value_tolerance = 1e-6;
  /// A fitter's run solves its problem when its RMS residual on its last window is at most this much (dB)
  /// above the window's global least-squares minimum's; > 0.
  double fit_tolerance_db = 0.01;
  std::vector<int> look_ahead_steps{5, 1, 10};             ///< N of the problem sets, each in [1, 50]
  std::vector<std::string> backends{"mpcm", "unscented"};  ///< of the problem sets, registered backends
  /// Each optimiser starts from rate fraction x the motor limit, each fraction in [-1, 1].
  std::vector<double> start_fractions{0.0, -0.5, 0.5};
  /// The registered optimiser that checks each reference maximum ("" for none).
  std::string reference_check = "GN_DIRECT_L";
  int jobs = 0;  ///< threads (0: every core); the tables do not depend on it
  /// Throws acda::InvalidArgument naming `prefix` + the field (the command line's "--": --samples, ...,
  /// --value-tolerance, --look-ahead-steps).
  void validate(const std::string& prefix = "solver_comparison.") const;
  /// The problem sets of look_ahead_steps x backends.
  std::vector<PolicyProblemSet> problem_sets() const;
};

/// One setting of the fitters' synthetic data: the noise and the pointing.
struct DataSetting {
  std::string name;                  ///< its label in the table
  double noise_db;                   ///< the RSSI noise's standard deviation (dB)
  double outlier_probability;        ///< of each sample, in [0, 1]
  double sweep_amplitude_rad = 0.5;  ///< the own antenna's sweep across its beam (0: a steady aim)
  bool aim_at_optimum = true;        ///< the sweep's centre: the optimum (true) or the line of sight
};
/// RSSI noise 0..4 dB, then 2 dB with 10 % outliers (all sweeping +-0.5 rad about the optimum); then at 2 dB
/// a +-0.1 rad sweep, a steady aim at the line of sight (rank 1) and one at the optimum (G_max alone).
std::vector<DataSetting> data_settings();

/// |a - b| of each environment parameter.
struct ParameterErrors {
  double gain_max_dbi = 0.0;  ///< of G_max (dB)
  double gain_min_dbi = 0.0;  ///< of G_min (dB)
  double shift_rad = 0.0;     ///< of theta_env (rad, wrapped)
};

/// One fitter on one repetition of one data setting.
struct FitterRun {
  ParameterErrors error;            ///< the final estimate against the truth
  ParameterErrors estimator_error;  ///< the last window's least-squares minimum against the truth
  ParameterErrors solver_error;     ///< the final estimate against that minimum
  /// The final estimate's RMS residual on the last window is within settings.fit_tolerance_db of the
  /// least-squares minimum's.
  bool solved = false;
  /// Another basin of the window's least-squares problem fits within the tolerance as well (ambiguous).
  bool ambiguous = false;
  /// The identifiability of the last window at the truth (identifiability.hpp), in [0, 1].
  double reciprocal_condition = 0.0;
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
  std::vector<std::string> problem_sets;                 ///< the names of the optimisers' problem sets
  int starts = 1;                                        ///< starts per optimiser and problem
  std::vector<std::vector<FitterRun>> fitters;           ///< [data setting x fitter name][repetition]
  std::vector<std::vector<PolicyReference>> references;  ///< [problem set][repetition]
  /// [(optimizer name x problem set) x start][repetition]: optimizer_call_index().
  std::vector<std::vector<OptimizerCall>> optimizers;
  /// The row of `optimizers` of optimiser o, problem set s, start t.
  std::size_t optimizer_call_index(std::size_t o, std::size_t s, std::size_t t) const {
    return (o * problem_sets.size() + s) * static_cast<std::size_t>(starts) + t;
  }
};

/// Repetitions [first_repetition, first_repetition + count) of every fitter and optimiser, on
/// settings.jobs threads; `progress` (completed, total) after each fitter run and optimiser call.
SolverComparisonRuns run_solver_comparison(const sim::Scenario& scenario,
                                           const SolverComparisonSettings& settings, int first_repetition,
                                           int count, const sim::IndexProgress& progress = {});

/// Consecutive blocks of repetitions run apart (e.g. on MPI ranks), as one: `parts` in repetition order.
/// Throws std::invalid_argument for no parts or parts of different solvers or problem sets.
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
  ParameterErrors estimator_error;  ///< mean |least-squares minimum - truth| over runs
  ParameterErrors solver_error;     ///< mean |final - least-squares minimum| over runs
  ///@{
  /// The back-end's iterations per fitting update, and the wall time per sample fed (us).
  double iterations_per_update = 0.0, time_per_update_us = 0.0;
  ///@}
  /// The median over runs of the last window's reciprocal condition at the truth: near 0, the data do not
  /// identify the three parameters.
  double median_reciprocal_condition = 0.0;
  ///@{
  /// Over every run: the updates that fitted, those that failed, the steps on a (near) singular system.
  long updates = 0, failures = 0, ill_conditioned_steps = 0;
  ///@}
  ///@{
  /// The runs, those that solved their window's problem, those whose problem is ambiguous.
  int runs = 0, solved = 0, ambiguous = 0;
  ///@}
};

/// One row of the optimisers' table: one policy optimiser over the problems of one or every problem set.
struct OptimizerRow {
  std::string optimizer;  ///< its name
  std::string problems;   ///< the problem set's name, or "all"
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
/// The optimisers' rows over every problem and start, in repetition order.
std::vector<OptimizerRow> optimizer_rows(const SolverComparisonRuns& runs);
/// The optimisers' rows per problem set: for each set, every optimiser.
std::vector<OptimizerRow> optimizer_rows_by_set(const SolverComparisonRuns& runs);

/// The optimisers' performance profile over every problem and start, in evaluations: a call that failed or
/// gave a wrong answer did not solve its problem. Solvers in the order of optimizer_rows.
PerformanceProfile optimizer_profile(const SolverComparisonRuns& runs);
/// The same problems' data profile (one variable: a simplex gradient is 2 evaluations).
DataProfile optimizer_data_profile(const SolverComparisonRuns& runs);
/// The fitters' performance profile over every data setting and repetition, in back-end iterations over the
/// run: a run that did not solve its window's problem did not solve it. Solvers in registry order.
PerformanceProfile fitter_profile(const SolverComparisonRuns& runs);
/// The same problems' data profile (three parameters: a simplex gradient is 4 iterations).
DataProfile fitter_data_profile(const SolverComparisonRuns& runs);

}  // namespace acda::studies
