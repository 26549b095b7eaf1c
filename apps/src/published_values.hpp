#pragma once
// The paper's published numbers (papers/liu2020/published.toml, embedded), looked up by (table, row,
// column), e.g. ("I", "ukf", "gps") = 0.89 m.
#include <optional>
#include <string>
#include <vector>

namespace acda::app {

struct PublishedValue {
  std::string table, row, column;
  double value = 0.0;
  std::string unit, source;
};

/// Every entry, in the file's order (parsed once).
const std::vector<PublishedValue>& published_values();

/// The value, or nothing when the paper publishes none there.
std::optional<double> published(const std::string& table, const std::string& row, const std::string& column);

/// The row of Table II (published.toml) of a Table II controller ("learned-rssi" -> "rl_rssi",
/// "learned-fused" -> "rl_fusion", "gps-alignment" -> "gps_alignment"); nullptr for the others (the oracle).
const char* table2_published_row(const std::string& arm);

}  // namespace acda::app
