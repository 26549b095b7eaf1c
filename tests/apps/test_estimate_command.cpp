// `acda estimate` end to end: every file with every row, the paper's column, bad input exit 2 without output.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "acda/sim/estimation_study.hpp"
#include "acda_process.hpp"
#include "csv_table.hpp"

namespace acda::test {
namespace {

using ::testing::HasSubstr;

TEST(EstimateCommand, WritesEstimatesAndTableOneWithEveryRow) {
  AcdaSandbox sandbox;
  write_text(sandbox.work() / "small.toml", "[estimation]\nparticle_count = 500\n");
  const AcdaResult result = sandbox.run("estimate --config small.toml --realizations 3 --seed 4 --out out");
  ASSERT_EQ(result.exit_status, 0) << result.err;
  EXPECT_EQ(result.err, "");  // no progress line: stderr is not a terminal
  EXPECT_THAT(result.out, HasSubstr("estimate: 3 realisations from seed 4"));

  const std::size_t rows = sim::estimation_rows().size();
  const CsvTable table = read_csv(read_text(sandbox.work() / "out/table1.csv"));
  ASSERT_EQ(table.rows.size(), rows);
  EXPECT_EQ(table.header.front(), "estimator");
  for (std::size_t r = 0; r < rows; ++r) {
    EXPECT_EQ(table.header.size(), table.rows[r].size()) << r;
    EXPECT_EQ(table.cell(r, "realizations"), "3");
    EXPECT_GT(table.number(r, "mean_error_m"), 0.0);
    EXPECT_GT(table.number(r, "time_per_step_us"), 0.0);
  }
  EXPECT_EQ(table.cell(0, "estimator"), "mpcm-ukf paper");
  EXPECT_EQ(table.cell(0, "paper_mean_error_m"), "0.89");

  const std::string markdown = read_text(sandbox.work() / "out/table1.md");
  EXPECT_THAT(markdown, HasSubstr("# Table I"));
  EXPECT_THAT(markdown, HasSubstr("| 5.13 |"));

  const CsvTable estimates = read_csv(read_text(sandbox.work() / "out/estimates.csv"));
  EXPECT_EQ(estimates.header.size(), 12u);
  EXPECT_EQ(estimates.header[5], "x_m");
  // every row, every step of the first realisation, then the local UAV's 45 GPS fixes
  ASSERT_EQ(estimates.rows.size(), (rows + 1) * 45);
  EXPECT_EQ(estimates.cell(0, "seed"), "4");
  EXPECT_EQ(estimates.cell(rows * 45, "mode"), "own gps");
  EXPECT_LT(estimates.number(rows * 45, "error_m"), 6.0);  // a 1 m-per-axis fix, not something else
}

TEST(EstimateCommand, BadInputExitsTwoWithoutOutput) {
  AcdaSandbox sandbox;
  write_text(sandbox.work() / "bad.toml", "[estimation]\nparticle_count = 0\n");
  for (const char* arguments :
       {"estimate --realizations 0 --out out", "estimate --config bad.toml --out out"}) {
    const AcdaResult result = sandbox.run(arguments);
    EXPECT_EQ(result.exit_status, 2) << arguments;
    EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "out")) << arguments;
  }
  EXPECT_THAT(sandbox.run("estimate --config bad.toml").err, HasSubstr("estimation.particle_count"));
}

}  // namespace
}  // namespace acda::test
