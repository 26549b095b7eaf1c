// `acda reproduce` end to end: every file with every row, the paper's columns equal to
// papers/liu2020/published.toml (read here on its own), figures when a Python with matplotlib is there; and
// the tables of the study commands the same, bit for bit, whatever --jobs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <tuple>

#include <toml++/toml.h>

#include "acda/sim/estimation_study.hpp"
#include "acda_process.hpp"
#include "csv_table.hpp"

namespace acda::test {
namespace {

using ::testing::HasSubstr;

using PublishedKey = std::tuple<std::string, std::string, std::string>;

std::map<PublishedKey, double> published_values() {
  std::map<PublishedKey, double> values;
  const toml::table file = toml::parse_file(ACDA_PUBLISHED_TOML);
  for (const toml::node& node : *file["values"].as_array()) {
    const toml::table& entry = *node.as_table();
    values[{*entry["table"].value<std::string>(), *entry["row"].value<std::string>(),
            *entry["column"].value<std::string>()}] = *entry["value"].value<double>();
  }
  return values;
}

bool python_has_matplotlib() {
  return std::system("/usr/bin/python3 -c 'import numpy, matplotlib' >/dev/null 2>&1") == 0;
}

TEST(ReproduceCommand, WritesEveryTableWithEveryRowBesideThePublishedValues) {
  AcdaSandbox sandbox;
  const AcdaResult result = sandbox.run("reproduce --realizations 2 --verdict-realizations 3 --out out");
  ASSERT_EQ(result.exit_status, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("reproduce: 2 realisations from seed 1"));
  const std::filesystem::path out = sandbox.work() / "out";
  for (const char* file : {"report.md",
                           "parameters.toml",
                           "table1.csv",
                           "table1.md",
                           "estimates.csv",
                           "table2.csv",
                           "table2.md",
                           "realizations.csv",
                           "steps.csv",
                           "table3.csv",
                           "intention_trajectory.csv",
                           "uq_compare.csv",
                           "uq_compare.md",
                           "loop.csv",
                           "backends.csv",
                           "long_link.csv",
                           "verdicts.csv",
                           "fusion_bound.csv",
                           "fusion_sweep.csv",
                           "fusion_grid.csv",
                           "gap_sweep.csv",
                           "gap_grid.csv",
                           "plot_figures.py"})
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;

  const auto paper = published_values();
  const CsvTable table1 = read_csv(read_text(out / "table1.csv"));
  ASSERT_EQ(table1.rows.size(), sim::estimation_rows().size());
  const std::map<std::string, std::string> mode_column = {
      {"gps", "gps"}, {"rssi", "rssi"}, {"fused", "fusion"}};
  int table1_paper_cells = 0;
  for (std::size_t r = 0; r < table1.rows.size(); ++r) {
    if (table1.cell(r, "estimator") != "mpcm-ukf paper")
      continue;
    EXPECT_EQ(table1.number(r, "paper_mean_error_m"),
              paper.at({"I", "ukf", mode_column.at(table1.cell(r, "mode"))}));
    ++table1_paper_cells;
  }
  EXPECT_EQ(table1_paper_cells, 3);

  const CsvTable table2 = read_csv(read_text(out / "table2.csv"));
  ASSERT_EQ(table2.rows.size(), 4u);  // oracle, learned-rssi, learned-fused, gps-alignment
  const std::map<std::string, std::string> arm_row = {
      {"learned-rssi", "rl_rssi"}, {"learned-fused", "rl_fusion"}, {"gps-alignment", "gps_alignment"}};
  for (std::size_t r = 0; r < table2.rows.size(); ++r) {
    const auto row = arm_row.find(table2.cell(r, "controller"));
    if (row == arm_row.end())
      continue;
    EXPECT_EQ(table2.number(r, "paper_rssi_dbm"), paper.at({"II", row->second, "mean_rssi"}));
    EXPECT_EQ(table2.number(r, "paper_angle_error_rad"), paper.at({"II", row->second, "angle_error"}));
  }

  const CsvTable table3 = read_csv(read_text(out / "table3.csv"));
  ASSERT_EQ(table3.rows.size(), 7u);
  const std::map<std::string, std::string> symbol_column = {{"mu_v", "mu_v"},
                                                            {"sigma_v^2", "sigma_v2"},
                                                            {"mu_2", "mu_2"},
                                                            {"sigma_2^2", "sigma_2_2"},
                                                            {"1/lambda_2", "lambda_2"}};
  int table3_paper_cells = 0;
  for (std::size_t r = 0; r < table3.rows.size(); ++r) {
    EXPECT_EQ(table3.rows[r].size(), table3.header.size()) << "row " << r << " of table3.csv";
    const auto column = symbol_column.find(table3.cell(r, "symbol"));
    if (column == symbol_column.end())
      continue;
    EXPECT_EQ(table3.number(r, "paper_estimated"), paper.at({"III", "estimated", column->second}));
    EXPECT_EQ(table3.number(r, "paper_real"), paper.at({"III", "real", column->second}));
    ++table3_paper_cells;
  }
  EXPECT_EQ(table3_paper_cells, 5);

  const CsvTable trajectory = read_csv(read_text(out / "intention_trajectory.csv"));
  EXPECT_EQ(trajectory.rows.size(), 2u * 600u);  // both UAVs, 10 min at 1 s
  const CsvTable uq = read_csv(read_text(out / "uq_compare.csv"));
  EXPECT_GT(uq.rows.size(), 4u * 20u);  // four mappings, every backend size
  EXPECT_EQ(read_csv(read_text(out / "loop.csv")).rows.size(), 3u + 2u * 2u);
  EXPECT_EQ(read_csv(read_text(out / "backends.csv")).rows.size(),
            8u);  // 2 learned x 4 (3 backends, the paper's tracker)
  EXPECT_EQ(read_csv(read_text(out / "long_link.csv")).rows.size(), 4u);  // Table II's controllers
  EXPECT_NE(read_text(out / "report.md").find("## Table II on a 1000-m link"), std::string::npos);
  const CsvTable verdicts = read_csv(read_text(out / "verdicts.csv"));
  ASSERT_EQ(verdicts.rows.size(), 5u + 2u * 2u + 1u + 3u);  // Table I's 5 claims, Table II's 8
  for (std::size_t r = 0; r < verdicts.rows.size(); ++r) {
    EXPECT_EQ(verdicts.cell(r, "realizations"), "3");
    EXPECT_THAT((std::vector<std::string>{"holds", "reversed", "not resolved"}),
                ::testing::Contains(verdicts.cell(r, "verdict")));
  }

  const std::string report = read_text(out / "report.md");
  for (const char* section :
       {"## Table I", "## Table II", "## Table III", "## Uncertainty backends",
        "## The loop of Fig. 3 closed", "## The orderings, judged on paired realisations",
        "## Table I: how much can one RSSI reading tell?", "## Table II: where a 16 dB gap can come from",
        "## Figures", "| 0.89 | 5.13 | 0.56 |", "papers/liu2020/FINDINGS.md"})
    EXPECT_THAT(report, HasSubstr(section));
  if (python_has_matplotlib()) {
    for (const char* figure : {"fig4_trajectories.png", "fig5_learned_parameters.png",
                               "fig6_headings_gps.png", "fig7_trajectories_control.png",
                               "fig8_headings_denied.png", "fig9_errors.png", "fig10_trajectories_10min.png",
                               "uq_error_vs_evaluations.png", "fusion_gain.png", "gap_sweep.png"}) {
      EXPECT_TRUE(std::filesystem::exists(out / "figures" / figure)) << figure;
      EXPECT_THAT(report, HasSubstr(std::string("(figures/") + figure + ")"));
    }
  } else {
    EXPECT_THAT(report, HasSubstr("python3-matplotlib"));
    GTEST_SKIP() << "no /usr/bin/python3 with numpy and matplotlib: the figures were not checked";
  }
}

TEST(ReproduceCommand, WithoutPlotsSaysHowToGetThem) {
  AcdaSandbox sandbox;
  write_text(sandbox.work() / "small.toml", "[estimation]\nparticle_count = 200\n");
  const AcdaResult result = sandbox.run(
      "reproduce --config small.toml --realizations 1 --verdict-realizations 1 --no-plots --out out");
  ASSERT_EQ(result.exit_status, 0) << result.err;
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "out/figures"));
  EXPECT_THAT(read_text(sandbox.work() / "out/report.md"), HasSubstr("figures not made (--no-plots)"));
}

