// `acda reproduce`: every study of the paper's Section V on the embedded defaults (or a config file), and
// ours beside it -- Table I (estimation), Table II (control), Table III (intention estimation over 10-min
// flights), the uncertainty backends (error against evaluations, and their effect on Table II), the loop of
// Fig. 3 closed (Tables I and II with the estimated remote pdfs), Table II on a 1-km link, the data of
// Figs. 4-10, the figures, and report.md. The main job of ./scripts/run.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "acda/error.hpp"
#include "acda/studies/control_settings.hpp"
#include "acda/studies/reproduce_protocol.hpp"
#include "acda/studies/table2.hpp"
#include "commands.hpp"
#include "config_file.hpp"
#include "output_files.hpp"
#include "processes.hpp"
#include "reproduce_results.hpp"

namespace acda::app {
namespace {

struct ReproduceOptions {
  StudyRunOptions study;
  bool plots = true;
};

class PartTimer {
 public:
  PartTimer(std::vector<TimedPart>& parts, std::string name, bool quiet)
      : parts_(parts),
        name_(std::move(name)),
        quiet_(quiet || !is_root_process()),
        start_(std::chrono::steady_clock::now()) {}
  ~PartTimer() {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    parts_.push_back({name_, seconds});
    if (!quiet_) {
      char line[160];
      std::snprintf(line, sizeof line, "reproduce: %s in %.1f s\n", name_.c_str(), seconds);
      std::cerr << line;
    }
  }
  PartTimer(const PartTimer&) = delete;
  PartTimer& operator=(const PartTimer&) = delete;

