// `acda control` and `acda compare-solvers` end to end: the built binary writes its files, the same
// whatever --jobs.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "acda_process.hpp"
#include "csv_table.hpp"

namespace acda::test {
namespace {

TEST(ControlCommand, TwoRealisationsWriteTableTwoAndTheTraces) {
  AcdaSandbox sandbox;
  const AcdaResult result = sandbox.run("control --realizations 2 --seed 3 --out out");
  ASSERT_EQ(result.exit_status, 0) << result.err;
  EXPECT_TRUE(result.err.empty()) << result.err;  // no progress line: stderr is not a terminal
  const std::string table = read_text(sandbox.work() / "out/table2.csv");
  for (const char* arm : {"oracle,2,", "learned-rssi,2,", "learned-fused,2,", "gps-alignment,2,"})
    EXPECT_NE(table.find(arm), std::string::npos) << arm;
  EXPECT_NE(read_text(sandbox.work() / "out/table2.md").find("| learned-fused |"), std::string::npos);
  EXPECT_NE(read_text(sandbox.work() / "out/realizations.csv").find("gps-alignment,4,"), std::string::npos);
  const std::string steps = read_text(sandbox.work() / "out/steps.csv");
  EXPECT_NE(steps.find("learned_environment_shift_rad"), std::string::npos);
  EXPECT_NE(steps.find("learned-rssi,uav2,44,"), std::string::npos);
}

// --traces N: steps.csv's rows for the first N seeds, each led by its seed; the first seed's are steps.csv's.
TEST(ControlCommand, TracesHoldEveryStepOfTheFirstSeedsAndTheFirstIsStepsCsv) {
  AcdaSandbox sandbox;
  const AcdaResult result = sandbox.run("control --realizations 3 --seed 5 --traces 2 --out out");
  ASSERT_EQ(result.exit_status, 0) << result.err;
  const CsvTable steps = read_csv(read_text(sandbox.work() / "out/steps.csv"));
  const CsvTable traces = read_csv(read_text(sandbox.work() / "out/traces.csv"));
  ASSERT_EQ(traces.header.size(), steps.header.size() + 1);
  EXPECT_EQ(traces.header[0], "seed");
  ASSERT_EQ(traces.rows.size(), 2 * steps.rows.size());  // 4 controllers x 2 UAVs x 45 steps per seed
  for (std::size_t row = 0; row < traces.rows.size(); ++row) {
    const bool first = row < steps.rows.size();
    EXPECT_EQ(traces.cell(row, "seed"), first ? "5" : "6") << row;
    if (first)
      EXPECT_EQ(std::vector<std::string>(traces.rows[row].begin() + 1, traces.rows[row].end()),
                steps.rows[row])
          << row;
  }
  const AcdaResult too_many = sandbox.run("control --realizations 3 --traces 4 --out more");
  EXPECT_EQ(too_many.exit_status, 2);
  EXPECT_NE(too_many.err.find("--traces"), std::string::npos) << too_many.err;
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "more"));
}

TEST(ControlCommand, BadRealisationCountExitsTwoWithoutOutput) {
  AcdaSandbox sandbox;
  const AcdaResult result = sandbox.run("control --realizations 0 --out out");
  EXPECT_EQ(result.exit_status, 2);
  EXPECT_NE(result.err.find("--realizations"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "out"));
}

// The ablation: with the true environment parameters given, every learned step's model is the truth.
TEST(ControlCommand, TrueEnvironmentParametersAreTheLearnedControllersModelOnEveryStep) {
  AcdaSandbox sandbox;
  write_text(sandbox.work() / "given.toml", "[control]\nenvironment_parameters = \"true\"\n");
  const AcdaResult result = sandbox.run("control --config given.toml --realizations 1 --out out");
  ASSERT_EQ(result.exit_status, 0) << result.err;
  const CsvTable steps = read_csv(read_text(sandbox.work() / "out/steps.csv"));
  int compared = 0;
  for (std::size_t row = 0; row < steps.rows.size(); ++row) {
    if (steps.cell(row, "controller").rfind("learned-", 0) != 0 ||
        steps.cell(row, "learned_environment_shift_rad").empty())
      continue;
    ++compared;
    for (const char* parameter : {"gain_max_dbi", "gain_min_dbi", "environment_shift_rad"})
      EXPECT_EQ(steps.number(row, std::string("learned_") + parameter),
                steps.number(row, std::string("true_") + parameter))
          << parameter << " row " << row;
  }
  EXPECT_EQ(compared, 2 * 2 * 45);  // 2 controllers x 2 UAVs x 45 steps
  EXPECT_NE(read_text(sandbox.work() / "out/table2.md").find("the true environment parameters given"),
            std::string::npos);
}

TEST(ControlCommand, UnknownFitterInTheConfigIsNamed) {
  AcdaSandbox sandbox;
  write_text(sandbox.work() / "bad.toml", "[control]\nfitter = \"simplex\"\n");
  const AcdaResult result = sandbox.run("control --config bad.toml --realizations 1 --out out");
  EXPECT_EQ(result.exit_status, 2);
  EXPECT_NE(result.err.find("control.fitter"), std::string::npos) << result.err;
}

