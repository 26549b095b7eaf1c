#pragma once
// The intention-estimation study of Section V (Table III, Fig. 10): R flights of T = 10 min, each UAV's GPS
// positions smoothed by a moving average and fed to an IntentionEstimator (Section IV, eqs. 28-34). The table
// is the remote UAV's (UAV 2): its estimated pdf parameters, averaged over the realisations, beside the true
// ones of the scenario. Realisations are independent (seed alone) and run in parallel.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "acda/estimation/intention_estimator.hpp"
#include "acda/sim/experiment.hpp"
#include "acda/sim/parallel.hpp"
#include "acda/sim/scenario.hpp"
#include "acda/sim/simulator.hpp"

namespace acda::sim {

/// The options of the intention-estimation study (Table III).
struct IntentionStudyOptions {
  std::uint64_t first_seed = 1;  ///< s: the seeds are s..s+R-1
  int realizations = 10;         ///< R, >= 1
  double duration_s = 600;       ///< T of Table III (10 min); the scenario's own duration is not used
  int traced_realization = 0;    ///< in [0, R): the realisation whose trajectories are kept (Fig. 10)
  /// The paper smooths GPS by a moving average of unstated length and leaves the threshold unstated. Ours:
  /// 2 samples (longer windows average across the 2 s maneuvers and shrink the speed variance) and 0.1 rad/s,
  /// about 1.2 times the turn-rate noise that 1 m GPS noise gives at 12.5 m/s through a 2-sample average
  /// (0.08 rad/s). Eq. (34)'s rate depends on the threshold: the report shows the sweep.
  estimation::IntentionOptions intention = {
      .smoothing_window = 2, .turn_rate_threshold_radps = 0.1, .min_speed_mps = 0.5};
  int jobs = 1;  ///< threads (0: every core); the result does not depend on it
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix = "intention.") const;
};

/// The rows of Table III, in their order.
enum class IntentionQuantity : std::size_t {
  kSpeedMean,
  kSpeedVariance,
  kCurvatureMean,
  kCurvatureVariance,
  kSwitchRate,               ///< eq. (34)
  kSwitchRateGridCorrected,  ///< -ln(1 - 1/g) / delta
  kMeanDuration,
};
/// The number of IntentionQuantity values.
inline constexpr std::size_t kIntentionQuantities = 7;

/// One row of Table III: a pdf parameter of the remote UAV.
struct IntentionRow {
  std::string quantity;     ///< e.g. "speed mean"
  std::string symbol;       ///< the paper's, e.g. "mu_v"
  std::string unit;         ///< e.g. "m/s"
  double true_value = 0.0;  ///< of the scenario's pdfs
  MeanWithError estimated;  ///< over realisations
};

/// One realisation's trajectories, step by step (Fig. 10): [uav][step].
struct IntentionTrace {
  std::uint64_t seed = 0;                              ///< the realisation's seed
  double step_s = 1.0;                                 ///< delta (s)
  std::vector<std::vector<model::UavState>> truth;     ///< the true states
  std::vector<std::vector<Eigen::Vector2d>> gps;       ///< NaN where GPS was denied
  std::vector<std::vector<Eigen::Vector2d>> smoothed;  ///< the moving average; NaN before the first fix
};

/// The intention study's table, each realisation's estimate and the traced flight.
struct IntentionStudyResult {
  std::vector<std::uint64_t> seeds;  ///< of the realisations, in order
  /// The remote UAV's, [realisation]  ///< the remote UAV's, [realisation].
  std::vector<estimation::IntentionEstimate> estimates;
  std::vector<IntentionRow> rows;  ///< one per IntentionQuantity, in its order
  IntentionTrace traced;           ///< the traced realisation's trajectories
  double time_s = 0.0;             ///< wall time (s)
  /// The row of `quantity`.
  const IntentionRow& row(IntentionQuantity quantity) const {
    return rows.at(static_cast<std::size_t>(quantity));
  }
};

/// The rows' true values from the scenario's remote mobility model (uniform speed: mean (a+b)/2, variance
/// (b-a)^2/12; normal curvature; switch rate lambda, mean duration 1/lambda).
std::vector<IntentionRow> intention_rows(const model::MobilityModel& truth);
/// The same rows, each with its mean and standard error over `estimates` (NaN in a row whose quantity some
/// estimate leaves undefined).
std::vector<IntentionRow> intention_rows(const model::MobilityModel& truth,
                                         std::span<const estimation::IntentionEstimate> estimates);

/// The pdfs of Table III's estimated means (over the realisations): speed U[mu_v -+ sqrt(3) sigma_v],
/// curvature N(mu_2, sigma_2^2), switch rate of eq. (34): what the MPCM-UKF and the controller assume when
/// the loop of the paper's Fig. 3 is closed. Throws acda::InvalidArgument when an estimate is undefined.
model::MobilityModel estimated_mobility(const IntentionStudyResult& result);
/// The same from Table III's rows (one per IntentionQuantity, in its order).
model::MobilityModel estimated_mobility(std::span<const IntentionRow> rows);

/// Validates the scenario and the options; runs the realisations on options.jobs threads.
IntentionStudyResult run_intention_study(const Scenario& scenario, const IntentionStudyOptions& options,
                                         const IndexProgress& progress = {});

/// The study of consecutive blocks of seeds run apart (e.g. on MPI ranks), as one: `parts` in seed order,
/// the first holding the traced flight, all with the rows of one scenario. Throws std::invalid_argument for
/// no parts.
IntentionStudyResult merge_intention_results(std::vector<IntentionStudyResult> parts);

}  // namespace acda::sim
