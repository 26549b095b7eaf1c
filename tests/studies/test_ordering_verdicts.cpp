// The orderings of Tables I and II on constructed results: each claim on the right rows and arms, pointing
// the right way.
#include "acda/studies/ordering_verdicts.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace acda::studies {
namespace {

using estimation::MeasurementMode;

const OrderingVerdict& claim(const std::vector<OrderingVerdict>& verdicts, const std::string& text) {
  for (const OrderingVerdict& v : verdicts)
    if (v.claim == text)
      return v;
  ADD_FAILURE() << "no claim " << text;
  return verdicts.front();
}

/// A Table I result of four realisations where every estimator's error is `base` + a per-seed offset.
sim::EstimationStudyResult table1_with(double fused, double gps, double raw, double rssi, double pf) {
  sim::EstimationStudyResult t;
  t.seeds = {1, 2, 3, 4};
  const std::vector<double> offset = {0.0, 0.1, -0.05, 0.2};
  const auto add = [&](const std::string& estimator, MeasurementMode mode, double base) {
    sim::EstimationRow row;
    row.key = {estimator, mode};
    t.rows.push_back(row);
    std::vector<double> errors;
    for (double o : offset)
      errors.push_back(base + o);
    t.errors_m.push_back(errors);
  };
  add("mpcm-ukf moment-matched", MeasurementMode::kGps, gps);
  add("mpcm-ukf moment-matched", MeasurementMode::kRssi, rssi);
  add("mpcm-ukf moment-matched", MeasurementMode::kFused, fused);
  add("particle filter", MeasurementMode::kGps, pf);
  add("particle filter", MeasurementMode::kFused, pf);
  add("raw gps", MeasurementMode::kGps, raw);
  return t;
}

TEST(OrderingVerdicts, TableOnesOrderingHoldsWhereTheRowsAreInThePapersOrder) {
  const std::vector<OrderingVerdict> v = table1_verdicts(table1_with(0.5, 0.9, 1.2, 5.0, 0.4));
  ASSERT_EQ(v.size(), 5u);
  for (const OrderingVerdict& o : v) {
    EXPECT_EQ(o.table, "I");
    EXPECT_EQ(o.verdict.verdict, sim::Verdict::kHolds) << o.claim;
  }
  EXPECT_NEAR(claim(v, "fused < GPS only (moment-matched MPCM-UKF)").verdict.mean_difference, -0.4, 1e-12);
}

TEST(OrderingVerdicts, TableOnesOrderingIsReversedWhereFusionLoses) {
  const std::vector<OrderingVerdict> v = table1_verdicts(table1_with(1.0, 0.9, 1.2, 5.0, 0.4));
  EXPECT_EQ(claim(v, "fused < GPS only (moment-matched MPCM-UKF)").verdict.verdict, sim::Verdict::kReversed);
  EXPECT_EQ(claim(v, "GPS only < raw GPS (moment-matched MPCM-UKF)").verdict.verdict, sim::Verdict::kHolds);
}

TEST(OrderingVerdicts, TableOneWithoutItsRowsIsRefused) {
  sim::EstimationStudyResult t = table1_with(0.5, 0.9, 1.2, 5.0, 0.4);
  t.rows.pop_back();  // raw gps
  t.errors_m.pop_back();
  EXPECT_THROW(table1_verdicts(t), std::out_of_range);
}

sim::RealizationMetrics metrics(double rssi_dbm, double angle_error_rad) {
  sim::RealizationMetrics m;
  m.rssi_true_mean_dbm = rssi_dbm;
  m.antenna_error_mean_abs_rad = {angle_error_rad, angle_error_rad};
  return m;
}

TEST(OrderingVerdicts, TableTwosClaimsCompareEachLearnedArmWithGpsAlignmentAndTheOracleWithAll) {
  sim::ExperimentResult t;
  t.arms = {"oracle", "learned-rssi", "learned-fused", "gps-alignment"};
  t.seeds = {1, 2, 3};
  // RSSI per seed: oracle -40, learned-fused -41, gps-alignment -43, learned-rssi -43 -+ 1 (a tie with
  // GPS alignment); angle errors 0, 0.1, 0.2 (learned-rssi), 0.3 (gps-alignment), each + 0.01 r.
  t.metrics.resize(4);
  for (int r = 0; r < 3; ++r) {
    const double jitter = 0.01 * r;
    t.metrics[0].push_back(metrics(-40.0 + jitter, 0.0));
    t.metrics[1].push_back(metrics(-43.0 + (r == 0 ? -1.0 : r == 1 ? 1.0 : 0.0), 0.2 + jitter));
    t.metrics[2].push_back(metrics(-41.0 + jitter, 0.1 + jitter));
    t.metrics[3].push_back(metrics(-43.0 + jitter, 0.3 + jitter));
  }
  const std::vector<OrderingVerdict> v = table2_verdicts(t);
  ASSERT_EQ(v.size(), 2u * 2u + 1u + 3u);
  EXPECT_EQ(claim(v, "learned-fused > gps-alignment").verdict.verdict, sim::Verdict::kHolds);
  EXPECT_EQ(claim(v, "learned-fused > gps-alignment").metric, "mean RSSI (dBm)");
  EXPECT_EQ(claim(v, "learned-fused < gps-alignment").verdict.verdict, sim::Verdict::kHolds);
  EXPECT_EQ(claim(v, "learned-fused < gps-alignment").metric, "angle error (rad)");
  EXPECT_EQ(claim(v, "learned-rssi > gps-alignment").verdict.verdict, sim::Verdict::kNotResolved);
  EXPECT_EQ(claim(v, "learned-rssi < gps-alignment").verdict.verdict, sim::Verdict::kHolds);
  EXPECT_EQ(claim(v, "learned-fused > learned-rssi").verdict.verdict, sim::Verdict::kNotResolved);
  for (const char* other : {"learned-rssi", "learned-fused", "gps-alignment"})
    EXPECT_NE(claim(v, std::string("oracle > ") + other).verdict.verdict, sim::Verdict::kReversed) << other;
  EXPECT_EQ(claim(v, "oracle > gps-alignment").verdict.verdict, sim::Verdict::kHolds);
}

TEST(OrderingVerdicts, ALearnedArmWithoutGpsAlignmentIsRefused) {
  sim::ExperimentResult t;
  t.arms = {"learned-fused"};
  t.seeds = {1};
  t.metrics = {{metrics(-40.0, 0.1)}};
  EXPECT_THROW(table2_verdicts(t), std::out_of_range);
}

}  // namespace
}  // namespace acda::studies
