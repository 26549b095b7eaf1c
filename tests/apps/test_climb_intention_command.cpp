// `acda climb-intention` end to end: its files, the same whatever --jobs, the table's true values those of
// the [network] config, bad input named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "acda_process.hpp"
#include "csv_table.hpp"

namespace acda::test {
namespace {

using ::testing::HasSubstr;

TEST(ClimbIntentionCommand, WritesItsFilesTheSameWhateverTheJobs) {
  AcdaSandbox sandbox;
  write_text(sandbox.work() / "swarm.toml", "[network.vertical]\nclimb_rate_std_mps = 2.0\n");
  const std::string command = "climb-intention --config swarm.toml --realizations 6 --duration 300 --quiet";
  const AcdaResult one = sandbox.run(command + " --jobs 1 --out one");
  ASSERT_EQ(one.exit_status, 0) << one.err;
  const AcdaResult two = sandbox.run(command + " --jobs 2 --out two");
  ASSERT_EQ(two.exit_status, 0) << two.err;
  for (const char* file : {"climb_intention.md", "climb_intention_table.csv",
                           "climb_intention_horizontal.csv", "climb_intention.csv"})
    EXPECT_EQ(read_text(sandbox.work() / "one" / file), read_text(sandbox.work() / "two" / file)) << file;
  const CsvTable table = read_csv(read_text(sandbox.work() / "one/climb_intention_table.csv"));
  ASSERT_EQ(table.rows.size(), 4u);
  EXPECT_EQ(table.rows[1][table.column("quantity")], "climb rate variance");
  EXPECT_EQ(table.rows[1][table.column("true_value")], "4");  // 2 m/s squared, from the config
  const CsvTable realizations = read_csv(read_text(sandbox.work() / "one/climb_intention.csv"));
  ASSERT_EQ(realizations.rows.size(), 6u);
  EXPECT_EQ(realizations.rows[0][realizations.column("increments")], "299");
  EXPECT_FALSE(realizations.rows[0][realizations.column("speed_mean_mps")].empty());
  const CsvTable horizontal = read_csv(read_text(sandbox.work() / "one/climb_intention_horizontal.csv"));
  ASSERT_EQ(horizontal.rows.size(), 7u);  // Table III's rows
  EXPECT_EQ(horizontal.rows[0][horizontal.column("quantity")], "speed mean");
  EXPECT_EQ(horizontal.rows[0][horizontal.column("true_value")], "12.5");
}

TEST(ClimbIntentionCommand, BadInputIsNamed) {
  AcdaSandbox sandbox;
  const AcdaResult duration = sandbox.run("climb-intention --duration -1 --out out");
  EXPECT_NE(duration.exit_status, 0);
  EXPECT_THAT(duration.err, HasSubstr("--duration"));
  write_text(sandbox.work() / "level.toml", "[network.vertical]\nclimb_rate_std_mps = 0.0\n");
  const AcdaResult level = sandbox.run("climb-intention --config level.toml --out out");
  EXPECT_NE(level.exit_status, 0);
  EXPECT_THAT(level.err, HasSubstr("climb"));
}

}  // namespace
}  // namespace acda::test
