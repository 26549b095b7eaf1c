#pragma once
// The estimation study of Section V (Table I, e1 and e2): R realisations with seeds s..s+R-1, each simulated
// once with both antennas driven by the oracle controller (so the RSSI is that of a well-aligned link, as the
// paper's Table I assumes), and on that one realisation every estimator of the remote UAV (UAV 2) in every
// measurement mode (GPS, RSSI, fused), plus the local UAV's own filter (UAV 1, known maneuver, own GPS: e1).
//
// The local UAV's estimate of itself gives the RSSI geometry's local position; the antenna headings are the
// recorded ones (each UAV knows its own; the remote one's is assumed shared over the link). The RSSI model
// of the estimators is the scenario's (given, true environment parameters). Each remote estimator starts
// from the remote truth plus a draw of N(0, diag(p, p, h)^2) (p, h: the initial stds below), with that
// covariance; the local filter starts at its truth. Every realisation builds its own estimators: its result
// depends on its seed alone and realisations share no mutable state (they may run in any order).
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "acda/estimation/remote_estimator.hpp"
#include "acda/registry.hpp"
#include "acda/sim/experiment.hpp"
#include "acda/sim/parallel.hpp"
#include "acda/sim/scenario.hpp"
#include "acda/sim/simulator.hpp"

namespace acda::sim {

/// Stream ids of the study's own draws, for make_stream(seed, id), apart from the simulator's RandomStream.
enum class EstimationStream : std::uint64_t {
  kInitialEstimate = 100,  ///< the remote estimators' initial error
  kParticleFilter = 101,   ///< the particle filter's seed
};

/// The row label of the local UAV's own filter (e1 of Table I), with and without its GPS.
inline constexpr const char* kLocalFilterLabel = "local ukf";

/// The remote estimators of Table I, its rows in this order: mpcm-ukf paper, mpcm-ukf moment-matched,
/// mpcm-ukf moment-matched monte carlo, mpcm-ukf moment-matched unscented, imm, particle filter, raw gps.
const std::vector<std::string>& table1_estimators();

/// The options of the estimation study (Table I).
struct EstimationStudyOptions {
  std::uint64_t first_seed = 1;              ///< s: the realisations' seeds are s..s+R-1
  int realizations = 10;                     ///< R, >= 1 (the paper: 10)
  int traced_realization = 0;                ///< in [0, R): the realisation whose per-step estimates are kept
  int particle_count = 10000;                ///< of the particle filter, >= 1
  double particle_resample_threshold = 0.5;  ///< ESS fraction, in [0, 1]
  int monte_carlo_points = 100;              ///< of the MPCM-UKF's Monte Carlo backend, >= 1
  double initial_position_std_m = 1.0;       ///< in ranges::kInitialPositionStdM
  double initial_heading_std_rad = 0.1;      ///< in ranges::kInitialHeadingStdRad
  int jobs = 1;  ///< threads (0: every core); the result does not depend on it (times per step aside)
  /// The remote UAV's maneuver pdfs the estimators assume; empty: the scenario's true ones. The paper's
  /// Fig. 3 loop takes them from the intention estimator (estimated_mobility of intention_study.hpp).
  std::optional<model::MobilityModel> remote_mobility_belief;
  /// The remote estimators, by their names in remote_estimator_registry(): a row for each in each of its
  /// modes, in this order, then the local filter's two rows.
  std::vector<std::string> remote_estimators = table1_estimators();
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix = "estimation.") const;
};

/// One row of the table: one estimator in one measurement mode.
struct EstimationRowKey {
  std::string estimator;  ///< short label, e.g. "mpcm-ukf paper", "particle filter", "local ukf"
  estimation::MeasurementMode mode = estimation::MeasurementMode::kGps;  ///< the measurements it may use
  /// For the local UAV's filter, kGps is with its GPS (e1) and kRssi without (GPS-denied, predict only).
  bool operator==(const EstimationRowKey&) const = default;
};
/// "gps", "rssi", "fused"; the local filter's "own gps" / "no gps".
std::string mode_label(const EstimationRowKey& key);

/// One row on one realisation.
struct RowRealization {
  std::string description;                 ///< the estimator's own name(), its settings
  double mean_error_m = 0.0;               ///< mean distance error over steps 1..K-1
  double relative_error = 0.0;             ///< mean error / mean true separation (>= 1: diverged); Inf if NaN
  double seconds = 0.0;                    ///< wall time of the run
  std::vector<model::UavState> estimates;  ///< steps 0..K-1, on the traced realisation only
};

/// Every row's result on one realisation.
struct RealizationEstimates {
  std::uint64_t seed = 0;            ///< the realisation's seed
  int steps = 0;                     ///< K
  std::vector<RowRealization> rows;  ///< in the order of estimation_rows()
};

/// One row of the table over all realisations.
struct EstimationRow {
  EstimationRowKey key;               ///< the estimator and mode
  std::string description;            ///< the estimator's own name(), its settings
  MeanWithError error_m;              ///< of the per-realisation mean distance errors
  double worst_relative_error = 0.0;  ///< the largest over the realisations
  int diverged_realizations = 0;      ///< relative error >= 1
  double seconds_per_step = 0.0;      ///< wall time over all realisations / steps run
};

/// The estimation study's tables and the traced realisation.
struct EstimationStudyResult {
  std::vector<std::uint64_t> seeds;           ///< of the realisations, in order
  std::vector<EstimationRow> rows;            ///< in the order of estimation_rows(options)
  std::vector<std::vector<double>> errors_m;  ///< [row][realisation], paired across rows
  Realization traced;                         ///< the traced realisation (truth, measurements)
  std::vector<std::vector<model::UavState>> traced_estimates;   ///< [row][step]
  double time_s = 0.0;                                          ///< wall time of the study (s)
  const EstimationRow& row(const EstimationRowKey& key) const;  ///< throws std::out_of_range
  std::string report() const;                                   ///< one line per row
};

