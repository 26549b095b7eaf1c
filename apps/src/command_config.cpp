// `acda config`: prints the full configuration, every key with its doc line, in the config file's format.
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "config_file.hpp"

namespace acda::app {

void add_config_command(CLI::App& app) {
  auto config_file = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand(
      "config",
      "Print the full configuration as a TOML config file, every key commented: the embedded "
      "defaults, or with --config FILE that file's values over them (a template to edit)");
  add_config_option(*command, *config_file);
  command->callback([config_file] { std::cout << format_config(load_config_or_defaults(*config_file)); });
}

}  // namespace acda::app
