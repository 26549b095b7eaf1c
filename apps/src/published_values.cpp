#include "published_values.hpp"

#include <stdexcept>

#include <toml++/toml.h>

#include "embedded_files.hpp"

namespace acda::app {

namespace {

std::vector<PublishedValue> parse_published() {
  // The file is ours and fixed at build time: a malformed entry is a build defect, not user input.
  const toml::table file = toml::parse(published_toml(), std::string_view{"papers/liu2020/published.toml"});
  std::vector<PublishedValue> values;
  const toml::array* entries = file["values"].as_array();
  if (entries == nullptr)
    throw std::logic_error("papers/liu2020/published.toml: no `values` array");
  for (const toml::node& node : *entries) {
    const toml::table& entry = *node.as_table();
    const auto text = [&](const char* key) { return entry[key].value<std::string>().value(); };
    values.push_back({text("table"), text("row"), text("column"), entry["value"].value<double>().value(),
                      text("unit"), text("source")});
  }
  return values;
}

}  // namespace

const std::vector<PublishedValue>& published_values() {
  static const std::vector<PublishedValue> values = parse_published();
  return values;
}

std::optional<double> published(const std::string& table, const std::string& row, const std::string& column) {
  for (const PublishedValue& v : published_values())
    if (v.table == table && v.row == row && v.column == column)
      return v.value;
  return std::nullopt;
}

const char* table2_published_row(const std::string& arm) {
  return arm == "learned-rssi"    ? "rl_rssi"
         : arm == "learned-fused" ? "rl_fusion"
         : arm == "gps-alignment" ? "gps_alignment"
                                  : nullptr;
}

}  // namespace acda::app
