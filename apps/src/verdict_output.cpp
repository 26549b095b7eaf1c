#include "verdict_output.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "output_number.hpp"

namespace acda::app {

namespace {

std::string short_number(double value) {
  return format_text("%.3g", value);
}

/// "would need about N" / "no count resolves it" for a verdict the interval leaves open.
std::string resolving_text(const sim::PairedVerdict& v) {
  if (v.realizations_to_resolve == 0)
    return v.realizations < 2 ? "no spread measured" : "no count resolves it (zero mean difference)";
  return "would need about " + std::to_string(v.realizations_to_resolve);
}

}  // namespace

std::string verdicts_csv(const std::vector<studies::OrderingVerdict>& verdicts) {
  std::ostringstream csv;
  csv << "table,claim,metric,realizations,mean_difference,standard_deviation,interval_low,interval_high,"
         "verdict,realizations_to_resolve\n";
  for (const studies::OrderingVerdict& o : verdicts) {
    const sim::PairedVerdict& v = o.verdict;
    csv << o.table << ',' << o.claim << ',' << o.metric << ',' << v.realizations << ','
        << number_text(v.mean_difference) << ',' << number_text(v.standard_deviation) << ','
        << number_text(v.interval_low) << ',' << number_text(v.interval_high) << ',' << to_string(v.verdict)
        << ',' << v.realizations_to_resolve << '\n';
  }
  return csv.str();
}

std::string verdicts_markdown(const std::vector<studies::OrderingVerdict>& verdicts) {
  std::ostringstream md;
  md << "| table | claim | metric | R | mean difference | 95 % interval | verdict | realisations to resolve "
        "|\n|---|---|---|---:|---:|---|---|---:|\n";
  for (const studies::OrderingVerdict& o : verdicts) {
    const sim::PairedVerdict& v = o.verdict;
    md << "| " << o.table << " | " << o.claim << " | " << o.metric << " | " << v.realizations << " | "
       << short_number(v.mean_difference) << " | " << short_number(v.interval_low) << " to "
       << short_number(v.interval_high) << " | " << to_string(v.verdict) << " | "
       << (v.realizations_to_resolve == 0 ? std::string("-") : std::to_string(v.realizations_to_resolve))
       << " |\n";
  }
  return md.str();
}

std::string verdict_phrase(const studies::OrderingVerdict& o) {
  const sim::PairedVerdict& v = o.verdict;
  std::string text = std::string("**") + to_string(v.verdict) + "** on " + std::to_string(v.realizations) +
                     " paired realisations (" + short_number(v.mean_difference) + ", 95 % interval " +
                     short_number(v.interval_low) + " to " + short_number(v.interval_high) + ")";
  if (v.verdict == sim::Verdict::kNotResolved)
    text += ": " + resolving_text(v);
  return text;
}

const studies::OrderingVerdict& find_verdict(const std::vector<studies::OrderingVerdict>& verdicts,
                                             const std::string& claim) {
  const auto found = std::find_if(verdicts.begin(), verdicts.end(),
                                  [&](const studies::OrderingVerdict& v) { return v.claim == claim; });
  if (found == verdicts.end())
    throw std::out_of_range("no verdict on " + claim);
  return *found;
}

}  // namespace acda::app
