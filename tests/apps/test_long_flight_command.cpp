// `acda long-flight` end to end on a one-hour flight (3,600 steps; the 24-hour one is the README's long
// run): the summary's counts, and an independent check of the streamed per-step estimates: every number
// finite, every covariance positive definite by Sylvester's criterion (its leading minors > 0).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "acda_process.hpp"
#include "csv_table.hpp"

namespace acda::test {
namespace {

using ::testing::HasSubstr;

/// The leading minors of the symmetric 3x3 matrix [a b c; b d e; c e f], all > 0 iff it is positive definite.
bool positive_definite(double a, double b, double c, double d, double e, double f) {
  const double minor2 = a * d - b * b;
  const double det = a * (d * f - e * e) - b * (b * f - c * e) + c * (b * e - c * d);
  return a > 0.0 && minor2 > 0.0 && det > 0.0;
}

TEST(LongFlightCommand, OneHourFlightHasNoNanAndPositiveDefiniteCovariances) {
  AcdaSandbox sandbox;
  const AcdaResult result = sandbox.run(
      "long-flight --hours 1 --controllers learned-fused --estimators 'mpcm-ukf moment-matched,imm' "
      "--steps-csv --out out");
  ASSERT_EQ(result.exit_status, 0) << result.err;
  const auto summary = nlohmann::json::parse(read_text(sandbox.work() / "out/summary.json"));
  EXPECT_EQ(summary["steps"], 3600);
  EXPECT_EQ(summary["non_finite_steps"], 0);
  EXPECT_EQ(summary["not_positive_definite_steps"], 0);
  EXPECT_EQ(summary["healthy"], true);
  ASSERT_EQ(summary["controllers"].size(), 1u);
  EXPECT_EQ(summary["controllers"][0]["steps"], 3600);
  ASSERT_EQ(summary["estimators"].size(), 6u);  // two estimators in three modes
  for (const auto& estimator : summary["estimators"]) {
    EXPECT_EQ(estimator["steps"], 3600);
    EXPECT_GT(estimator["min_covariance_eigenvalue"].get<double>(), 0.0);
    for (const char* count : {"gated_measurements", "gate_recoveries", "screened_rssi"})
      EXPECT_GE(estimator.at(count).get<long>(), 0) << count;  // present, and a count
  }

  const CsvTable steps = read_csv(read_text(sandbox.work() / "out/estimator_steps.csv"));
  ASSERT_EQ(steps.rows.size(), 6u * 3600u);
  long not_finite = 0, not_positive_definite = 0;
  for (std::size_t r = 0; r < steps.rows.size(); ++r) {
    for (const char* column : {"x_m", "y_m", "heading_rad"})
      not_finite += std::isfinite(steps.number(r, column)) ? 0 : 1;
    not_positive_definite +=
        positive_definite(steps.number(r, "cov_xx"), steps.number(r, "cov_xy"), steps.number(r, "cov_xh"),
                          steps.number(r, "cov_yy"), steps.number(r, "cov_yh"), steps.number(r, "cov_hh"))
            ? 0
            : 1;
  }
  EXPECT_EQ(not_finite, 0);
  EXPECT_EQ(not_positive_definite, 0);
}

TEST(LongFlightCommand, BadOptionsExitTwoWithoutOutputNamingTheOption) {
  AcdaSandbox sandbox;
  const AcdaResult unknown = sandbox.run("long-flight --hours 0.01 --estimators kalman --out out");
  EXPECT_EQ(unknown.exit_status, 2);
  EXPECT_THAT(unknown.err, HasSubstr("--estimators"));
  const AcdaResult too_short = sandbox.run("long-flight --hours 0.0001 --out out");  // 0.36 s: no step
  EXPECT_EQ(too_short.exit_status, 2);
  EXPECT_THAT(too_short.err, HasSubstr("--hours"));
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "out"));
}

}  // namespace
}  // namespace acda::test
