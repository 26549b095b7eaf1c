// The generated reference pages (reference_docs.hpp) hold every command, option and config key the program
// has, with the defaults `--help` and `acda config` print; a `|` in a description does not break a table.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "commands.hpp"
#include "config_keys.hpp"
#include "reference_docs.hpp"

namespace acda::app {
namespace {

using ::testing::HasSubstr;

void expect_every_option_listed(const CLI::App& command, const std::string& reference) {
  for (const CLI::Option* option : command.get_options()) {
    if (option == command.get_help_ptr() || !option->nonpositional())
      continue;
    EXPECT_THAT(reference, HasSubstr("| `" + option->get_name()))
        << command.get_name() << " " << option->get_name();
  }
  for (const CLI::App* sub : command.get_subcommands([](const CLI::App*) { return true; })) {
    EXPECT_THAT(reference, HasSubstr(" " + sub->get_name() + "`\n\n" + sub->get_description()));
    expect_every_option_listed(*sub, reference);
  }
}

TEST(ReferenceDocs, TheCommandLinePageListsEveryCommandAndOption) {
  CLI::App app;
  add_commands(app);
  const std::string reference = command_line_reference(app);
  EXPECT_THAT(reference, HasSubstr("## `acda uq rule`"));
  EXPECT_THAT(reference, HasSubstr("| `--realizations INT` | `10` |"));
  expect_every_option_listed(app, reference);
}

TEST(ReferenceDocs, APipeInADescriptionIsEscapedInItsTableCell) {
  CLI::App app;
  add_commands(app);
  EXPECT_THAT(command_line_reference(app), HasSubstr("uniform:LO,HI \\| normal:MU,SIGMA"));
}

TEST(ReferenceDocs, TheConfigPageListsEveryKeyWithItsDefault) {
  const std::string reference = config_reference();
  for (const ConfigKey& key : config_keys())
    EXPECT_THAT(reference, HasSubstr("| `" + key.leaf() + "` | `")) << key.name;
  EXPECT_THAT(reference, HasSubstr("## `[uav1.mobility]`\n\n| key | default | meaning |"));
  EXPECT_THAT(reference, HasSubstr("| `speed_max_mps` | `15.0` |"));
}

}  // namespace
}  // namespace acda::app