TEST(StudyCommands, TablesAreTheSameBitForBitWhateverTheJobs) {
  AcdaSandbox sandbox;
  write_text(sandbox.work() / "small.toml", "[estimation]\nparticle_count = 300\n");
  for (const char* jobs : {"1", "2", "3"}) {
    const std::string suffix = std::string(" --realizations 3 --seed 5 --jobs ") + jobs + " --out j" + jobs;
    ASSERT_EQ(sandbox.run("estimate --config small.toml" + suffix).exit_status, 0);
    ASSERT_EQ(sandbox.run("control" + suffix).exit_status, 0);
  }
  for (const char* file : {"table2.csv", "realizations.csv", "steps.csv", "estimates.csv"})
    for (const char* jobs : {"2", "3"})
      EXPECT_EQ(read_text(sandbox.work() / "j1" / file),
                read_text(sandbox.work() / (std::string("j") + jobs) / file))
          << file << " with " << jobs << " jobs";
  const std::string serial = without_time_columns(read_text(sandbox.work() / "j1/table1.csv"));
  EXPECT_THAT(serial, HasSubstr("mpcm-ukf paper"));
  for (const char* jobs : {"2", "3"})
    EXPECT_EQ(serial,
              without_time_columns(read_text(sandbox.work() / (std::string("j") + jobs) / "table1.csv")));
  EXPECT_EQ(sandbox.run("control --jobs -1 --out bad").exit_status, 2);
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "bad"));
}

