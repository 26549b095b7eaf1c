#pragma once
// The rows of an intention table in 3-D flight (acda/sim/climb_intention_study.hpp) as files: the vertical
// and horizontal halves of `acda climb-intention`, and the pdfs `acda network --estimated-pdfs` assumed.
#include <span>
#include <string>

#include "acda/sim/intention_study.hpp"

namespace acda::app {

/// quantity,symbol,unit,true_value,estimated,standard_error: a line per row.
std::string intention_rows_csv(std::span<const sim::IntentionRow> rows);
/// The same as a Markdown table (| quantity (unit) | symbol | true | estimated |), 4 significant digits.
std::string intention_rows_markdown(std::span<const sim::IntentionRow> rows);

}  // namespace acda::app
