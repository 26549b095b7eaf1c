#pragma once
// The swarm's study (beyond the paper): network predictors (network_predictor.hpp) flown on the same seeds,
// so that their metrics (network_metrics.hpp) are paired, realisations spread over threads with the same
// result whatever their number.
#include <cstdint>
#include <string>
#include <vector>

#include "acda/sim/climb_intention_study.hpp"
#include "acda/sim/network_metrics.hpp"
#include "acda/sim/parallel.hpp"

namespace acda::studies {

/// Which predictors, on which seeds.
struct NetworkStudySpec {
  /// Names in network_predictor_registry(), one row each, in order.
  std::vector<std::string> predictors = {"learned", "tracking", "gps-alignment", "oracle"};
  std::uint64_t first_seed = 1;  ///< s: the seeds are s..s+R-1
  int realizations = 10;         ///< R, >= 1
  int jobs = 1;                  ///< threads (0: every core); the result does not depend on it
  /// Throws acda::InvalidArgument naming "network.<field>" for no predictor, an unknown or repeated name, or
  /// R < 1.
  void validate() const;
};

/// The study's outcome.
struct NetworkStudyResult {
  std::vector<std::string> predictors;  ///< the rows, as the spec named them
  std::vector<std::uint64_t> seeds;     ///< s..s+R-1
  /// metrics[p][r]: predictor p on seed r.
  std::vector<std::vector<sim::NetworkMetrics>> metrics;
  /// Every predictor's realisation of the first seed (for a figure of the links over time).
  std::vector<sim::NetworkRealization> first_realizations;
};

/// Runs every predictor of `spec` on `scenario` (both validated) over the seeds; `progress` after each
/// realisation of one predictor (predictors times realisations in all).
NetworkStudyResult run_network_study(const sim::NetworkScenario& scenario, const NetworkStudySpec& spec,
                                     const sim::IndexProgress& progress = {});

/// A scenario whose predictors assume estimated pdfs, and the estimate behind them.
struct EstimatedPdfScenario {
  sim::NetworkScenario scenario;            ///< believed_mobility and believed_vertical set
  sim::ClimbIntentionStudyResult estimate;  ///< Table III in 3-D, both halves
};

/// The loop of the paper's Fig. 3 closed in 3-D: Table III in 3-D (run_climb_intention_study, its default
/// 10-min flights) on `flights` (>= 1) seeds after `spec`'s own, and `scenario` with the pdfs it estimated
/// believed (sim::with_estimated_pdfs). The same on every rank of a spread run: the seeds alone decide.
/// Throws acda::InvalidArgument naming "network.estimated_pdf_flights" for flights < 1, and as
/// with_estimated_pdfs does.
EstimatedPdfScenario with_pdfs_estimated(const sim::NetworkScenario& scenario, const NetworkStudySpec& spec,
                                         int flights);

}  // namespace acda::studies
