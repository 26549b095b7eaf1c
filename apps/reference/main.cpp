// acda-reference: prints docs/cli.md (`acda-reference cli`) or docs/config.md (`acda-reference config`),
// generated from the program's own tables (reference_docs.hpp). Run by ./scripts/docs; a test compares.
#include <cstring>
#include <iostream>

#include "acda/solvers/register.hpp"
#include "commands.hpp"
#include "reference_docs.hpp"

int main(int argc, char** argv) {
  if (argc != 2 || (std::strcmp(argv[1], "cli") != 0 && std::strcmp(argv[1], "config") != 0)) {
    std::cerr << "usage: acda-reference cli|config   (prints docs/cli.md or docs/config.md)\n";
    return 2;
  }
  acda::solvers::register_solvers();  // the config's solver names are checked against the registries
  if (std::strcmp(argv[1], "config") == 0) {
    std::cout << acda::app::config_reference();
  } else {
    CLI::App app;
    acda::app::add_commands(app);
    std::cout << acda::app::command_line_reference(app);
  }
  std::cout.flush();
  return std::cout ? 0 : 1;
}
