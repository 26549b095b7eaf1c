// `acda reproduce`: the library's reproduction protocol (studies/reproduce.hpp: Tables I-III, the
// uncertainty backends, the loop of Fig. 3 closed, Table II with other backends and on a 1-km link) on the
// embedded defaults (or a config file), its studies spread over the processes of the run; each part's files
// written as the part ends, then the data of Figs. 4-10, the figures and report.md, all into the staging
// directory of output_directory.hpp and moved into --out at the end. The main job of ./scripts/run.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "acda/error.hpp"
#include "acda/studies/reproduce.hpp"
#include "commands.hpp"
#include "config_file.hpp"
#include "fusion_output.hpp"
#include "gap_output.hpp"
#include "output_directory.hpp"
#include "processes.hpp"
#include "reproduce_results.hpp"
#include "table3_output.hpp"
#include "uq_comparison.hpp"
#include "verdict_output.hpp"

namespace acda::app {
namespace {

struct ReproduceOptions {
  StudyRunOptions study;
  int verdict_realizations = studies::ReproduceSpec{}.verdict_realizations;
  bool plots = true;
};

/// The protocol's spec from the config and the command line.
studies::ReproduceSpec reproduce_spec(const Config& config, const ReproduceOptions& reproduce) {
  const StudyRunOptions& options = reproduce.study;
  studies::ReproduceSpec spec;
  spec.scenario = config.scenario;
  spec.control = config.control;
  spec.estimation = config.estimation;
  spec.first_seed = options.seed;
  spec.realizations = options.realizations;
  spec.jobs = options.jobs;
  spec.verdict_realizations = reproduce.verdict_realizations;
  return spec;
}

/// Keeps the time of each part, prints "reproduce: <part> in X s" (unless quiet) and writes each part's
/// files into `out` as it ends; both on the process that writes (`out` is null on the others).
class PartOutput final : public studies::ReproduceObserver {
 public:
  PartOutput(const Config& config, const ReproduceResults& results, const OutputDirectory* out)
      : config_(config), results_(results), out_(out) {}

  void part_finished(studies::ReproducePart part, const std::string& title, double seconds,
                     const studies::ReproduceResult& so_far) override {
    if (out_ != nullptr)
      write_files(part, so_far);
    record(title, seconds);
  }

  /// Keeps and prints the time of a part of the command's own (the figures).
  void record(const std::string& title, double seconds) {
    parts.push_back({title, seconds});
    if (out_ != nullptr && !results_.options.quiet) {
      char line[160];
      std::snprintf(line, sizeof line, "reproduce: %s in %.1f s\n", title.c_str(), seconds);
      std::cerr << line;
    }
  }

  std::vector<TimedPart> parts;

 private:
  void write_files(studies::ReproducePart part, const studies::ReproduceResult& so_far) const {
    const StudyRunOptions& options = results_.options;
    using Part = studies::ReproducePart;
    switch (part) {
      case Part::kTable1:
        write_table1_files(*out_, so_far.table1);
        break;
      case Part::kTable2:
        write_table2_files(*out_, config_, options, so_far.table2);
        break;
      case Part::kTable3:
        out_->write({{"table3.csv", table3_csv(so_far.table3)},
                     {"intention_trajectory.csv", intention_trajectory_csv(so_far.table3.traced)}});
        break;
      case Part::kBackendComparison:
        out_->write({{"uq_compare.csv", comparison_csv(so_far.backends)},
                     {"uq_compare.md", comparison_markdown(so_far.backends, results_.spec.backends)}});
        break;
      case Part::kEstimatedPdfs:
      case Part::kTable2Backends:
      case Part::kTable2LongLink:
        break;  // in loop.csv, backends.csv and long_link.csv, written with report.md
      case Part::kAlignmentGap:
        out_->write({{"gap_sweep.csv", gap_sweep_csv(so_far.gap_sweep)},
                     {"gap_grid.csv", gap_grid_csv(so_far.gap_sweep)}});
        break;
      case Part::kFusionBound:
        out_->write({{"fusion_bound.csv", fusion_bound_csv(so_far.fusion_bound)},
                     {"fusion_sweep.csv", fusion_sweep_csv(so_far.fusion_sweep)},
                     {"fusion_grid.csv", fusion_grid_csv(so_far.fusion_sweep, results_.spec.fusion_sweep)}});
        break;
      case Part::kVerdicts:
        out_->write({{"verdicts.csv", verdicts_csv(so_far.verdicts)}});
        break;
    }
  }

  const Config& config_;
  const ReproduceResults& results_;
  const OutputDirectory* out_;
};

void run_reproduce(const ReproduceOptions& reproduce) {
  const StudyRunOptions& options = reproduce.study;
  options.validate();
  if (reproduce.verdict_realizations < 1)
    throw InvalidArgument("--verdict-realizations", std::to_string(reproduce.verdict_realizations),
                          "must be >= 1");
  const Config config = load_config_or_defaults(options.config_file);
  ReproduceResults results;
  results.options = options;
  results.config_text = format_config(config);
  results.spec = reproduce_spec(config, reproduce);
  std::optional<OutputDirectory> out = open_output_directory(options.out_dir, "reproduce");
  PartOutput output(config, results, out ? &*out : nullptr);
  ProcessRunner runner(options, "acda reproduce: ");  // every rank runs its blocks of the studies
  results.tables = studies::run_reproduce(results.spec, runner, output);
  if (!out)
    return;
  out->write({{"loop.csv", loop_csv(results)},
              {"backends.csv", backends_csv(results)},
              {"long_link.csv", long_link_csv(results)},
              {"parameters.toml", results.config_text}});
  if (reproduce.plots) {
    const auto start = std::chrono::steady_clock::now();
    results.plots = run_plot_script(out->staging(), out->path());
    output.record("figures", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  } else {
    results.plots.message = "figures not made (--no-plots)";
  }
  results.parts = output.parts;
  out->write({{"report.md", reproduce_report(results)}});
  out->commit();
  double total = 0.0;
  for (const TimedPart& part : results.parts)
    total += part.seconds;
  char line[200];
  std::snprintf(line, sizeof line,
                "reproduce: %d realisations from seed %llu in %.1f s; %s -> %s/report.md\n",
                options.realizations, static_cast<unsigned long long>(options.seed), total,
                results.plots.message.c_str(), out->path().c_str());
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
  command
      ->add_option(
          "--verdict-realizations", options->verdict_realizations,
          "The realisations the orderings of Tables I and II are judged on (paired differences, 95 % "
          "intervals): the tables' own and the seeds after them (>= 1; at most --realizations: the "
          "tables' own)")
      ->capture_default_str();
  command->add_flag("!--no-plots", options->plots, "Write the tables and the report, skip the figures");
  command->callback([options] { run_reproduce(*options); });
}

}  // namespace acda::app