#ifdef ACDA_HAVE_MPI
// Two MPI ranks, each its block of seeds, gathered: the same tables as one process. OpenMPI's own
// allocations are still held at exit, which LeakSanitizer would report in a sanitized build: leak
// detection is off for these runs only (ASan's other checks stay on).
TEST(MpiRun, TablesOnTwoRanksEqualTheOneProcessRun) {
  AcdaSandbox sandbox;
  write_text(sandbox.work() / "small.toml", "[estimation]\nparticle_count = 300\n");
  const std::string mpirun =
      "ASAN_OPTIONS=detect_leaks=0 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun "
      "--oversubscribe -np 2";
  const std::string common = " --config small.toml --realizations 3 --seed 2 --jobs 1";
  for (const char* command : {"estimate", "control", "reproduce --no-plots --verdict-realizations 5"}) {
    const AcdaResult serial = sandbox.run(std::string(command) + common + " --out serial");
    ASSERT_EQ(serial.exit_status, 0) << serial.err;
    const AcdaResult ranks = sandbox.run_under(mpirun, std::string(command) + common + " --out ranks");
    ASSERT_EQ(ranks.exit_status, 0) << ranks.err;
  }
  for (const char* file : {"table2.csv", "realizations.csv", "steps.csv", "estimates.csv", "table3.csv",
                           "intention_trajectory.csv", "loop.csv", "backends.csv", "verdicts.csv"})
    EXPECT_EQ(read_text(sandbox.work() / "serial" / file), read_text(sandbox.work() / "ranks" / file))
        << file;
  EXPECT_EQ(without_time_columns(read_text(sandbox.work() / "serial/table1.csv")),
            without_time_columns(read_text(sandbox.work() / "ranks/table1.csv")));
}

// compare-solvers' repetitions over two ranks (3 repetitions: one rank runs one, the other two; the merge of
// the references and of the calls of every problem set and start).
TEST(MpiRun, SolverTablesOnTwoRanksEqualTheOneProcessRun) {
  AcdaSandbox sandbox;
  const std::string mpirun =
      "ASAN_OPTIONS=detect_leaks=0 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun "
      "--oversubscribe -np 2";
  const std::string command =
      "compare-solvers --repetitions 3 --samples 8 --look-ahead-steps 5 --backends mpcm --start-fractions "
      "0,0.5 "
      "--no-plots --jobs 1";
  const AcdaResult serial = sandbox.run(command + " --out serial");
  ASSERT_EQ(serial.exit_status, 0) << serial.err;
  const AcdaResult ranks = sandbox.run_under(mpirun, command + " --out ranks");
  ASSERT_EQ(ranks.exit_status, 0) << ranks.err;
  EXPECT_EQ(ranks.out.find("## Policy optimisers"), ranks.out.rfind("## Policy optimisers"))
      << "only rank 0 prints";
  const CsvTable optimizers = read_csv(read_text(sandbox.work() / "ranks/optimizers.csv"));
  ASSERT_FALSE(optimizers.rows.empty());
  for (std::size_t row = 0; row < optimizers.rows.size(); ++row)
    EXPECT_EQ(optimizers.cell(row, "calls"), "12")  // 3 problems x 2 sets (random, flight) x 2 starts
        << "every repetition's call counted once";
  for (const char* file :
       {"fitters.csv", "optimizers.csv", "optimizers_by_set.csv", "references.csv", "profiles.csv"})
    EXPECT_EQ(without_time_columns(read_text(sandbox.work() / "serial" / file)),
              without_time_columns(read_text(sandbox.work() / "ranks" / file)))
        << file;
}
#endif

}  // namespace
}  // namespace acda::test
