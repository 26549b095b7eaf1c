#pragma once
// Everything `acda reproduce` measured, and the report that sets it beside the paper (report.md).
#include <string>
#include <vector>

#include "acda/sim/estimation_study.hpp"
#include "acda/sim/experiment.hpp"
#include "acda/sim/intention_study.hpp"
#include "plot_runner.hpp"
#include "study_runs.hpp"
#include "table3_output.hpp"
#include "uq_comparison.hpp"

namespace acda::app {

/// One part of the run and its wall time.
struct TimedPart {
  std::string name;
  double seconds = 0.0;
};

struct ReproduceResults {
  StudyRunOptions options;
  std::string config_text;  ///< the whole configuration used (parameters.toml)
  sim::EstimationStudyResult table1;
  sim::ExperimentResult table2;
  sim::IntentionStudyResult table3;
  std::vector<ThresholdSweepRow> threshold_sweep;
  studies::BackendComparisonSpec uq_settings;
  std::vector<studies::MappingResult> uq;
  /// The loop of Fig. 3 closed: the remote pdfs the estimators and controllers assume are Table III's.
  model::MobilityModel estimated_mobility;
  sim::EstimationStudyResult table1_estimated_pdfs;
  sim::ExperimentResult table2_estimated_pdfs;
  /// The learned controllers with Monte Carlo and unscented points for the new maneuver instead of MPCM,
  /// then with the paper's tracker after learning (the MPCM-UKF, the remote antenna on its optimum).
  sim::ExperimentResult table2_backends;
  /// Table II again with UAV 2 starting `long_link_m` from UAV 1 (along the default's line): ours, for the
  /// long-distance links of the paper's title, where the remote's bearing moves slowly.
  double long_link_m = 1000.0;
  sim::ExperimentResult table2_long_link;
  PlotOutcome plots;
  std::vector<TimedPart> parts;
};

/// report.md: every table beside the paper's, the parameters and seeds, the time of each part, and a
/// short reading of where we agree with the paper and where not.
std::string reproduce_report(const ReproduceResults& results);

/// loop.csv: Tables I and II's learned rows with true and with estimated remote pdfs.
std::string loop_csv(const ReproduceResults& results);
/// backends.csv: the learned controllers' Table II rows for each new-maneuver backend.
std::string backends_csv(const ReproduceResults& results);
/// long_link.csv: Table II's rows on the long link.
std::string long_link_csv(const ReproduceResults& results);

}  // namespace acda::app
