// `acda config` end to end: the printed configuration is a config file that loads back to the same values.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "acda_process.hpp"
#include "config_equality.hpp"
#include "config_file.hpp"

namespace acda::test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

TEST(ConfigCommand, PrintsTheDefaultsWhichLoadBackEqual) {
  AcdaSandbox sandbox;
  const AcdaResult result = sandbox.run("config");
  ASSERT_EQ(result.exit_status, 0) << result.err;
  EXPECT_THAT(result.out, StartsWith("# acda configuration"));
  expect_same_config(app::Config{}, app::parse_config(result.out, "printed.toml"));
}

TEST(ConfigCommand, PrintedConfigRunsTheSameSimulationAsTheDefaults) {
  AcdaSandbox sandbox;
  write_text(sandbox.work() / "printed.toml", sandbox.run("config").out);
  ASSERT_EQ(sandbox.run("simulate --out defaults").exit_status, 0);
  ASSERT_EQ(sandbox.run("simulate --config printed.toml --out printed").exit_status, 0);
  EXPECT_EQ(read_text(sandbox.work() / "defaults/trajectory.csv"),
            read_text(sandbox.work() / "printed/trajectory.csv"));
}

TEST(ConfigCommand, WithAConfigFilePrintsItsValuesOverTheDefaults) {
  AcdaSandbox sandbox;
  write_text(sandbox.work() / "mine.toml", "step_s = 0.5\n[uav2.gps]\ndenied_windows = [[3, 4.5]]\n");
  const AcdaResult result = sandbox.run("config --config mine.toml");
  ASSERT_EQ(result.exit_status, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("\nstep_s = 0.5\n"));
  EXPECT_THAT(result.out, HasSubstr("[uav2.gps]\n"));
  EXPECT_THAT(result.out, HasSubstr("\ndenied_windows = [[3.0, 4.5]]\n"));
  const app::Config printed = app::parse_config(result.out, "printed.toml");
  EXPECT_EQ(printed.scenario.step_s, 0.5);
  EXPECT_EQ(printed.scenario.uavs[1].gps.denied_windows.size(), 1u);
}

TEST(ConfigCommand, HelpListsTheCommandsAndTheConfigOption) {
  AcdaSandbox sandbox;
  const AcdaResult top = sandbox.run("--help");
  EXPECT_EQ(top.exit_status, 0);
  EXPECT_THAT(top.out, HasSubstr("simulate"));
  EXPECT_THAT(top.out, HasSubstr("config"));
  const AcdaResult config = sandbox.run("config --help");
  EXPECT_EQ(config.exit_status, 0);
  EXPECT_THAT(config.out, HasSubstr("--config"));
  EXPECT_THAT(config.out, HasSubstr("every key commented"));
}

}  // namespace
}  // namespace acda::test
