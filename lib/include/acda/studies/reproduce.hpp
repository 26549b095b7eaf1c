#pragma once
// The reproduction protocol (`acda reproduce`; the paper's Section V and ours beside it) as a spec in and a
// result out. Its parts, in order:
//   Table I                 the estimators (spec.estimation) on the spec's seeds
//   Table II                the controllers of table2_controllers()
//   Table III               the intention estimation (spec.intention), then a sweep of its turn-rate
//                           threshold (eq. 34's rate and the mean duration at each)
//   backend comparison      compare_backends(spec.backends); no realisations: run only where the runner
//                           runs_unspread_parts()
//   Fig. 3 loop             Tables I and II's learned rows with Table III's estimated remote pdfs
//   Table II backends       the learned controllers with other new-maneuver backends (backend_arms)
//   Table II long link      Table II with UAV 2 starting spec.long_link_m from UAV 1 (with_separation)
//   alignment gap           Table II's gap between learned-fused and GPS alignment swept over what sets it
//                           (alignment_gap_sweep.hpp); run only where the runner runs_unspread_parts()
//   fusion bound            the posterior Cramer-Rao bound of Table I's flights beside the moment-matched
//                           MPCM-UKF and the particle filter, and the fusion-gain sweep
//                           (fusion_gain_sweep.hpp); run only where the runner runs_unspread_parts()
//   verdicts                Tables I and II on spec.verdict_realizations seeds (the tables' seeds and the
//                           next ones), their orderings judged on the paired realisations
//                           (ordering_verdicts.hpp)
// Every study of realisations is asked of a StudyRunner (study_runner.hpp), on the same seeds.
#include <cstdint>
#include <string>
#include <vector>

#include "acda/sim/estimation_study.hpp"
#include "acda/sim/experiment.hpp"
#include "acda/sim/intention_study.hpp"
#include "acda/studies/alignment_gap_sweep.hpp"
#include "acda/studies/backend_comparison.hpp"
#include "acda/studies/control_settings.hpp"
#include "acda/studies/fusion_gain_sweep.hpp"
#include "acda/studies/ordering_verdicts.hpp"
#include "acda/studies/study_runner.hpp"

namespace acda::studies {

/// The reproduction protocol's spec: the scenario, the settings and every study's options.
struct ReproduceSpec {
  sim::Scenario scenario;  ///< the scenario of every study (the long link moves UAV 2's start)
  ControlSettings
      control;  ///< the learned controllers' settings; control.metrics_from_step: Table II's window
  /// Table I's estimators; its seeds, realisations, jobs and traced realisation (the first) are the
  /// protocol's.
  sim::EstimationStudyOptions estimation;
  sim::IntentionStudyOptions intention;  ///< Table III's flights; seeds, realisations, jobs as estimation
  std::uint64_t first_seed = 1;          ///< every study's realisation r has seed first_seed + r
  int realizations = 10;                 ///< R of every study, >= 1 (the paper: 10)
  int jobs = 1;                          ///< threads (0: every core); the result does not depend on it
  std::vector<double> threshold_sweep_radps = {0.05, 0.1, 0.2, 0.4};  ///< omega^thrd of the sweep, each > 0
  BackendComparisonSpec backends = paper_mappings_only();             ///< the backend comparison
  double long_link_m = 1000.0;  ///< UAV 2's start from UAV 1 on the long link, m, > 0
  /// The alignment-gap sweep's values; its scenario, control settings, seeds, realisations and jobs are
  /// the protocol's.
  AlignmentGapSpec gap_sweep;
  /// The fusion-gain sweep's values; its scenario, seeds, realisations and jobs are the protocol's.
  FusionGainSweepSpec fusion_sweep;
  /// The realisations the orderings of Tables I and II are judged on, >= 1: seeds first_seed.. on, the
  /// tables' own and as many more as it exceeds `realizations` (at most `realizations`: the tables' own).
  int verdict_realizations = 60;
  /// Throws InvalidArgument naming "reproduce.<field>", or the field of the settings it holds (the control
  /// settings for the scenario, so the solver back-ends they name must be registered).
  void validate() const;
  /// The realisations of the verdicts: max(realizations, verdict_realizations).
  int verdict_run_realizations() const;
};

/// One threshold of the sweep of Table III's omega^thrd: the detected switch rate (eq. 34) and mean duration.
struct ThresholdSweepRow {
  double threshold_radps = 0.0;  ///< omega^thrd (rad/s)
  ///@{
  /// The detected switch rate (eq. 34) and mean duration at this threshold, beside their true values.
  sim::IntentionRow rate, duration;
  ///@}
};

/// Every table of the reproduction protocol.
struct ReproduceResult {
  sim::EstimationStudyResult table1;               ///< Table I
  sim::ExperimentResult table2;                    ///< Table II
  sim::IntentionStudyResult table3;                ///< Table III
  std::vector<ThresholdSweepRow> threshold_sweep;  ///< in the order of spec.threshold_sweep_radps
  std::vector<MappingResult> backends;             ///< empty where the runner does not run unspread parts
  /// The loop of Fig. 3 closed: the remote pdfs the estimators and controllers assume are Table III's.
  model::MobilityModel estimated_mobility;
  sim::EstimationStudyResult table1_estimated_pdfs;  ///< Table I with the estimated remote pdfs
  sim::ExperimentResult table2_estimated_pdfs;       ///< the learned arms, named "<arm> (estimated pdfs)"
  sim::ExperimentResult table2_backends;             ///< backend_arms(spec.control)
  sim::ExperimentResult table2_long_link;            ///< Table II's arms on the long link
  /// The bound on Table I's seeds beside the moment-matched MPCM-UKF and the particle filter (empty where
  /// the runner does not run unspread parts).
  sim::PositionBoundResult fusion_bound;
  AlignmentGapSweep gap_sweep;   ///< Table II's gap swept (empty likewise)
  FusionGainSweep fusion_sweep;  ///< the sweep on Table I's seeds (empty likewise)
  /// The orderings of Tables I and II (table1_verdicts, then table2_verdicts) on verdict_realizations().
  std::vector<OrderingVerdict> verdicts;
};

/// The parts of the protocol, in the order they run.
enum class ReproducePart {
  kTable1,
  kTable2,
  kTable3,
  kBackendComparison,
  kEstimatedPdfs,
  kTable2Backends,
  kTable2LongLink,
  kAlignmentGap,
  kFusionBound,
  kVerdicts,
};

/// The part's title for people, e.g. "Table II on a 1-km link" (from the spec's duration and distance).
std::string part_title(ReproducePart part, const ReproduceSpec& spec);

/// Told of each part as it starts and ends; the default does nothing. Called on the thread of run_reproduce.
class ReproduceObserver {
 public:
  virtual ~ReproduceObserver() = default;
  /// `part` starts; `title`: part_title(part, spec).
  virtual void part_started(ReproducePart part, const std::string& title);
  /// `seconds`: the part's wall time (this call not counted); `so_far` holds the tables of this part and of
  /// every part before it.
  virtual void part_finished(ReproducePart part, const std::string& title, double seconds,
                             const ReproduceResult& so_far);
};

/// Runs every part in order (a part without realisations only if runner.runs_unspread_parts(), else it is
/// neither run nor reported). Validates the spec first; rethrows what a study throws.
ReproduceResult run_reproduce(const ReproduceSpec& spec, StudyRunner& runner, ReproduceObserver& observer);

}  // namespace acda::studies
