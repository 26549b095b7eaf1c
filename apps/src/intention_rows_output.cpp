#include "intention_rows_output.hpp"

#include <sstream>

#include "output_number.hpp"

namespace acda::app {

std::string intention_rows_csv(std::span<const sim::IntentionRow> rows) {
  std::ostringstream out;
  out << "quantity,symbol,unit,true_value,estimated,standard_error\n";
  for (const sim::IntentionRow& row : rows)
    out << row.quantity << ',' << row.symbol << ',' << row.unit << ',' << number_text(row.true_value) << ','
        << number_text(row.estimated.mean) << ',' << number_text(row.estimated.standard_error) << '\n';
  return out.str();
}

std::string intention_rows_markdown(std::span<const sim::IntentionRow> rows) {
  std::ostringstream out;
  out << "| quantity | symbol | true | estimated |\n|---|---|---|---|\n";
  for (const sim::IntentionRow& row : rows)
    out << "| " << row.quantity << " (" << row.unit << ") | " << row.symbol << " | "
        << format_text("%.4g", row.true_value) << " | "
        << format_text("%.4g +- %.2g", row.estimated.mean, row.estimated.standard_error) << " |\n";
  return out.str();
}

}  // namespace acda::app
