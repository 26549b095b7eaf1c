#pragma once
// Table III in 3-D flight (beyond the paper): R flights of one UAV of a swarm (UAV 1 of a NetworkScenario,
// its maneuvers, climbs and GPS drawn from its own streams as the network draws them) for T = 10 min. The
// vertical half: its GPS altitudes fed to a ClimbIntentionEstimator, the estimated climb-rate pdf, switch
// rate and altitude noise. The horizontal half: the horizontal part of the same fixes fed to Table III's own
// estimator (intention_estimator.hpp, eqs. 28-34; the horizontal and vertical processes are independent).
// Each row averaged over the realisations, beside the scenario's true values. Realisations are independent
// (seed alone) and run in parallel.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "acda/estimation/climb_intention.hpp"
#include "acda/sim/intention_study.hpp"
#include "acda/sim/network_scenario.hpp"

namespace acda::sim {

/// The options of the vertical intention study.
struct ClimbIntentionStudyOptions {
  std::uint64_t first_seed = 1;  ///< s: the seeds are s..s+R-1
  int realizations = 40;         ///< R, >= 1
  double duration_s = 600.0;     ///< T (s), as Table III's; the scenario's own duration is not used
  estimation::ClimbIntentionOptions estimator;  ///< the vertical fit
  /// The horizontal estimator's options: Table III's (IntentionStudyOptions::intention).
  estimation::IntentionOptions horizontal = IntentionStudyOptions{}.intention;
  int jobs = 1;  ///< threads (0: every core); the result does not depend on it
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix = "climb_intention.") const;
};

/// The rows of the vertical table, in their order.
enum class ClimbQuantity : std::size_t {
  kClimbRateMean,
  kClimbRateVariance,
  kSwitchRate,
  kAltitudeNoiseVariance,
};
/// The number of ClimbQuantity values.
inline constexpr std::size_t kClimbQuantities = 4;

/// The 3-D table, each realisation's estimates.
struct ClimbIntentionStudyResult {
  std::vector<std::uint64_t> seeds;  ///< of the realisations, in order
  /// UAV 1's vertical estimate, [realisation]; empty where the flight was too short for one.
  std::vector<std::optional<estimation::ClimbIntentionEstimate>> estimates;
  /// One per ClimbQuantity, in its order; each the mean over the realisations that have the quantity.
  std::vector<IntentionRow> rows;
  /// The realisations whose estimate has no switch rate (see ClimbIntentionEstimate::switch_rate_per_s).
  int without_switch_rate = 0;
  /// UAV 1's horizontal estimate, [realisation].
  std::vector<estimation::IntentionEstimate> horizontal_estimates;
  /// Table III's rows of the horizontal estimates (intention_rows), one per IntentionQuantity.
  std::vector<IntentionRow> horizontal_rows;
  /// The row of `quantity`.
  const IntentionRow& row(ClimbQuantity quantity) const {
    return rows.at(static_cast<std::size_t>(quantity));
  }
  /// The horizontal row of `quantity`.
  const IntentionRow& row(IntentionQuantity quantity) const {
    return horizontal_rows.at(static_cast<std::size_t>(quantity));
  }
};

/// Runs the study on `scenario`'s vertical process, GPS and horizontal mobility (validated; its duration,
/// UAV count and antennas are not used). Throws acda::InvalidArgument for bad options or scenario, or when
/// the vertical process has no climb-rate pdf (level flight: nothing to estimate).
ClimbIntentionStudyResult run_climb_intention_study(const NetworkScenario& scenario,
                                                    const ClimbIntentionStudyOptions& options);

/// The climb-rate process of the vertical rows' means: normal climb rates N(mu_c, sigma_c^2) switching at
/// lambda_v, within the altitude limits of `limits` (what the swarm's filters assume when the loop of Fig. 3
/// is closed in 3-D). Throws acda::InvalidArgument when no realisation gave a switch rate.
model::VerticalMobility estimated_vertical_mobility(const ClimbIntentionStudyResult& result,
                                                    const model::VerticalMobility& limits);

/// `scenario` with its believed pdfs those `result` estimated: the horizontal rows' (estimated_mobility)
/// and the vertical rows' within the scenario's altitude limits. Throws acda::InvalidArgument when a pdf is
/// undefined or out of range (too few flights, or too short).
NetworkScenario with_estimated_pdfs(const NetworkScenario& scenario, const ClimbIntentionStudyResult& result);

}  // namespace acda::sim
