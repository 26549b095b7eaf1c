#pragma once
// The one table of config keys: each dotted key of the TOML file, a one-line doc (unit, meaning) and the
// field of Config it sets. Loading, `acda config` printing and the parameters of summary.json all walk it,
// so a key added here is read, printed, documented and reported at once.
//
// To add settings (estimation, control, uq, ...): add their options struct as a member of Config and
// their keys to config_keys.cpp (a new kind of value also needs a ConfigField alternative).
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "acda/sim/estimation_study.hpp"
#include "acda/sim/network_scenario.hpp"
#include "acda/sim/scenario.hpp"
#include "acda/studies/control_settings.hpp"
#include "acda/studies/table2.hpp"
#include "config_value.hpp"

namespace acda::app {

/// Everything a config file can set. Default-constructed: the embedded default (the paper's study).
struct Config {
  sim::Scenario scenario;
  sim::EstimationStudyOptions estimation;  ///< [estimation]: the estimators of `acda estimate` (Table I).
  studies::ControlSettings control;        ///< [control]: the controllers of `acda control` (Table II).
  sim::NetworkScenario network;            ///< [network]: the swarm of `acda network`.
};

struct ConfigKey {
  std::string name;  ///< dotted, as in the file and in messages: "uav1.mobility.speed_min_mps".
  std::string doc;   ///< one line: unit and meaning.
  std::function<ConfigField(Config&)> field;

  /// "uav1.mobility" of "uav1.mobility.speed_min_mps"; "" for a key at the root.
  std::string table() const;
  /// "speed_min_mps" of "uav1.mobility.speed_min_mps".
  std::string leaf() const;
};

/// Every key, in the order `acda config` prints them (the keys of one table together).
const std::vector<ConfigKey>& config_keys();

/// The key named `name`, or nullptr.
const ConfigKey* find_config_key(std::string_view name);

/// Whether `name` is a table holding keys ("uav1", "uav1.mobility").
bool is_config_table(std::string_view name);

/// The keys a user may have meant by the unknown `name` (a close spelling, or the same leaf in another
/// table); empty if none is close.
std::vector<std::string> similar_config_keys(std::string_view name);

/// The tables a user may have meant by the unknown table `name` (a close spelling); empty if none is close.
std::vector<std::string> similar_config_tables(std::string_view name);

}  // namespace acda::app
