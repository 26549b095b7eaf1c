#pragma once
// The orderings' verdicts (studies/ordering_verdicts.hpp) as output: verdicts.csv, a Markdown table, and a
// phrase for a sentence of report.md.
#include <string>
#include <vector>

#include "acda/studies/ordering_verdicts.hpp"

namespace acda::app {

/// table,claim,metric,realizations,mean_difference,standard_deviation,interval_low,interval_high,verdict,
/// realizations_to_resolve (0: no count resolves it); the claims and metrics hold no comma.
std::string verdicts_csv(const std::vector<studies::OrderingVerdict>& verdicts);
/// The same as a Markdown table.
std::string verdicts_markdown(const std::vector<studies::OrderingVerdict>& verdicts);
/// "**holds** on 60 paired realisations (-0.0021 m, 95 % interval -0.004 to -0.0002)", with "**not
/// resolved** ..., would need about N" or "no count resolves it" when the interval covers 0.
std::string verdict_phrase(const studies::OrderingVerdict& verdict);
/// The verdict of the claim `claim` among `verdicts`; throws std::out_of_range when there is none.
const studies::OrderingVerdict& find_verdict(const std::vector<studies::OrderingVerdict>& verdicts,
                                             const std::string& claim);

}  // namespace acda::app