TEST(CompareSolversCommand, WritesFittersOptimizersProfilesFiguresAndMarkdown) {
  AcdaSandbox sandbox;
  const AcdaResult result = sandbox.run(
      "compare-solvers --repetitions 2 --samples 8 --look-ahead-steps 1,5 --backends mpcm --start-fractions "
      "0,0.5 --quiet --out out");
  ASSERT_EQ(result.exit_status, 0) << result.err;
  EXPECT_EQ(result.err, "");
  const std::string fitters = read_text(sandbox.work() / "out/fitters.csv");
  EXPECT_NE(fitters.find("newton,noise 0 dB,"), std::string::npos);
  EXPECT_NE(fitters.find("ceres-huber,noise 2 dB + 10% outliers,"), std::string::npos);
  EXPECT_NE(fitters.find("ceres,noise 2 dB; steady at the line of sight,"), std::string::npos);
  EXPECT_NE(fitters.find(",runs,solved,ambiguous,median_reciprocal_condition\n"), std::string::npos);
  const std::string optimizers = read_text(sandbox.work() / "out/optimizers.csv");
  for (const char* name : {"LN_BOBYQA,", "GN_DIRECT_L,", "LD_MMA,", "golden_section,", "dense_grid,"})
    EXPECT_NE(optimizers.find(name), std::string::npos) << name;
  EXPECT_NE(optimizers.find(",failures,wrong_answers\n"), std::string::npos);
  // 4 problem sets (2 sources x 2 look-aheads x 1 backend) x 2 problems x 2 starts = 16 calls each.
  EXPECT_NE(optimizers.find("\ngolden_section,16,"), std::string::npos) << optimizers;
  const std::string by_set = read_text(sandbox.work() / "out/optimizers_by_set.csv");
  EXPECT_NE(by_set.find("\nstudy flight; N = 1; mpcm,LN_BOBYQA,4,"), std::string::npos) << by_set;
  const std::string references = read_text(sandbox.work() / "out/references.csv");
  EXPECT_EQ(std::count(references.begin(), references.end(), '\n'), 1 + 4 * 2) << references;
  const std::string profiles = read_text(sandbox.work() / "out/profiles.csv");
  EXPECT_EQ(profiles.rfind("solvers,profile,solver,x,fraction\n", 0), 0u);
  for (const char* row : {"\noptimizers,performance,golden_section,1,", "\noptimizers,data,golden_section,",
                          "\nfitters,performance,ceres,1,", "\nfitters,data,ceres,"})
    EXPECT_NE(profiles.find(row), std::string::npos) << row;
  const std::string md = read_text(sandbox.work() / "out/compare_solvers.md");
  EXPECT_NE(md.find("## Policy optimisers"), std::string::npos);
  EXPECT_NE(md.find("references verified"), std::string::npos);
  // With a Python that has matplotlib the report links the figures it drew, and they exist.
  for (const char* figure : {"solver_profiles.png", "solver_accuracy_cost.png"})
    if (md.find(std::string("](figures/") + figure + ")") != std::string::npos) {
      EXPECT_TRUE(std::filesystem::exists(sandbox.work() / "out/figures" / figure)) << figure;
    }
  const AcdaResult bad = sandbox.run("compare-solvers --value-tolerance 0 --out bad");
  EXPECT_EQ(bad.exit_status, 2);
  EXPECT_NE(bad.err.find("--value-tolerance"), std::string::npos) << bad.err;
  const AcdaResult bad_backend = sandbox.run("compare-solvers --backends mpcm,nope --out bad");
  EXPECT_EQ(bad_backend.exit_status, 2);
  EXPECT_NE(bad_backend.err.find("--backends"), std::string::npos) << bad_backend.err;
}

TEST(CompareSolversCommand, TablesAreTheSameWhateverTheJobs) {
  AcdaSandbox sandbox;
  for (const char* jobs : {"1", "2"}) {
    const AcdaResult result =
        sandbox.run(std::string("compare-solvers --repetitions 3 --samples 8 --look-ahead-steps 5 --no-plots "
                                "--jobs ") +
                    jobs + " --out j" + jobs);
    ASSERT_EQ(result.exit_status, 0) << result.err;
  }
  for (const char* file :
       {"fitters.csv", "optimizers.csv", "optimizers_by_set.csv", "references.csv", "profiles.csv"})
    EXPECT_EQ(without_time_columns(read_text(sandbox.work() / "j1" / file)),
              without_time_columns(read_text(sandbox.work() / "j2" / file)))
        << file;
  const AcdaResult bad = sandbox.run("compare-solvers --jobs -1 --out bad");
  EXPECT_EQ(bad.exit_status, 2);
  EXPECT_NE(bad.err.find("--jobs"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "bad"));
}

}  // namespace
}  // namespace acda::test
