#include "acda/studies/reproduce.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>

#include "acda/error.hpp"
#include "acda/memory.hpp"
#include "acda/studies/reproduce_protocol.hpp"
#include "acda/studies/table2.hpp"

namespace acda::studies {

namespace {

/// The estimators set beside the bound: the recommended MPCM-UKF and the accuracy ceiling.
const std::vector<std::string> kBoundEstimators = {"mpcm-ukf moment-matched", "particle filter"};

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

/// The options every experiment of the protocol runs with: the spec's seeds, realisations, jobs and
/// Table II's metrics window.
sim::ExperimentOptions experiment_options_of(const ReproduceSpec& spec) {
  Table2Spec table2;
  table2.control = spec.control;
  table2.first_seed = spec.first_seed;
  table2.realizations = spec.realizations;
  table2.jobs = spec.jobs;
  return experiment_options(table2);
}

/// `study` (Table I's or Table III's options) on the spec's seeds, realisations and jobs, its first
/// realisation traced.
template <class StudyOptions>
StudyOptions on_protocol_seeds(StudyOptions study, const ReproduceSpec& spec) {
  study.first_seed = spec.first_seed;
  study.realizations = spec.realizations;
  study.traced_realization = 0;
  study.jobs = spec.jobs;
  return study;
}

sim::EstimationStudyOptions estimation_options_of(const ReproduceSpec& spec) {
  return on_protocol_seeds(spec.estimation, spec);
}

sim::IntentionStudyOptions intention_options_of(const ReproduceSpec& spec) {
  return on_protocol_seeds(spec.intention, spec);
}

/// The fusion bound's study on Table I's seeds, beside `estimators`.
sim::PositionBoundOptions bound_options_of(const ReproduceSpec& spec, std::vector<std::string> estimators) {
  sim::PositionBoundOptions bound;
  bound.estimation = estimation_options_of(spec);
  bound.estimation.remote_estimators = std::move(estimators);
  return bound;
}

/// The alignment-gap sweep of the spec on the protocol's scenario, settings and seeds.
AlignmentGapSpec gap_sweep_of(const ReproduceSpec& spec) {
  AlignmentGapSpec sweep = spec.gap_sweep;
  sweep.scenario = spec.scenario;
  sweep.control = spec.control;
  sweep.first_seed = spec.first_seed;
  sweep.realizations = spec.realizations;
  sweep.jobs = spec.jobs;
  return sweep;
}

/// The sweep of the spec on the protocol's scenario and seeds, measuring the moment-matched MPCM-UKF.
FusionGainSweepSpec fusion_sweep_of(const ReproduceSpec& spec) {
  FusionGainSweepSpec sweep = spec.fusion_sweep;
  sweep.scenario = spec.scenario;
  sweep.bound = bound_options_of(spec, {kBoundEstimators[0]});
  return sweep;
}

/// Runs `part` between the observer's two calls, timing `run` alone.
void run_part(ReproducePart part, const ReproduceSpec& spec, const ReproduceResult& result,
              ReproduceObserver& observer, const std::function<void()>& run) {
  const std::string title = part_title(part, spec);
  observer.part_started(part, title);
  const auto start = std::chrono::steady_clock::now();
  run();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  observer.part_finished(part, title, seconds, result);
}

/// Tables I and II on spec.verdict_run_realizations() seeds (those of `tables` and the next ones, run here
/// and merged after them), and their orderings judged on them.
std::vector<OrderingVerdict> verdicts_on_more_seeds(const ReproduceSpec& spec, StudyRunner& runner,
                                                    const ReproduceResult& tables) {
  sim::EstimationStudyResult table1 = tables.table1;
  sim::ExperimentResult table2 = tables.table2;
  const int more = spec.verdict_run_realizations() - spec.realizations;
  if (more > 0) {
    const std::uint64_t next_seed = spec.first_seed + static_cast<std::uint64_t>(spec.realizations);
    sim::EstimationStudyOptions estimation = estimation_options_of(spec);
    estimation.first_seed = next_seed;
    estimation.realizations = more;
    table1 = sim::merge_estimation_results(
        {std::move(table1), runner.run_estimation_study(spec.scenario, estimation, "Table I, verdicts")});
    sim::ExperimentOptions experiment = experiment_options_of(spec);
    experiment.first_seed = next_seed;
    experiment.realizations = more;
    table2 = sim::merge_experiment_results(
        {std::move(table2),
         runner.run_experiment(spec.scenario, table2_arms(spec.control), experiment, "Table II, verdicts")});
  }
  std::vector<OrderingVerdict> verdicts = table1_verdicts(table1);
  for (OrderingVerdict& v : table2_verdicts(table2))
    verdicts.push_back(std::move(v));
  return verdicts;
}

}  // namespace

void ReproduceSpec::validate() const {
  control.validate(scenario);
  require_metrics_window(control, scenario);
  experiment_options_of(*this).validate("reproduce.");  // realizations, jobs
  if (verdict_realizations < 1)
    throw InvalidArgument("reproduce.verdict_realizations", std::to_string(verdict_realizations),
                          "must be >= 1");
  require_seed_range("reproduce.verdict_realizations", first_seed, verdict_run_realizations());
  if (!(long_link_m > 0.0) || !std::isfinite(long_link_m))
    throw InvalidArgument("reproduce.long_link_m", number(long_link_m), "must be finite and > 0");
  for (std::size_t i = 0; i < threshold_sweep_radps.size(); ++i)
    if (!(threshold_sweep_radps[i] > 0.0) || !std::isfinite(threshold_sweep_radps[i]))
      throw InvalidArgument("reproduce.threshold_sweep_radps[" + std::to_string(i) + "]",
                            number(threshold_sweep_radps[i]), "must be finite and > 0");
  estimation_options_of(*this).validate();
  intention_options_of(*this).validate();
  backends.validate();
  fusion_sweep_of(*this).validate();
  gap_sweep_of(*this).validate();
}

int ReproduceSpec::verdict_run_realizations() const {
  return std::max(realizations, verdict_realizations);
}

std::string part_title(ReproducePart part, const ReproduceSpec& spec) {
  switch (part) {
    case ReproducePart::kTable1:
      return "Table I (estimation)";
    case ReproducePart::kTable2:
      return "Table II (control)";
    case ReproducePart::kTable3:
      return "Table III (intention estimation, " + number(spec.intention.duration_s / 60.0) + "-min flights)";
    case ReproducePart::kBackendComparison:
      return "uncertainty backends (error against evaluations)";
    case ReproducePart::kEstimatedPdfs:
      return "Tables I and II with the estimated remote pdfs (Fig. 3 loop)";
    case ReproducePart::kTable2Backends:
      return "Table II with Monte Carlo and unscented new-maneuver points, and the paper's tracker";
    case ReproducePart::kTable2LongLink:
      return "Table II on a " +
             (spec.long_link_m >= 1000.0 ? number(spec.long_link_m / 1000.0) + "-km"
                                         : number(spec.long_link_m) + "-m") +
             " link";
    case ReproducePart::kAlignmentGap:
      return "Table II's gap: what sets it (theta_env, beam width, G_min)";
    case ReproducePart::kFusionBound:
      return "Table I's bound: how much one RSSI reading can tell, and the fusion-gain sweep";
    case ReproducePart::kVerdicts:
      return "Tables I and II on " + std::to_string(spec.verdict_run_realizations()) +
             " realisations (the orderings' verdicts)";
  }
  return {};
}

void ReproduceObserver::part_started(ReproducePart, const std::string&) {}
void ReproduceObserver::part_finished(ReproducePart, const std::string&, double, const ReproduceResult&) {}

ReproduceResult run_reproduce(const ReproduceSpec& spec, StudyRunner& runner, ReproduceObserver& observer) {
  spec.validate();
  const sim::ExperimentOptions experiment = experiment_options_of(spec);
  ReproduceResult r;
  const auto part = [&](ReproducePart which, const std::function<void()>& run) {
    run_part(which, spec, r, observer, run);
  };
  part(ReproducePart::kTable1, [&] {
    r.table1 = runner.run_estimation_study(spec.scenario, estimation_options_of(spec), "Table I");
  });
  part(ReproducePart::kTable2, [&] {
    r.table2 = runner.run_experiment(spec.scenario, table2_arms(spec.control), experiment, "Table II");
  });
  part(ReproducePart::kTable3, [&] {
    const sim::IntentionStudyOptions study = intention_options_of(spec);
    r.table3 = runner.run_intention_study(spec.scenario, study, "Table III");
    for (double threshold : spec.threshold_sweep_radps) {
      sim::IntentionStudyOptions sweep = study;
      sweep.intention.turn_rate_threshold_radps = threshold;
      const sim::IntentionStudyResult swept = runner.run_intention_study(spec.scenario, sweep, "");
      r.threshold_sweep.push_back({threshold, swept.row(sim::IntentionQuantity::kSwitchRate),
                                   swept.row(sim::IntentionQuantity::kMeanDuration)});
    }
  });
  if (runner.runs_unspread_parts())
    part(ReproducePart::kBackendComparison, [&] { r.backends = compare_backends(spec.backends); });
  part(ReproducePart::kEstimatedPdfs, [&] {
    r.estimated_mobility = sim::estimated_mobility(r.table3);
    sim::EstimationStudyOptions study = estimation_options_of(spec);
    study.remote_mobility_belief = r.estimated_mobility;
    r.table1_estimated_pdfs = runner.run_estimation_study(spec.scenario, study, "Table I, estimated pdfs");
    const sim::Scenario believed = with_believed_mobility(spec.scenario, r.estimated_mobility);
    r.table2_estimated_pdfs =
        runner.run_experiment(spec.scenario, learned_arms(spec.control, " (estimated pdfs)", &believed),
                              experiment, "Table II, estimated pdfs");
  });
  part(ReproducePart::kTable2Backends, [&] {
    r.table2_backends =
        runner.run_experiment(spec.scenario, backend_arms(spec.control), experiment, "Table II, backends");
  });
  part(ReproducePart::kTable2LongLink, [&] {
    r.table2_long_link = runner.run_experiment(with_separation(spec.scenario, spec.long_link_m),
                                               table2_arms(spec.control), experiment, "Table II, long link");
  });
  if (runner.runs_unspread_parts())
    part(ReproducePart::kAlignmentGap, [&] { r.gap_sweep = run_alignment_gap_sweep(gap_sweep_of(spec)); });
  if (runner.runs_unspread_parts())
    part(ReproducePart::kFusionBound, [&] {
      r.fusion_bound = sim::run_position_bound_study(spec.scenario, bound_options_of(spec, kBoundEstimators));
      r.fusion_sweep = run_fusion_gain_sweep(fusion_sweep_of(spec));
    });
  part(ReproducePart::kVerdicts, [&] { r.verdicts = verdicts_on_more_seeds(spec, runner, r); });
  return r;
}

}  // namespace acda::studies
