#pragma once
// The TOML config file: loaded over the embedded defaults (Config{}), validated before anything runs, and
// printed back in full with every key commented (`acda config`). The keys are those of config_keys.hpp.
#include <string>
#include <string_view>

#include <toml++/toml.h>
#include <CLI/CLI.hpp>

#include "config_keys.hpp"

namespace acda::app {

/// The defaults overlaid with the keys of the TOML document `text`, validated. `source_name` names the
/// document in messages. Throws ConfigFileError (an acda::InvalidArgument naming the file, the line, the key,
/// the value and what is allowed) on a syntax error, an unknown key, a wrong type or an out-of-range value.
Config parse_config(std::string_view text, const std::string& source_name);

/// parse_config of the file at `path`; an acda::InvalidArgument too when it cannot be read.
Config load_config_file(const std::string& path);

/// Throws acda::InvalidArgument naming `option` unless `path` is a regular file (a directory, a FIFO or a
/// device is refused before it is opened).
void require_regular_file(const std::string& option, const std::string& path);

/// load_config_file(path), or the validated defaults when `path` is empty.
Config load_config_or_defaults(const std::string& path);

/// The --config option of a command that reads a config file, bound to `path` (empty: the defaults).
CLI::Option* add_config_option(CLI::App& command, std::string& path);

/// Every key's value as nested TOML tables ("uav1.mobility.speed_min_mps" under uav1 -> mobility).
toml::table config_table(const Config& config);

/// The complete config file of `config`, each key preceded by its doc line; parse_config reads it back to
/// the same values.
std::string format_config(const Config& config);

}  // namespace acda::app
