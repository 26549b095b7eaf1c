// The reproduction protocol through the library (studies/reproduce.hpp) on a tiny spec: every part told to
// the observer in order, the tables with their arms and rows, the runner asked for what the protocol needs,
// and the tables equal to those of the studies run directly on the same seeds.
#include <gtest/gtest.h>

#include <span>
#include <string>
#include <vector>

#include "acda/error.hpp"
#include "acda/studies/reproduce.hpp"
#include "acda/studies/reproduce_protocol.hpp"
#include "acda/studies/table2.hpp"

namespace acda::studies {
namespace {

ReproduceSpec tiny_spec() {
  ReproduceSpec spec;
  spec.scenario.duration_s = 20.0;  // the learning phase (15 s) and 5 control steps
  spec.control.particle_filter_particles = 100;
  spec.estimation.particle_count = 100;
  spec.intention.duration_s = 60.0;
  spec.first_seed = 7;
  spec.realizations = 2;
  spec.threshold_sweep_radps = {0.1, 0.3};
  spec.backends.mpcm_max_points = 3;
  spec.backends.smolyak_max_level = 1;
  spec.backends.sobol_max_exponent = 4;
  spec.backends.monte_carlo_max_exponent = 2;
  spec.long_link_m = 500.0;
  spec.verdict_realizations = 4;  // the tables' 2 seeds and 2 more
  spec.fusion_sweep.rssi_noise_db = {0.5};
  spec.fusion_sweep.separation_m = {20.0};
  spec.fusion_sweep.gps_noise_m = {2.0};
  spec.gap_sweep.environment_shift_scale = {2.0};
  spec.gap_sweep.element_count = {4};
  spec.gap_sweep.element_spacing = {0.2};
  spec.gap_sweep.gain_min_dbi = {-20.0};
  return spec;
}

/// What the observer was told, in order.
struct PartEvent {
  bool finished = false;
  ReproducePart part;
  std::string title;
  double seconds = 0.0;
  bool table2_done = false;  ///< whether the result so far held Table II
};

class RecordingObserver : public ReproduceObserver {
 public:
  void part_started(ReproducePart part, const std::string& title) override {
    events.push_back({false, part, title});
  }
  void part_finished(ReproducePart part, const std::string& title, double seconds,
                     const ReproduceResult& so_far) override {
    events.push_back({true, part, title, seconds, !so_far.table2.arms.empty()});
  }
  std::vector<PartEvent> events;
};

/// The in-process runner, counting and keeping what it is asked; `unspread` answers runs_unspread_parts
/// (false: as the other ranks of a spread run).
class CountingRunner : public StudyRunner {
 public:
  explicit CountingRunner(bool unspread) : unspread_(unspread) {}
  sim::ExperimentResult run_experiment(const sim::Scenario& scenario,
                                       const std::vector<sim::ExperimentArm>& arms,
                                       const sim::ExperimentOptions& options,
                                       const std::string& label) override {
    experiments.push_back({scenario, options, label});
    return runner_.run_experiment(scenario, arms, options, label);
  }
  sim::EstimationStudyResult run_estimation_study(const sim::Scenario& scenario,
                                                  const sim::EstimationStudyOptions& options,
                                                  const std::string& label) override {
    estimations.push_back({options, label});
    return runner_.run_estimation_study(scenario, options, label);
  }
  sim::IntentionStudyResult run_intention_study(const sim::Scenario& scenario,
                                                const sim::IntentionStudyOptions& options,
                                                const std::string& label) override {
    intentions.push_back({options, label});
    return runner_.run_intention_study(scenario, options, label);
  }
  bool runs_unspread_parts() const override { return unspread_; }

  struct Experiment {
    sim::Scenario scenario;
    sim::ExperimentOptions options;
    std::string label;
  };
  struct Estimation {
    sim::EstimationStudyOptions options;
    std::string label;
  };
  struct Intention {
    sim::IntentionStudyOptions options;
    std::string label;
  };
  std::vector<Experiment> experiments;
  std::vector<Estimation> estimations;
  std::vector<Intention> intentions;

