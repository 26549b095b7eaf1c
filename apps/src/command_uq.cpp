// `acda uq rule`: the Gauss rule of one distribution. `acda uq compare`: every uncertainty backend on the
// paper's mappings of the remote UAV's maneuver and their 3-D twins, against a reference of at least 12
// significant digits, written as compare.csv and compare.md (with the evaluations MPCM saves over Monte
// Carlo).
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "acda/uq/distributions.hpp"
#include "acda/uq/gauss_rule.hpp"
#include "commands.hpp"
#include "output_directory.hpp"
#include "uq_comparison.hpp"

namespace acda::app {
namespace {

std::string full_precision(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

void run_rule(const std::string& distribution_text, int points) {
  const auto distribution = uq::parse_distribution("--dist", distribution_text);
  uq::require_point_count("--points", points);
  const uq::GaussRule rule = uq::gauss_rule(*distribution, points);
  std::cout << "# " << distribution->describe() << ": " << points << "-point Gauss rule, weights sum to 1\n";
  std::cout << "node,weight\n";
  for (Eigen::Index j = 0; j < rule.size(); ++j)
    std::cout << full_precision(rule.nodes[j]) << "," << full_precision(rule.weights[j]) << "\n";
}

void run_compare(const std::string& config_file, const std::string& out_dir) {
  const studies::BackendComparisonSpec settings = load_compare_settings(config_file);
  OutputDirectory out(out_dir, "--out", "uq compare");
  const std::vector<studies::MappingResult> results = compare_backends(settings);
  out.write(
      {{"compare.csv", comparison_csv(results)}, {"compare.md", comparison_markdown(results, settings)}});
  out.commit();
  std::cout << "uq compare: " << results.size() << " mappings -> " << out_dir
            << "/{compare.csv,compare.md}\n";
}

}  // namespace

void add_uq_command(CLI::App& app) {
  CLI::App* uq =
      app.add_subcommand("uq", "Uncertainty backends: Gauss rules, and MPCM against Monte Carlo and others");
  uq->require_subcommand(1);

  auto distribution = std::make_shared<std::string>();
  auto points = std::make_shared<int>(5);
  CLI::App* rule =
      uq->add_subcommand("rule", "Print the Gauss rule (nodes, weights) of a distribution, full precision");
  rule->add_option("--dist", *distribution, "uniform:LO,HI | normal:MU,SIGMA | exponential:RATE | beta:A,B")
      ->required();
  rule->add_option("--points", *points, "Number of points")->capture_default_str();
  rule->callback([distribution, points] { run_rule(*distribution, *points); });

  auto config_file = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>("out/uq-compare");
  CLI::App* compare = uq->add_subcommand(
      "compare",
      "Every backend on the paper's mappings and their 3-D twins against a 12-digit reference; write "
      "compare.csv, compare.md");
  compare
      ->add_option(
          "--config", *config_file,
          "TOML file of study settings: speed, curvature (distributions as in `uq rule`), steps, "
          "mpcm_max_points, monte_carlo_max_exponent, sobol_max_exponent, smolyak_max_level, seed, "
          "replicates (runs of each random backend: its row's mean error and spread), extra_backends "
          "([\"name:size\", ...] of `acda list backends`, rows after the library's sweeps), climb_rate "
          "(the 3-D mappings' climb-rate distribution, default normal:0,1; \"\" for the 2-D mappings alone)")
      ->type_name("FILE");
  compare->add_option("--out", *out_dir, kOutputDirectoryHelp)->type_name("DIR")->capture_default_str();
  compare->callback([config_file, out_dir] { run_compare(*config_file, *out_dir); });
}

}  // namespace acda::app
