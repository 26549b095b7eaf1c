#include "config_value.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>

#include "acda/error.hpp"
#include "acda/uq/distributions.hpp"
#include "output_number.hpp"

namespace acda::app {
namespace {

// A TOML float, or an integer taken as a double.
std::optional<double> number(const toml::node& node) {
  return node.value<double>();
}

// The `count` numbers of an array, or nothing if `node` is not exactly that.
std::optional<std::vector<double>> numbers(const toml::node& node, std::size_t count) {
  const toml::array* array = node.as_array();
  if (array == nullptr || array->size() != count)
    return std::nullopt;
  std::vector<double> values;
  for (const toml::node& element : *array) {
    const std::optional<double> value = number(element);
    if (!value)
      return std::nullopt;
    values.push_back(*value);
  }
  return values;
}

void read_into(const toml::node& node, const std::string& key, double* field) {
  const std::optional<double> value = number(node);
  if (!value)
    throw InvalidArgument(key, toml_text(node), "must be a number");
  *field = *value;
}

void read_into(const toml::node& node, const std::string& key, int* field) {
  const std::optional<std::int64_t> value = node.value_exact<std::int64_t>();
  if (!value)
    throw InvalidArgument(key, toml_text(node), "must be an integer");
  if (*value < std::numeric_limits<int>::min() || *value > std::numeric_limits<int>::max())
    throw InvalidArgument(key, toml_text(node),
                          "must be an integer in [" + std::to_string(std::numeric_limits<int>::min()) + ", " +
                              std::to_string(std::numeric_limits<int>::max()) + "]");
  *field = static_cast<int>(*value);
}

void read_into(const toml::node& node, const std::string& key, model::UavState* field) {
  const std::optional<std::vector<double>> values = numbers(node, 3);
  if (!values)
    throw InvalidArgument(key, toml_text(node), "must be an array of 3 numbers [x_m, y_m, heading_rad]");
  *field = model::UavState((*values)[0], (*values)[1], (*values)[2]);
}

/// The pairs of numbers of an array of pairs; throws InvalidArgument(key, the node, `allowed`) otherwise.
std::vector<std::array<double, 2>> number_pairs(const toml::node& node, const std::string& key,
                                                const std::string& allowed) {
  const toml::array* array = node.as_array();
  if (array == nullptr)
    throw InvalidArgument(key, toml_text(node), allowed);
  std::vector<std::array<double, 2>> pairs;
  for (const toml::node& element : *array) {
    const std::optional<std::vector<double>> pair = numbers(element, 2);
    if (!pair)
      throw InvalidArgument(key, toml_text(node), allowed);
    pairs.push_back({(*pair)[0], (*pair)[1]});
  }
  return pairs;
}

void read_into(const toml::node& node, const std::string& key, std::vector<model::TimeWindow>* field) {
  field->clear();
  for (const auto& [begin, end] : number_pairs(
           node, key, "must be an array of [begin_s, end_s] pairs of numbers, e.g. [[10, 20], [30, 35]]"))
    field->push_back({begin, end});
}

void read_into(const toml::node& node, const std::string& key, std::vector<model::Pointing>* field) {
  field->clear();
  for (const auto& [azimuth, elevation] : number_pairs(node, key,
                                                       "must be an array of [azimuth_rad, elevation_rad] "
                                                       "pairs of numbers, e.g. [[0.1, 0], [-0.2, 0.05]]"))
    field->push_back({azimuth, elevation});
}

void read_into(const toml::node& node, const std::string& key, std::string* field) {
  const std::optional<std::string> value = node.value_exact<std::string>();
  if (!value)
    throw InvalidArgument(key, toml_text(node), "must be a string");
  *field = *value;
}

void read_into(const toml::node& node, const std::string& key, const ChoiceField& field) {
  const std::optional<std::string> value = node.value_exact<std::string>();
  if (!value)
    throw InvalidArgument(key, toml_text(node), "must be a string, one of " + joined_names(field.names()));
  field.set(key, *value);
}

void read_into(const toml::node& node, const std::string& key, DistributionPointer* field) {
  const std::optional<std::string> value = node.value_exact<std::string>();
  if (!value)
    throw InvalidArgument(key, toml_text(node),
                          "must be a string: a distribution such as \"beta:2,5,10,15\", or \"\"");
  *field = value->empty() ? nullptr : uq::parse_distribution(key, *value);
}

void read_into(const toml::node& node, const std::string& key, ManeuverProcessPointer* field) {
  const std::optional<std::string> value = node.value_exact<std::string>();
  if (!value)
    throw InvalidArgument(
        key, toml_text(node),
        "must be a string, one of " + joined_names(model::maneuver_process_registry().names()));
  *field = model::make_maneuver_process(key, *value);
}

void write_from(toml::table& table, const std::string& leaf, const ManeuverProcessPointer* field) {
  table.insert_or_assign(leaf, *field ? (*field)->name() : std::string());
}

void write_from(toml::table& table, const std::string& leaf, const DistributionPointer* field) {
  table.insert_or_assign(leaf, *field ? (*field)->describe() : std::string());
}

void write_from(toml::table& table, const std::string& leaf, const ChoiceField& field) {
  table.insert_or_assign(leaf, field.text());
}

void write_from(toml::table& table, const std::string& leaf, const std::string* value) {
  table.insert_or_assign(leaf, *value);
}

void write_from(toml::table& table, const std::string& leaf, const double* value) {
  table.insert_or_assign(leaf, *value);
}

void write_from(toml::table& table, const std::string& leaf, const int* value) {
  table.insert_or_assign(leaf, static_cast<std::int64_t>(*value));
}

void write_from(toml::table& table, const std::string& leaf, const model::UavState* state) {
  table.insert_or_assign(leaf, toml::array{(*state)[0], (*state)[1], (*state)[2]});
}

void write_from(toml::table& table, const std::string& leaf, const std::vector<model::TimeWindow>* windows) {
  toml::array pairs;
  for (const model::TimeWindow& window : *windows)
    pairs.push_back(toml::array{window.begin_s, window.end_s});
  table.insert_or_assign(leaf, std::move(pairs));
}

void write_from(toml::table& table, const std::string& leaf, const std::vector<model::Pointing>* directions) {
  toml::array pairs;
  for (const model::Pointing& direction : *directions)
    pairs.push_back(toml::array{direction.azimuth_rad, direction.elevation_rad});
  table.insert_or_assign(leaf, std::move(pairs));
}

}  // namespace

void read_config_value(const toml::node& node, const std::string& key, ConfigField field) {
  std::visit([&](const auto& target) { read_into(node, key, target); }, field);
}

void write_config_value(toml::table& table, const std::string& leaf, ConfigField field) {
  std::visit([&](const auto& value) { write_from(table, leaf, value); }, field);
}

std::string toml_text(const toml::node& node) {
  if (const toml::value<double>* value = node.as_floating_point()) {
    std::string text = number_text(value->get());
    if (text.find_first_of(".en") == std::string::npos)
      text += ".0";  // "45" would read back as an integer
    return text;
  }
  if (const toml::array* array = node.as_array()) {
    std::string text = "[";
    for (std::size_t i = 0; i < array->size(); ++i)
      text += (i == 0 ? "" : ", ") + toml_text(*array->get(i));
    return text + "]";
  }
  std::ostringstream text;
  text << toml::node_view<const toml::node>{&node};
  return text.str();
}

}  // namespace acda::app