/// The rows of `options`, in the order of every result: each remote estimator in each of its modes (raw GPS
/// in gps mode only), then the local filter with and without GPS.
std::vector<EstimationRowKey> estimation_rows(const EstimationStudyOptions& options);
/// The rows of Table I: estimation_rows of the default options.
const std::vector<EstimationRowKey>& estimation_rows();

/// The data every row of one realisation runs on.
struct EstimationInputs {
  Realization realization;  ///< the simulated realisation (oracle controllers on both UAVs)
  /// The true states of the local (UAV 1) and remote (UAV 2) UAV, steps 0..K-1.
  std::vector<model::UavState> local_truth, remote_truth;  ///< steps 0..K-1
  double mean_separation_m = 0.0;                          ///< over steps 1..K-1
  /// The local filter's track, [0] without its GPS (mode rssi: GPS-denied), [1] with it (gps, fused), and
  /// its wall time.
  std::array<std::vector<model::UavState>, 2> local_track;
  std::array<double, 2> local_seconds{};  ///< wall time of each local_track
  /// The remote UAV's observations at steps 1..K-1, the RSSI geometry from local_track[i].
  std::array<std::vector<estimation::RemoteObservation>, 2> observations;
  model::UavState initial_mean = model::UavState::Zero();            ///< of every remote estimator
  Eigen::Matrix3d initial_covariance = Eigen::Matrix3d::Identity();  ///< of every remote estimator
};
/// The inputs of the realisation of `seed`: simulated with the oracle controllers on both UAVs, the
/// local filter run with and without its GPS, the remote's observations and the initial estimate drawn.
/// Validates nothing.
EstimationInputs make_estimation_inputs(const Scenario& scenario, const EstimationStudyOptions& options,
                                        std::uint64_t seed);

/// What a remote estimator of the study is made with, once per row per realisation: its models come from
/// the scenario's remote UAV (UAV 2) and `believed_mobility`, its random draws from `seed`.
struct RemoteEstimatorRequest {
  const Scenario& scenario;                       ///< the scenario (UAV 2 is the remote)
  const EstimationStudyOptions& options;          ///< the study's options
  std::uint64_t seed = 0;                         ///< the realisation's
  const model::MobilityModel& believed_mobility;  ///< the remote's pdfs the estimator assumes
};

/// A registered remote estimator: how it is made and the measurement modes it runs in (its rows).
struct RemoteEstimatorFactory {
  /// Makes the estimator.
  std::function<std::unique_ptr<estimation::RemoteEstimator>(const RemoteEstimatorRequest&)> make;
  /// The modes it runs in (one row each); all three by default.
  std::vector<estimation::MeasurementMode> modes = {estimation::MeasurementMode::kGps,
                                                    estimation::MeasurementMode::kRssi,
                                                    estimation::MeasurementMode::kFused};
  /// `make` is set.
  explicit operator bool() const { return static_cast<bool>(make); }
};
/// The registry of the study's remote estimators.
using RemoteEstimatorRegistry = Registry<RemoteEstimatorFactory>;

/// What estimating the remote needs of a valid scenario: at least two steps (the errors are scored over steps
/// 1..K-1), and the remote UAV's mobility as the estimators assume it (the belief, or the scenario's uav2)
/// with a spread for their new-maneuver pdf (estimation::validate_new_maneuver_pdf). Throws
/// acda::InvalidArgument naming the key the user wrote ("duration_s", "uav2.mobility.curvature_std_per_m", or
/// `prefix` + "remote_mobility_belief. ...").
void validate_estimation_scenario(const Scenario& scenario, const EstimationStudyOptions& options,
                                  const std::string& prefix = "estimation.");

/// The RSSI model the study's estimators assume: the scenario's link, both antennas with their true
/// environment parameters ("given") and the scenario's RSSI noise; UAV 1 is the local end.
estimation::RssiModel scenario_rssi(const Scenario& scenario);

/// The one registry of remote estimators, with the library's own (table1_estimators()) registered.
RemoteEstimatorRegistry& remote_estimator_registry();

/// The remote estimator registered as `estimator`, as the study builds it for the realisation of `seed`.
/// Throws InvalidArgument for an unknown name.
std::unique_ptr<estimation::RemoteEstimator> make_study_estimator(const std::string& estimator,
                                                                  const Scenario& scenario,
                                                                  const EstimationStudyOptions& options,
                                                                  std::uint64_t seed);

/// One realisation: make_estimation_inputs, then run every row. Validates nothing (run_estimation_study
/// does).
RealizationEstimates run_estimation_realization(const Scenario& scenario,
                                                const EstimationStudyOptions& options, std::uint64_t seed,
                                                bool keep_estimates, Realization* realization_out = nullptr);

/// Called after each realisation, one call at a time: (completed, total).
using EstimationProgress = IndexProgress;

/// Every row on seeds first_seed .. first_seed + R - 1, on options.jobs threads. Validates the scenario and
/// the options. An estimate that is not finite throws acda::NonFiniteResult naming the seed, the step, the
/// estimator and the quantity (run_estimation_realization likewise).
EstimationStudyResult run_estimation_study(const Scenario& scenario, const EstimationStudyOptions& options,
                                           const EstimationProgress& progress = {});

/// The study of consecutive blocks of seeds run apart (e.g. on MPI ranks), as one: `parts` in seed order,
/// the first holding the traced realisation. The same tables as one run on all the seeds (times aside).
/// Throws std::invalid_argument for no parts or parts of different rows.
EstimationStudyResult merge_estimation_results(std::vector<EstimationStudyResult> parts);

}  // namespace acda::sim
