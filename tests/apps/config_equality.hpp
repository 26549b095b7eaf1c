#pragma once
// Compares two configurations key by key through the config key table, every number bit for bit.
#include <gtest/gtest.h>

#include <cstring>
#include <type_traits>
#include <variant>

#include "config_keys.hpp"

namespace acda::test {

inline bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}
inline bool same_value(const double& a, const double& b) {
  return same_bits(a, b);
}
inline bool same_value(const int& a, const int& b) {
  return a == b;
}
inline bool same_value(const model::UavState& a, const model::UavState& b) {
  return same_bits(a[0], b[0]) && same_bits(a[1], b[1]) && same_bits(a[2], b[2]);
}
inline bool same_value(const std::string& a, const std::string& b) {
  return a == b;
}
inline bool same_value(const app::DistributionPointer& a, const app::DistributionPointer& b) {
  return (a == nullptr) == (b == nullptr) && (a == nullptr || a->describe() == b->describe());
}
inline bool same_value(const app::ManeuverProcessPointer& a, const app::ManeuverProcessPointer& b) {
  return (a == nullptr) == (b == nullptr) && (a == nullptr || a->name() == b->name());
}
inline bool same_value(const std::vector<model::TimeWindow>& a, const std::vector<model::TimeWindow>& b) {
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_bits(a[i].begin_s, b[i].begin_s) || !same_bits(a[i].end_s, b[i].end_s))
      return false;
  return true;
}

inline bool same_value(const std::vector<model::Pointing>& a, const std::vector<model::Pointing>& b) {
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_bits(a[i].azimuth_rad, b[i].azimuth_rad) || !same_bits(a[i].elevation_rad, b[i].elevation_rad))
      return false;
  return true;
}

/// Whether the field of `key` holds the same value in both.
inline bool same_key_value(const app::ConfigKey& key, app::Config a, app::Config b) {
  const app::ConfigField field_b = key.field(b);
  return std::visit(
      [&](const auto& value_a) {
        using Field = std::decay_t<decltype(value_a)>;
        if constexpr (std::is_same_v<Field, app::ChoiceField>)
          return value_a.text() == std::get<Field>(field_b).text();
        else
          return same_value(*value_a, *std::get<Field>(field_b));
      },
      key.field(a));
}

inline void expect_same_config(const app::Config& expected, const app::Config& actual) {
  for (const app::ConfigKey& key : app::config_keys())
    EXPECT_TRUE(same_key_value(key, expected, actual)) << "differs: " << key.name;
}

}  // namespace acda::test
