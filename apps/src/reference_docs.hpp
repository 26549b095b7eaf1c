#pragma once
// The reference pages docs/cli.md and docs/config.md, generated from the tables the program itself uses
// (the CLI11 app of commands.cpp, the config keys of config_keys.cpp), so they cannot drift from it.
#include <string>

#include <CLI/CLI.hpp>

namespace acda::app {

/// docs/cli.md: every command of `app` (built by add_commands), its description and its options with their
/// defaults, as Markdown.
std::string command_line_reference(const CLI::App& app);

/// docs/config.md: every config key by table, its default (the embedded configuration) and its doc line
/// with unit and range, as Markdown.
std::string config_reference();

}  // namespace acda::app
