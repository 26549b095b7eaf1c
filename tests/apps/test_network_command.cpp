// `acda network` end to end: its files and their sizes, the same files whatever --jobs, the study's result
// as the MPI ranks send it read back bit for bit and merged as one run on all the seeds, the estimated pdfs
// written and assumed by the filters alone, bad input named.
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "acda/studies/network_study.hpp"
#include "acda_process.hpp"
#include "csv_table.hpp"
#include "network_output.hpp"

namespace acda::test {
namespace {

using ::testing::HasSubstr;

TEST(NetworkCommand, WritesItsFilesTheSameWhateverTheJobs) {
  AcdaSandbox sandbox;
  const std::string command = "network --uavs 3 --antennas 2 --realizations 3 --no-figures --quiet";
  const AcdaResult one = sandbox.run(command + " --jobs 1 --out one");
  ASSERT_EQ(one.exit_status, 0) << one.err;
  const AcdaResult two = sandbox.run(command + " --jobs 2 --out two");
  ASSERT_EQ(two.exit_status, 0) << two.err;
  for (const char* file : {"network_summary.csv", "network_realizations.csv", "network_pairs.csv",
                           "network_verdicts.csv", "network.md", "network_links.csv"})
    EXPECT_EQ(read_text(sandbox.work() / "one" / file), read_text(sandbox.work() / "two" / file)) << file;
  const CsvTable summary = read_csv(read_text(sandbox.work() / "one/network_summary.csv"));
  EXPECT_EQ(summary.rows.size(), 4u);  // learned, tracking, gps-alignment, oracle
  const CsvTable links = read_csv(read_text(sandbox.work() / "one/network_links.csv"));
  EXPECT_EQ(links.rows.size(), 4u * 45u * 3u);  // predictors x steps x pairs
  const CsvTable pairs = read_csv(read_text(sandbox.work() / "one/network_pairs.csv"));
  EXPECT_EQ(pairs.rows.size(), 4u * 3u);
  const CsvTable verdicts = read_csv(read_text(sandbox.work() / "one/network_verdicts.csv"));
  EXPECT_EQ(verdicts.rows.size(), 6u * 3u);  // six pairs of predictors, three metrics
}

TEST(NetworkCommand, EstimatedPdfsAreWrittenAndOnlyTheFiltersAssumeThem) {
  AcdaSandbox sandbox;
  const std::string command = "network --uavs 2 --antennas 1 --realizations 2 --no-figures --quiet";
  const AcdaResult plain = sandbox.run(command + " --out plain");
  ASSERT_EQ(plain.exit_status, 0) << plain.err;
  const AcdaResult estimated = sandbox.run(command + " --estimated-pdfs 2 --out estimated");
  ASSERT_EQ(estimated.exit_status, 0) << estimated.err;
  const CsvTable pdfs = read_csv(read_text(sandbox.work() / "estimated/network_estimated_pdfs.csv"));
  ASSERT_EQ(pdfs.rows.size(), 11u);  // Table III's seven horizontal rows, the four vertical
  EXPECT_EQ(pdfs.rows.front()[pdfs.column("quantity")], "speed mean");
  EXPECT_EQ(pdfs.rows.back()[pdfs.column("quantity")], "altitude noise variance");
  EXPECT_THAT(read_text(sandbox.work() / "estimated/network.md"), HasSubstr("not the true ones"));
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "plain/network_estimated_pdfs.csv"));
  const CsvTable before = read_csv(read_text(sandbox.work() / "plain/network_summary.csv"));
  const CsvTable after = read_csv(read_text(sandbox.work() / "estimated/network_summary.csv"));
  ASSERT_EQ(before.rows.size(), after.rows.size());
  for (std::size_t p = 0; p < before.rows.size(); ++p) {
    const std::string& name = before.rows[p][before.column("predictor")];
    const bool filters = name == "learned" || name == "tracking";
    EXPECT_EQ(before.rows[p] == after.rows[p], !filters) << name;
  }
}

TEST(NetworkCommand, BadInputIsNamed) {
  AcdaSandbox sandbox;
  const AcdaResult uavs = sandbox.run("network --uavs 1 --out out");
  EXPECT_NE(uavs.exit_status, 0);
  EXPECT_THAT(uavs.err, HasSubstr("--uavs"));
  write_text(sandbox.work() / "bad.toml", "[network]\nantennas_per_uav = 9\n");
  const AcdaResult config = sandbox.run("network --config bad.toml --out out");
  EXPECT_NE(config.exit_status, 0);
  EXPECT_THAT(config.err, HasSubstr("network.antennas_per_uav"));
  const AcdaResult predictor = sandbox.run("network --predictors oracle,nothing --out out");
  EXPECT_NE(predictor.exit_status, 0);
  EXPECT_THAT(predictor.err, HasSubstr("nothing"));
  const AcdaResult flights = sandbox.run("network --estimated-pdfs -1 --out out");
  EXPECT_NE(flights.exit_status, 0);
  EXPECT_THAT(flights.err, HasSubstr("--estimated-pdfs"));
}

TEST(NetworkCommand, TheRanksResultsReadBackAndMergeAsOneRun) {
  sim::NetworkScenario scenario;
  scenario.uav_count = 3;
  studies::NetworkStudySpec spec;
  spec.realizations = 4;
  const studies::NetworkStudyResult whole = studies::run_network_study(scenario, spec);
  spec.realizations = 2;
  const studies::NetworkStudyResult first = studies::run_network_study(scenario, spec);
  spec.first_seed = 3;
  const studies::NetworkStudyResult second = studies::run_network_study(scenario, spec);
  const std::string text = app::network_result_text(second);
  EXPECT_EQ(app::network_result_text(app::network_result_from_text(text)), text);
  const studies::NetworkStudyResult merged =
      app::merge_network_results({first, app::network_result_from_text(text)});
  EXPECT_EQ(app::network_result_text(merged), app::network_result_text(whole));
  EXPECT_EQ(merged.first_realizations[0].rssi_true_dbm, whole.first_realizations[0].rssi_true_dbm);
}

#ifdef ACDA_HAVE_MPI
// Two MPI ranks, each its block of seeds, gathered: the same files as one process (leak detection off for
// OpenMPI's own allocations, as in test_reproduce_command.cpp).
TEST(MpiRun, NetworkFilesOnTwoRanksEqualTheOneProcessRun) {
  AcdaSandbox sandbox;
  const std::string mpirun =
      "ASAN_OPTIONS=detect_leaks=0 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun "
      "--oversubscribe -np 2";
  const std::string command =
      "network --uavs 3 --antennas 2 --realizations 3 --seed 4 --jobs 1 --estimated-pdfs 2 --no-figures";
  const AcdaResult serial = sandbox.run(command + " --out serial");
  ASSERT_EQ(serial.exit_status, 0) << serial.err;
  const AcdaResult ranks = sandbox.run_under(mpirun, command + " --out ranks");
  ASSERT_EQ(ranks.exit_status, 0) << ranks.err;
  for (const char* file :
       {"network_summary.csv", "network_realizations.csv", "network_pairs.csv", "network_verdicts.csv",
        "network.md", "network_links.csv", "network_estimated_pdfs.csv"})
    EXPECT_EQ(read_text(sandbox.work() / "serial" / file), read_text(sandbox.work() / "ranks" / file))
        << file;
}
#endif

}  // namespace
}  // namespace acda::test