 private:
  std::vector<TimedPart>& parts_;
  std::string name_;
  bool quiet_;
  std::chrono::steady_clock::time_point start_;
};

/// Table II's arms (or `arms`) on `scenario` with the run's seeds and the config's metrics window.
sim::ExperimentResult run_arms(const Config& config, const sim::Scenario& scenario,
                               const StudyRunOptions& options, const std::vector<sim::ExperimentArm>& arms,
                               const std::string& label) {
  sim::ExperimentOptions experiment;
  experiment.first_seed = options.seed;
  experiment.realizations = options.realizations;
  experiment.metrics_from_step = config.control.metrics_from_step;
  return spread_experiment(scenario, arms, experiment, options, label);
}
sim::ExperimentResult run_arms(const Config& config, const StudyRunOptions& options,
                               const std::vector<sim::ExperimentArm>& arms, const std::string& label) {
  return run_arms(config, config.scenario, options, arms, label);
}

sim::IntentionStudyResult run_intention(const Config& config, const StudyRunOptions& options,
                                        double threshold_radps, bool progress) {
  sim::IntentionStudyOptions study;
  study.first_seed = options.seed;
  study.realizations = options.realizations;
  if (threshold_radps > 0.0)
    study.intention.turn_rate_threshold_radps = threshold_radps;
  StudyRunOptions run = options;
  run.quiet = options.quiet || !progress;
  return spread_intention_study(config.scenario, study, run, "acda reproduce: Table III");
}

void run_reproduce(const ReproduceOptions& reproduce) {
  const StudyRunOptions& options = reproduce.study;
  options.validate();
  const Config config = load_config_or_defaults(options.config_file);
  const std::filesystem::path out = options.out_dir;
  const bool root = is_root_process();  // every rank runs its blocks of the studies; rank 0 writes
  ReproduceResults results;
  results.options = options;
  results.config_text = format_config(config);
  {
    PartTimer timer(results.parts, "Table I (estimation)", options.quiet);
    results.table1 = run_table1(config, options);
  }
  {
    PartTimer timer(results.parts, "Table II (control)", options.quiet);
    results.table2 = run_table2(config, options);
  }
  {
    PartTimer timer(results.parts, "Table III (intention estimation, 10-min flights)", options.quiet);
    results.table3 = run_intention(config, options, 0.0, true);
    for (double threshold : {0.05, 0.1, 0.2, 0.4}) {
      const sim::IntentionStudyResult sweep = run_intention(config, options, threshold, false);
      results.threshold_sweep.push_back({threshold, sweep.row(sim::IntentionQuantity::kSwitchRate),
                                         sweep.row(sim::IntentionQuantity::kMeanDuration)});
    }
    if (root)
      write_output_files(out, "--out",
                         {{"table3.csv", table3_csv(results.table3)},
                          {"intention_trajectory.csv", intention_trajectory_csv(results.table3.traced)}});
  }
  if (root) {  // no realisations to spread: rank 0 alone
    PartTimer timer(results.parts, "uncertainty backends (error against evaluations)", options.quiet);
    results.uq = compare_backends(results.uq_settings);
    write_output_files(out, "--out",
                       {{"uq_compare.csv", comparison_csv(results.uq)},
                        {"uq_compare.md", comparison_markdown(results.uq, results.uq_settings)}});
  }
  {
    PartTimer timer(results.parts, "Tables I and II with the estimated remote pdfs (Fig. 3 loop)",
                    options.quiet);
    results.estimated_mobility = sim::estimated_mobility(results.table3);
    sim::EstimationStudyOptions study = config.estimation;
    study.first_seed = options.seed;
    study.realizations = options.realizations;
    study.remote_mobility_belief = results.estimated_mobility;
    results.table1_estimated_pdfs =
        spread_estimation_study(config.scenario, study, options, "acda reproduce: Table I, estimated pdfs");
    const sim::Scenario believed =
        studies::with_believed_mobility(config.scenario, results.estimated_mobility);
    results.table2_estimated_pdfs =
        run_arms(config, options, studies::learned_arms(config.control, " (estimated pdfs)", &believed),
                 "acda reproduce: Table II, estimated pdfs");
  }
  {
    PartTimer timer(results.parts,
                    "Table II with Monte Carlo and unscented new-maneuver points, and the paper's tracker",
                    options.quiet);
    results.table2_backends = run_arms(config, options, studies::backend_arms(config.control),
                                       "acda reproduce: Table II, backends");
  }
  {
    PartTimer timer(results.parts, "Table II on a 1-km link", options.quiet);
    results.table2_long_link =
        run_arms(config, studies::with_separation(config.scenario, results.long_link_m), options,
                 studies::table2_arms(config.control), "acda reproduce: Table II, long link");
  }
  if (!root)
    return;
  write_output_files(out, "--out",
                     {{"loop.csv", loop_csv(results)},
                      {"backends.csv", backends_csv(results)},
                      {"long_link.csv", long_link_csv(results)},
                      {"parameters.toml", results.config_text}});
  if (reproduce.plots) {
    PartTimer timer(results.parts, "figures", options.quiet);
    results.plots = run_plot_script(out);
  } else {
    results.plots.message = "figures not made (--no-plots)";
  }
  write_output_files(out, "--out", {{"report.md", reproduce_report(results)}});
  double total = 0.0;
  for (const TimedPart& part : results.parts)
    total += part.seconds;
  char line[200];
  std::snprintf(line, sizeof line,
                "reproduce: %d realisations from seed %llu in %.1f s; %s -> %s/report.md\n",
                options.realizations, static_cast<unsigned long long>(options.seed), total,
                results.plots.message.c_str(), out.string().c_str());
  std::cout << line;
}

}  // namespace

void add_reproduce_command(CLI::App& app) {
  auto options = std::make_shared<ReproduceOptions>();
  CLI::App* command = app.add_subcommand(
      "reproduce",
      "The paper's Section V from one command: Tables I-III, the uncertainty backends, the Fig. 3 loop "
      "closed, the data of Figs. 4-10, the figures (Python 3 with matplotlib) and report.md, ours beside the "
      "paper's");
  add_study_options(*command, options->study, "out/liu2020");
  command->add_flag("!--no-plots", options->plots, "Write the tables and the report, skip the figures");
  command->callback([options] { run_reproduce(*options); });
}

}  // namespace acda::app
