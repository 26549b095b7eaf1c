#pragma once
// The files of `acda network`: the swarm study's summary, its realisations, its per-link means, its paired
// verdicts and the links of the first seed step by step (for the figure of the links over time), and the
// result as text for the ranks of an MPI run.
#include <string>
#include <vector>

#include "acda/sim/network_scenario.hpp"
#include "acda/studies/network_study.hpp"
#include "output_directory.hpp"

namespace acda::app {

/// network_summary.csv, network_realizations.csv, network_pairs.csv, network_verdicts.csv, network.md and
/// network_links.csv, for `result` of `scenario`.
std::vector<OutputFile> network_files(const sim::NetworkScenario& scenario,
                                      const studies::NetworkStudyResult& result);

/// The metrics of `result` as text (its first realisations are not carried: rank 0 keeps its own).
std::string network_result_text(const studies::NetworkStudyResult& result);
/// The result network_result_text wrote (no first realisations).
studies::NetworkStudyResult network_result_from_text(const std::string& text);
/// The parts in seed order as one result; the first realisations are the first part's.
studies::NetworkStudyResult merge_network_results(std::vector<studies::NetworkStudyResult> parts);

}  // namespace acda::app
