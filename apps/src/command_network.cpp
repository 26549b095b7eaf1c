// `acda network`: a swarm with a link per pair (beyond the paper; acda/sim/network_*.hpp): the [network]
// table's N UAVs with K pan-tilt antennas each, every predictor of --predictors flown on the same R seeds;
// writes the summary (network_summary.csv, network.md), every realisation's metrics, the per-link means,
// the paired verdicts, the first seed's links step by step (network_links.csv) and the figure of the links
// over time (figures/network_links.png); with --estimated-pdfs, the pdfs the predictors assumed.
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "acda/error.hpp"
#include "acda/sim/network_predictor.hpp"
#include "acda/studies/network_study.hpp"
#include "commands.hpp"
#include "config_file.hpp"
#include "intention_rows_output.hpp"
#include "network_output.hpp"
#include "plot_runner.hpp"
#include "processes.hpp"
#include "progress_line.hpp"
#include "study_runs.hpp"

namespace acda::app {
namespace {

struct NetworkCommandOptions {
  StudyRunOptions run;
  std::vector<std::string> predictors = studies::NetworkStudySpec{}.predictors;
  int uav_count = 0;         ///< > 0: replaces network.uav_count
  int antennas_per_uav = 0;  ///< > 0: replaces network.antennas_per_uav
  /// > 0: the predictors assume the pdfs estimated from this many 10-min flights (0: the true pdfs)
  int estimated_pdf_flights = 0;
  bool figures = true;
};

studies::NetworkStudyResult spread_network_study(const sim::NetworkScenario& scenario,
                                                 const studies::NetworkStudySpec& spec,
                                                 const StudyRunOptions& options) {
  const ProgressLine progress("acda network", options.quiet || !is_root_process());
  return spread_seed_blocks<studies::NetworkStudyResult>(
      spec,
      [&](const studies::NetworkStudySpec& block) {
        return studies::run_network_study(scenario, block, progress);
      },
      network_result_text, network_result_from_text, merge_network_results);
}

void run_network(const NetworkCommandOptions& options) {
  options.run.validate();
  Config config = load_config_or_defaults(options.run.config_file);
  if (options.uav_count != 0)
    config.network.uav_count = options.uav_count;
  if (options.antennas_per_uav != 0)
    config.network.antennas_per_uav = options.antennas_per_uav;
  try {
    config.network.validate("network.");
  } catch (const InvalidArgument& error) {  // a value the command line set: name its option
    if (error.field() == "network.uav_count" && options.uav_count != 0)
      throw InvalidArgument("--uavs", std::to_string(options.uav_count), error.what());
    if (error.field() == "network.antennas_per_uav" && options.antennas_per_uav != 0)
      throw InvalidArgument("--antennas", std::to_string(options.antennas_per_uav), error.what());
    throw;
  }
  studies::NetworkStudySpec spec;
  spec.predictors = options.predictors;
  spec.first_seed = options.run.seed;
  spec.realizations = options.run.realizations;
  spec.jobs = options.run.jobs;
  spec.validate();
  if (options.estimated_pdf_flights < 0)
    throw InvalidArgument("--estimated-pdfs", std::to_string(options.estimated_pdf_flights),
                          "must be >= 0 (0: the true pdfs)");
  std::optional<sim::ClimbIntentionStudyResult> estimated;
  if (options.estimated_pdf_flights > 0) {
    studies::EstimatedPdfScenario believed =
        studies::with_pdfs_estimated(config.network, spec, options.estimated_pdf_flights);
    config.network = std::move(believed.scenario);
    estimated = std::move(believed.estimate);
  }
  std::optional<OutputDirectory> out = open_output_directory(options.run.out_dir, "network");
  const studies::NetworkStudyResult result = spread_network_study(config.network, spec, options.run);
  if (!is_root_process())
    return;
  out->write(network_files(config.network, result));
  if (estimated) {
    std::vector<sim::IntentionRow> rows = estimated->horizontal_rows;
    rows.insert(rows.end(), estimated->rows.begin(), estimated->rows.end());
    out->write({{"network_estimated_pdfs.csv", intention_rows_csv(rows)}});
  }
  std::string figures;
  if (options.figures)
    figures = run_plot_script(out->staging(), out->path()).message;
  out->commit();
  std::cout << "network: " << config.network.uav_count << " UAVs, " << config.network.antennas_per_uav
            << " antennas each, " << config.network.pair_count() << " links, " << result.seeds.size()
            << " realisations\n"
            << (figures.empty() ? "" : figures + "\n") << "-> " << options.run.out_dir
            << "/{network.md,network_summary.csv,network_realizations.csv,network_pairs.csv,"
               "network_verdicts.csv,network_links.csv"
            << (estimated ? ",network_estimated_pdfs.csv" : "") << "}\n";
}

}  // namespace

void add_network_command(CLI::App& app) {
  auto options = std::make_shared<NetworkCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "network",
      "A swarm with a link per pair (beyond the paper): N UAVs in 3-D with K pan-tilt antennas each "
      "([network] of the config); every predictor on the same seeds; writes network.md, the summary, "
      "every realisation's metrics, the per-link means, the paired verdicts, the first seed's links step by "
      "step and figures/network_links.png");
  add_study_options(*command, options->run, "out/network");
  command
      ->add_option("--predictors", options->predictors,
                   "Network predictors, one row each, comma-separated (acda list network-predictors)")
      ->delimiter(',')
      ->capture_default_str();
  command->add_option("--uavs", options->uav_count, "N: replaces the config's network.uav_count (0: keep it)")
      ->type_name("N")
      ->capture_default_str();
  command
      ->add_option("--antennas", options->antennas_per_uav,
                   "K: replaces the config's network.antennas_per_uav (0: keep it)")
      ->type_name("K")
      ->capture_default_str();
  command
      ->add_option(
          "--estimated-pdfs", options->estimated_pdf_flights,
          "The loop of Fig. 3 closed in 3-D: the tracking and learned predictors assume the pdfs that "
          "Table III in 3-D (acda climb-intention) estimates from this many 10-min flights, on the seeds "
          "after the network's; written to network_estimated_pdfs.csv (0: the true pdfs)")
      ->type_name("FLIGHTS")
      ->capture_default_str();
  command->add_flag("!--no-figures", options->figures, "Do not run the plot script");
  command->callback([options] { run_network(*options); });
}

}  // namespace acda::app
