#pragma once
// The studies behind `acda estimate`, `acda control` and `acda reproduce`: each runs on the config's
// scenario, writes its files into a directory and returns its result, so that `reproduce` runs the same
// code as the single commands.
#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "acda/sim/estimation_study.hpp"
#include "acda/sim/experiment.hpp"
#include "config_keys.hpp"

namespace acda::app {

/// What every study command takes on its command line.
struct StudyRunOptions {
  std::string config_file;
  std::uint64_t seed = 1;
  int realizations = 10;  ///< the paper's
  int jobs = 0;           ///< threads; 0: every core. The tables do not depend on it.
  bool quiet = false;     ///< no progress line
  std::string out_dir;
  /// Throws acda::InvalidArgument naming the option.
  void validate() const;
};

/// Adds --config, --seed, --realizations, --jobs, --quiet and --out (default `default_out`).
void add_study_options(CLI::App& command, StudyRunOptions& options, const std::string& default_out);

/// Table I: writes estimates.csv, table1.csv, table1.md into options.out_dir.
sim::EstimationStudyResult run_table1(const Config& config, const StudyRunOptions& options);

/// Table II: writes table2.csv, table2.md, realizations.csv, steps.csv into options.out_dir.
sim::ExperimentResult run_table2(const Config& config, const StudyRunOptions& options);

}  // namespace acda::app
