// `acda simulate` end to end: the built binary, run in a temporary directory.
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "acda/control/antenna_controller.hpp"
#include "acda/model/angles.hpp"
#include "acda/sim/simulator.hpp"
#include "acda_process.hpp"
#include "csv_table.hpp"

namespace acda::test {
namespace {

using ::testing::HasSubstr;

const char* const kHeader =
    "time_s,"
    "uav1_x_m,uav1_y_m,uav1_heading_rad,uav1_speed_mps,uav1_curvature_per_m,"
    "uav2_x_m,uav2_y_m,uav2_heading_rad,uav2_speed_mps,uav2_curvature_per_m,"
    "uav1_antenna_heading_rad,uav2_antenna_heading_rad,uav1_optimal_heading_rad,uav2_optimal_heading_rad,"
    "uav1_gps_x_m,uav1_gps_y_m,uav2_gps_x_m,uav2_gps_y_m,"
    "uav1_rssi_measured_dbm,uav2_rssi_measured_dbm,rssi_true_dbm,"
    "uav1_control_rate_radps,uav2_control_rate_radps";

TEST(SimulateCommand, WritesTrajectoryAndSummaryAndOneLine) {
  AcdaSandbox sandbox;
  const AcdaResult result = sandbox.run("simulate --seed 5");
  ASSERT_EQ(result.exit_status, 0) << result.err;
  EXPECT_EQ(result.err, "");
  EXPECT_EQ(std::count(result.out.begin(), result.out.end(), '\n'), 1) << result.out;
  EXPECT_THAT(result.out, HasSubstr("seed 5, controller oracle, 45 steps"));

  const std::string trajectory = read_text(sandbox.work() / "out/simulate/trajectory.csv");
  EXPECT_EQ(trajectory.substr(0, trajectory.find('\n')), kHeader);
  const CsvTable table = read_csv(trajectory);
  ASSERT_EQ(table.rows.size(), 45u);  // T / delta = 45 s / 1 s
  for (const auto& row : table.rows)
    EXPECT_EQ(row.size(), table.header.size());
  EXPECT_EQ(table.number(44, "time_s"), 44.0);

  const auto summary = nlohmann::json::parse(read_text(sandbox.work() / "out/simulate/summary.json"));
  EXPECT_EQ(summary["seed"], 5);
  EXPECT_EQ(summary["controller"], "oracle");
  EXPECT_EQ(summary["step_count"], 45);
  EXPECT_TRUE(summary["config_file"].is_null());
  EXPECT_EQ(summary["parameters"]["duration_s"], 45.0);
  EXPECT_EQ(summary["parameters"]["uav2"]["antenna"]["environment_shift_rad"], -0.2);
  EXPECT_EQ(summary["parameters"]["uav1"]["initial_state"], nlohmann::json({0.0, 0.0, 0.0}));
  EXPECT_EQ(summary["gps_available_steps"]["uav1"], 45);

  // The summary's means are those of the trajectory's columns.
  for (const std::string uav : {"uav1", "uav2"}) {
    double rssi = 0.0, angle_error = 0.0;
    for (std::size_t k = 0; k < table.rows.size(); ++k) {
      rssi += table.number(k, uav + "_rssi_measured_dbm") / 45.0;
      angle_error += std::abs(model::wrap_angle(table.number(k, uav + "_antenna_heading_rad") -
                                                table.number(k, uav + "_optimal_heading_rad"))) /
                     45.0;
    }
    EXPECT_NEAR(summary["rssi_measured_mean_dbm"][uav].get<double>(), rssi, 1e-9) << uav;
    EXPECT_NEAR(summary["antenna_error_mean_abs_rad"][uav].get<double>(), angle_error, 1e-12) << uav;
  }
}

TEST(SimulateCommand, TrajectoryHoldsTheSimulatorsNumbersBitForBit) {
  AcdaSandbox sandbox;
  ASSERT_EQ(sandbox.run("simulate --seed 11 --out run").exit_status, 0);
  const CsvTable table = read_csv(read_text(sandbox.work() / "run/trajectory.csv"));

  const sim::Scenario scenario;
  control::OracleController uav1(scenario.uavs[0].antenna.environment_shift_rad);
  control::OracleController uav2(scenario.uavs[1].antenna.environment_shift_rad);
  const sim::Realization expected = sim::simulate(scenario, 11, {&uav1, &uav2});
  ASSERT_EQ(table.rows.size(), expected.steps.size());
  for (std::size_t k = 0; k < expected.steps.size(); ++k) {
    const sim::StepRecord& step = expected.steps[k];
    EXPECT_EQ(table.number(k, "time_s"), step.time_s);
    EXPECT_EQ(table.number(k, "uav1_x_m"), step.true_state[0][0]);
    EXPECT_EQ(table.number(k, "uav2_y_m"), step.true_state[1][1]);
    EXPECT_EQ(table.number(k, "uav2_heading_rad"), step.true_state[1][2]);
    EXPECT_EQ(table.number(k, "uav1_speed_mps"), step.maneuver[0].speed_mps);
    EXPECT_EQ(table.number(k, "uav2_curvature_per_m"), step.maneuver[1].curvature_per_m);
    EXPECT_EQ(table.number(k, "uav1_antenna_heading_rad"), step.antenna_heading_rad[0]);
    EXPECT_EQ(table.number(k, "uav2_optimal_heading_rad"), step.optimal_heading_rad[1]);
    EXPECT_EQ(table.number(k, "uav1_gps_y_m"), (*step.gps_m[0])[1]);
    EXPECT_EQ(table.number(k, "uav2_gps_x_m"), (*step.gps_m[1])[0]);
    EXPECT_EQ(table.number(k, "uav2_rssi_measured_dbm"), step.rssi_measured_dbm[1]);
    EXPECT_EQ(table.number(k, "rssi_true_dbm"), step.rssi_true_dbm);
    EXPECT_EQ(table.number(k, "uav1_control_rate_radps"), step.control_rate_radps[0]);
  }
}

TEST(SimulateCommand, SameSeedSameFilesDifferentSeedDifferentFiles) {
  AcdaSandbox sandbox;
  ASSERT_EQ(sandbox.run("simulate --seed 3 --out a").exit_status, 0);
  ASSERT_EQ(sandbox.run("simulate --seed 3 --out b").exit_status, 0);
  ASSERT_EQ(sandbox.run("simulate --seed 4 --out c").exit_status, 0);
  for (const std::string file : {"trajectory.csv", "summary.json"}) {
    EXPECT_EQ(read_text(sandbox.work() / "a" / file), read_text(sandbox.work() / "b" / file)) << file;
    EXPECT_NE(read_text(sandbox.work() / "a" / file), read_text(sandbox.work() / "c" / file)) << file;
  }
}

TEST(SimulateCommand, HoldControllerNeverTurnsTheMotor) {
  AcdaSandbox sandbox;
  const AcdaResult result = sandbox.run("simulate --controller hold");
  ASSERT_EQ(result.exit_status, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("controller hold"));
  const CsvTable table = read_csv(read_text(sandbox.work() / "out/simulate/trajectory.csv"));
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    EXPECT_EQ(table.number(k, "uav1_control_rate_radps"), 0.0);
    EXPECT_EQ(table.number(k, "uav2_control_rate_radps"), 0.0);
  }
}

TEST(SimulateCommand, GpsCellsAreEmptyInsideADeniedWindow) {
  AcdaSandbox sandbox;
  write_text(sandbox.work() / "denied.toml", "[uav1.gps]\ndenied_windows = [[10, 20]]\n");
  const AcdaResult result = sandbox.run("simulate --config denied.toml");
  ASSERT_EQ(result.exit_status, 0) << result.err;
  const CsvTable table = read_csv(read_text(sandbox.work() / "out/simulate/trajectory.csv"));
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    const bool denied = k >= 10 && k < 20;  // time k s, window [10 s, 20 s)
    EXPECT_EQ(table.cell(k, "uav1_gps_x_m").empty(), denied) << k;
    EXPECT_EQ(table.cell(k, "uav1_gps_y_m").empty(), denied) << k;
    EXPECT_FALSE(table.cell(k, "uav2_gps_x_m").empty()) << k;
  }
  const auto summary = nlohmann::json::parse(read_text(sandbox.work() / "out/simulate/summary.json"));
  EXPECT_EQ(summary["gps_available_steps"]["uav1"], 35);
  EXPECT_EQ(summary["config_file"], "denied.toml");
  EXPECT_EQ(summary["parameters"]["uav1"]["gps"]["denied_windows"], nlohmann::json::parse("[[10.0, 20.0]]"));
}

TEST(SimulateCommand, AnyRegisteredControllerFliesAndAnUnknownOneIsRefusedWithTheNames) {
  AcdaSandbox sandbox;
  const AcdaResult aligned = sandbox.run("simulate --controller gps-alignment");
  ASSERT_EQ(aligned.exit_status, 0) << aligned.err;
  EXPECT_THAT(aligned.out, HasSubstr("controller gps-alignment"));
  const AcdaResult unknown = sandbox.run("simulate --controller pursuit --out bad");
  EXPECT_EQ(unknown.exit_status, 2);
  EXPECT_THAT(unknown.err, HasSubstr("--controller = \"pursuit\": must be one of oracle, learned-rssi"));
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "bad"));
}

TEST(SimulateCommand, HelpExplainsEveryOption) {
  AcdaSandbox sandbox;
  const AcdaResult result = sandbox.run("simulate --help");
  EXPECT_EQ(result.exit_status, 0);
  for (const char* text :
       {"--config", "FILE", "--seed", "--controller", "oracle", "hold", "--out", "out/simulate"})
    EXPECT_THAT(result.out, HasSubstr(text));
}

}  // namespace
}  // namespace acda::test
