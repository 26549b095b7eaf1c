#include "table3_output.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "output_number.hpp"
#include "published_values.hpp"

namespace acda::app {

namespace {

/// The row of published.toml's Table III for a symbol of intention_rows().
const char* published_column(const std::string& symbol) {
  if (symbol == "mu_v")
    return "mu_v";
  if (symbol == "sigma_v^2")
    return "sigma_v2";
  if (symbol == "mu_2")
    return "mu_2";
  if (symbol == "sigma_2^2")
    return "sigma_2_2";
  if (symbol == "1/lambda_2")
    return "lambda_2";
  return nullptr;
}

std::string cell(double value) {
  return std::isfinite(value) ? number_text(value) : "";
}

std::string cell(const std::optional<double>& value) {
  return value ? number_text(*value) : "";
}

std::string significant(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

}  // namespace

double relative_error(const sim::IntentionRow& row) {
  const double difference = row.estimated.mean - row.true_value;
  return row.true_value != 0.0 ? difference / std::abs(row.true_value) : std::nan("");
}

PaperTable3Cell paper_table3(const sim::IntentionRow& row) {
  const char* column = published_column(row.symbol);
  if (column == nullptr)
    return {};
  return {published("III", "estimated", column), published("III", "real", column)};
}

std::string table3_csv(const sim::IntentionStudyResult& result) {
  std::ostringstream csv;
  csv << "quantity,symbol,unit,true_value,estimated_value,standard_error,relative_error,paper_estimated,"
         "paper_real\n";
  for (const sim::IntentionRow& row : result.rows) {
    const PaperTable3Cell paper = paper_table3(row);
    csv << row.quantity << ',' << row.symbol << ',' << row.unit << ',' << number_text(row.true_value) << ','
        << cell(row.estimated.mean) << ',' << cell(row.estimated.standard_error) << ','
        << cell(relative_error(row)) << ',' << cell(paper.estimated) << ',' << cell(paper.real) << '\n';
  }
  return csv.str();
}

std::string table3_markdown(const sim::IntentionStudyResult& result) {
  std::ostringstream md;
  md << "| quantity | symbol | true | estimated (+- s.e.) | relative error | paper estimated | paper real |\n"
     << "|---|---|---:|---:|---:|---:|---:|\n";
  for (const sim::IntentionRow& row : result.rows) {
    const PaperTable3Cell paper = paper_table3(row);
    const double relative = relative_error(row);
    md << "| " << row.quantity << " (" << row.unit << ") | " << row.symbol << " | "
       << significant(row.true_value) << " | " << significant(row.estimated.mean) << " +- "
       << significant(row.estimated.standard_error) << " | "
       << (std::isfinite(relative) ? significant(100.0 * relative) + " %" : "") << " | "
       << cell(paper.estimated) << " | " << cell(paper.real) << " |\n";
  }
  return md.str();
}

std::string intention_trajectory_csv(const sim::IntentionTrace& trace) {
  std::ostringstream csv;
  csv << "step,time_s,uav,true_x_m,true_y_m,gps_x_m,gps_y_m,estimated_x_m,estimated_y_m\n";
  for (std::size_t uav = 0; uav < trace.truth.size(); ++uav)
    for (std::size_t k = 0; k < trace.truth[uav].size(); ++k) {
      const auto& truth = trace.truth[uav][k];
      const auto& gps = trace.gps[uav][k];
      const auto& smoothed = trace.smoothed[uav][k];
      csv << k << ',' << number_text(static_cast<double>(k) * trace.step_s) << ',' << uav + 1 << ','
          << number_text(truth.x()) << ',' << number_text(truth.y()) << ',' << cell(gps.x()) << ','
          << cell(gps.y()) << ',' << cell(smoothed.x()) << ',' << cell(smoothed.y()) << '\n';
    }
  return csv.str();
}

std::string threshold_sweep_markdown(const std::vector<studies::ThresholdSweepRow>& rows) {
  std::ostringstream md;
  md << "| threshold (rad/s) | switch rate, eq. 34 (1/s) | mean duration (s) |\n|---:|---:|---:|\n";
  for (const studies::ThresholdSweepRow& row : rows)
    md << "| " << significant(row.threshold_radps) << " | " << significant(row.rate.estimated.mean) << " +- "
       << significant(row.rate.estimated.standard_error) << " | " << significant(row.duration.estimated.mean)
       << " +- " << significant(row.duration.estimated.standard_error) << " |\n";
  if (!rows.empty())
    md << "| truth | " << significant(rows.front().rate.true_value) << " | "
       << significant(rows.front().duration.true_value) << " |\n";
  return md.str();
}

}  // namespace acda::app