 private:
  InProcessRunner runner_;
  bool unspread_;
};

/// The tiny protocol run once per process: with the library's runner, and with a counting runner that
/// leaves the unspread part to another process.
struct Runs {
  ReproduceSpec spec = tiny_spec();
  RecordingObserver observer;
  ReproduceResult in_process;
  CountingRunner counting{false};
  RecordingObserver counting_observer;
  ReproduceResult counted;
};

const Runs& runs() {
  static const Runs runs = [] {
    Runs r;
    InProcessRunner runner;
    r.in_process = run_reproduce(r.spec, runner, r.observer);
    r.counted = run_reproduce(r.spec, r.counting, r.counting_observer);
    return r;
  }();
  return runs;
}

const std::vector<ReproducePart> kAllParts = {
    ReproducePart::kTable1,         ReproducePart::kTable2,
    ReproducePart::kTable3,         ReproducePart::kBackendComparison,
    ReproducePart::kEstimatedPdfs,  ReproducePart::kTable2Backends,
    ReproducePart::kTable2LongLink, ReproducePart::kAlignmentGap,
    ReproducePart::kFusionBound,    ReproducePart::kVerdicts};

void expect_parts_in_order(const std::vector<PartEvent>& events, const std::vector<ReproducePart>& parts) {
  ASSERT_EQ(events.size(), 2 * parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const PartEvent &start = events[2 * i], &end = events[2 * i + 1];
    EXPECT_FALSE(start.finished);
    EXPECT_TRUE(end.finished);
    EXPECT_EQ(start.part, parts[i]) << i;
    EXPECT_EQ(end.part, parts[i]) << i;
    EXPECT_EQ(start.title, part_title(parts[i], runs().spec));
    EXPECT_EQ(end.title, start.title);
    EXPECT_GE(end.seconds, 0.0);
    EXPECT_EQ(end.table2_done, i >= 1) << "the result so far holds the parts done: " << start.title;
  }
}

std::vector<std::string> names_of(const std::vector<sim::ExperimentArm>& arms) {
  std::vector<std::string> names;
  for (const sim::ExperimentArm& arm : arms)
    names.push_back(arm.name);
  return names;
}

void expect_same_experiment(const sim::ExperimentResult& a, const sim::ExperimentResult& b) {
  ASSERT_EQ(a.arms, b.arms);
  ASSERT_EQ(a.seeds, b.seeds);
  for (std::size_t arm = 0; arm < a.arms.size(); ++arm)
    for (std::size_t r = 0; r < a.seeds.size(); ++r) {
      const sim::RealizationMetrics &x = a.metrics[arm][r], &y = b.metrics[arm][r];
      EXPECT_EQ(x.rssi_true_mean_dbm, y.rssi_true_mean_dbm) << a.arms[arm] << ", seed " << a.seeds[r];
      EXPECT_EQ(x.rssi_measured_mean_dbm, y.rssi_measured_mean_dbm);
      EXPECT_EQ(x.antenna_error_mean_abs_rad, y.antenna_error_mean_abs_rad);
      EXPECT_EQ(x.gps_available_steps, y.gps_available_steps);
      EXPECT_EQ(x.steps, y.steps);
    }
}

void expect_same_estimation(const sim::EstimationStudyResult& a, const sim::EstimationStudyResult& b) {
  EXPECT_EQ(a.seeds, b.seeds);
  EXPECT_EQ(a.errors_m, b.errors_m);
}

Table2Spec table2_of(const ReproduceSpec& spec) {
  Table2Spec table2;
  table2.control = spec.control;
  table2.first_seed = spec.first_seed;
  table2.realizations = spec.realizations;
  return table2;
}

TEST(ReproduceRun, EveryPartIsToldToTheObserverInOrder) {
  expect_parts_in_order(runs().observer.events, kAllParts);
}

TEST(ReproduceRun, APartWithoutRealisationsRunsOnlyWhereTheRunnerSays) {
  std::vector<ReproducePart> spread = kAllParts;
  std::erase(spread, ReproducePart::kBackendComparison);
  std::erase(spread, ReproducePart::kFusionBound);
  std::erase(spread, ReproducePart::kAlignmentGap);
  expect_parts_in_order(runs().counting_observer.events, spread);
  EXPECT_TRUE(runs().counted.backends.empty());
  EXPECT_TRUE(runs().counted.fusion_bound.seeds.empty());
  EXPECT_TRUE(runs().counted.gap_sweep.points.empty());
  EXPECT_EQ(runs().in_process.gap_sweep.points.size(), 4u);
  EXPECT_EQ(runs().in_process.fusion_bound.seeds, (std::vector<std::uint64_t>{7, 8}));
  ASSERT_EQ(runs().in_process.backends.size(), 4u);  // the paper's four mappings
}

TEST(ReproduceRun, TheTablesHoldTheArmsAndRowsOfEachPart) {
  const ReproduceSpec& spec = runs().spec;
  const ReproduceResult& r = runs().in_process;
  const std::vector<std::uint64_t> seeds = {7, 8};
  EXPECT_EQ(r.table1.seeds, seeds);
  EXPECT_EQ(r.table1.rows.size(), sim::estimation_rows(spec.estimation).size());
  EXPECT_EQ(r.table2.arms, table2_controllers());
  EXPECT_EQ(r.table2.seeds, seeds);
  EXPECT_EQ(r.table3.seeds, seeds);
  EXPECT_EQ(r.table3.rows.size(), sim::kIntentionQuantities);
  ASSERT_EQ(r.threshold_sweep.size(), 2u);
  EXPECT_EQ(r.threshold_sweep[0].threshold_radps, 0.1);
  EXPECT_EQ(r.threshold_sweep[1].threshold_radps, 0.3);
  EXPECT_EQ(r.threshold_sweep[0].rate.symbol, r.table3.row(sim::IntentionQuantity::kSwitchRate).symbol);
  EXPECT_EQ(r.threshold_sweep[0].duration.symbol, r.table3.row(sim::IntentionQuantity::kMeanDuration).symbol);
  EXPECT_EQ(r.table1_estimated_pdfs.rows.size(), r.table1.rows.size());
  EXPECT_EQ(r.table2_estimated_pdfs.arms,
            (std::vector<std::string>{"learned-rssi (estimated pdfs)", "learned-fused (estimated pdfs)"}));
  EXPECT_EQ(r.table2_backends.arms, names_of(backend_arms(spec.control)));
  EXPECT_EQ(r.table2_long_link.arms, table2_controllers());
  EXPECT_EQ(r.estimated_mobility.switch_rate_per_s, sim::estimated_mobility(r.table3).switch_rate_per_s);
}

TEST(ReproduceRun, TheRunnerIsAskedForEveryStudyOnTheSpecsSeeds) {
  const ReproduceSpec& spec = runs().spec;
  const CountingRunner& runner = runs().counting;
  ASSERT_EQ(runner.estimations.size(), 3u);  // Table I, with the estimated pdfs, the verdicts' seeds
  ASSERT_EQ(runner.experiments.size(), 5u);  // Table II, estimated pdfs, backends, long link, verdicts
  ASSERT_EQ(runner.intentions.size(), 1u + spec.threshold_sweep_radps.size());
  const auto on_the_verdicts_seeds = [&](const auto& options) {
    EXPECT_EQ(options.first_seed, spec.first_seed + 2);
    EXPECT_EQ(options.realizations, spec.verdict_realizations - spec.realizations);
  };
  on_the_verdicts_seeds(runner.estimations.back().options);
  on_the_verdicts_seeds(runner.experiments.back().options);
  for (const auto& e : std::span(runner.estimations).first(2)) {
    EXPECT_EQ(e.options.first_seed, spec.first_seed);
    EXPECT_EQ(e.options.realizations, spec.realizations);
    EXPECT_EQ(e.options.particle_count, spec.estimation.particle_count);
    EXPECT_FALSE(e.label.empty());
  }
  EXPECT_FALSE(runner.estimations[0].options.remote_mobility_belief.has_value());
  ASSERT_TRUE(runner.estimations[1].options.remote_mobility_belief.has_value());
  EXPECT_EQ(runner.estimations[1].options.remote_mobility_belief->speed_max_mps,
            runs().counted.estimated_mobility.speed_max_mps);
  for (const auto& e : std::span(runner.experiments).first(4)) {
    EXPECT_EQ(e.options.first_seed, spec.first_seed);
    EXPECT_EQ(e.options.realizations, spec.realizations);
    EXPECT_EQ(e.options.metrics_from_step, spec.control.metrics_from_step);
    EXPECT_FALSE(e.label.empty());
  }
  const sim::Scenario& long_link = runner.experiments[3].scenario;
  EXPECT_NEAR((long_link.uavs[1].initial_state.head<2>() - long_link.uavs[0].initial_state.head<2>()).norm(),
              spec.long_link_m, 1e-9);
  EXPECT_EQ(runner.experiments[0].scenario.uavs[1].initial_state, spec.scenario.uavs[1].initial_state);
  const double default_threshold = spec.intention.intention.turn_rate_threshold_radps;
  EXPECT_EQ(runner.intentions[0].options.intention.turn_rate_threshold_radps, default_threshold);
  EXPECT_FALSE(runner.intentions[0].label.empty());
  for (std::size_t i = 0; i < spec.threshold_sweep_radps.size(); ++i) {
    const auto& sweep = runner.intentions[i + 1];
    EXPECT_EQ(sweep.options.intention.turn_rate_threshold_radps, spec.threshold_sweep_radps[i]);
    EXPECT_EQ(sweep.options.duration_s, spec.intention.duration_s);
    EXPECT_EQ(sweep.options.first_seed, spec.first_seed);
    EXPECT_TRUE(sweep.label.empty()) << "the sweep asks for no progress display";
  }
}

TEST(ReproduceRun, ASpreadRunnerThatSkipsTheUnspreadPartGetsTheSameTables) {
  const ReproduceResult &a = runs().in_process, &b = runs().counted;
  expect_same_estimation(a.table1, b.table1);
  expect_same_experiment(a.table2, b.table2);
  EXPECT_EQ(a.table3.row(sim::IntentionQuantity::kSwitchRate).estimated.mean,
            b.table3.row(sim::IntentionQuantity::kSwitchRate).estimated.mean);
  expect_same_estimation(a.table1_estimated_pdfs, b.table1_estimated_pdfs);
  expect_same_experiment(a.table2_estimated_pdfs, b.table2_estimated_pdfs);
  expect_same_experiment(a.table2_backends, b.table2_backends);
  expect_same_experiment(a.table2_long_link, b.table2_long_link);
}

TEST(ReproduceRun, TablesOneAndTwoAreThoseOfTheStudiesRunDirectlyOnTheSameSeeds) {
  const ReproduceSpec& spec = runs().spec;
  const ReproduceResult& r = runs().in_process;
  expect_same_experiment(r.table2, run_table2(spec.scenario, table2_of(spec)));
  expect_same_experiment(r.table2_long_link,
                         run_table2(with_separation(spec.scenario, spec.long_link_m), table2_of(spec)));
  sim::EstimationStudyOptions table1 = spec.estimation;
  table1.first_seed = spec.first_seed;
  table1.realizations = spec.realizations;
  expect_same_estimation(r.table1, sim::run_estimation_study(spec.scenario, table1));
}

TEST(ReproduceRun, TheVerdictsAreThoseOfTablesOneAndTwoRunDirectlyOnAllTheirSeeds) {
  const ReproduceSpec& spec = runs().spec;
  Table2Spec table2 = table2_of(spec);
  table2.realizations = spec.verdict_realizations;
  sim::EstimationStudyOptions table1 = spec.estimation;
  table1.first_seed = spec.first_seed;
  table1.realizations = spec.verdict_realizations;
  std::vector<OrderingVerdict> direct = table1_verdicts(sim::run_estimation_study(spec.scenario, table1));
  for (OrderingVerdict& v : table2_verdicts(run_table2(spec.scenario, table2)))
    direct.push_back(v);
  for (const ReproduceResult* r : {&runs().in_process, &runs().counted}) {
    ASSERT_EQ(r->verdicts.size(), direct.size());
    for (std::size_t i = 0; i < direct.size(); ++i) {
      EXPECT_EQ(r->verdicts[i].claim, direct[i].claim);
      EXPECT_EQ(r->verdicts[i].verdict.realizations, spec.verdict_realizations);
      EXPECT_EQ(r->verdicts[i].verdict.mean_difference, direct[i].verdict.mean_difference) << direct[i].claim;
      EXPECT_EQ(r->verdicts[i].verdict.interval_low, direct[i].verdict.interval_low) << direct[i].claim;
    }
  }
}

TEST(ReproduceSpec, TitlesFollowTheFlightDurationAndTheLinkDistance) {
  ReproduceSpec spec;
  EXPECT_EQ(part_title(ReproducePart::kTable3, spec), "Table III (intention estimation, 10-min flights)");
  EXPECT_EQ(part_title(ReproducePart::kTable2LongLink, spec), "Table II on a 1-km link");
  spec.long_link_m = 500.0;
  EXPECT_EQ(part_title(ReproducePart::kTable2LongLink, spec), "Table II on a 500-m link");
}

TEST(ReproduceSpec, BadFieldsAreRefusedByNameBeforeAnythingRuns) {
  const auto field_of = [](const ReproduceSpec& spec) {
    try {
      spec.validate();
    } catch (const InvalidArgument& error) {
      return error.field();
    }
    return std::string("(accepted)");
  };
  ReproduceSpec spec = tiny_spec();
  EXPECT_EQ(field_of(spec), "(accepted)");
  spec.realizations = 0;
  EXPECT_EQ(field_of(spec), "reproduce.realizations");
  spec = tiny_spec();
  spec.verdict_realizations = 0;
  EXPECT_EQ(field_of(spec), "reproduce.verdict_realizations");
  spec = tiny_spec();
  spec.long_link_m = -1.0;
  EXPECT_EQ(field_of(spec), "reproduce.long_link_m");
  spec = tiny_spec();
  spec.threshold_sweep_radps = {0.1, 0.0};
  EXPECT_EQ(field_of(spec), "reproduce.threshold_sweep_radps[1]");
  spec = tiny_spec();
  spec.backends.replicates = 0;
  EXPECT_EQ(field_of(spec), "replicates");
  CountingRunner runner(true);
  ReproduceObserver observer;
  EXPECT_THROW(run_reproduce(spec, runner, observer), InvalidArgument);
  EXPECT_TRUE(runner.estimations.empty());
}

}  // namespace
}  // namespace acda::studies
