#pragma once
// Everything `acda reproduce` measured (the library protocol's tables, studies/reproduce.hpp, and what the
// command adds: its options, the configuration, the figures, the time of each part), and the report that
// sets it beside the paper (report.md).
#include <string>
#include <vector>

#include "acda/studies/reproduce.hpp"
#include "plot_runner.hpp"
#include "study_runs.hpp"

namespace acda::app {

/// One part of the run and its wall time.
struct TimedPart {
  std::string name;
  double seconds = 0.0;
};

struct ReproduceResults {
  StudyRunOptions options;
  std::string config_text;  ///< the whole configuration used (parameters.toml)
  studies::ReproduceSpec spec;
  studies::ReproduceResult tables;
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
