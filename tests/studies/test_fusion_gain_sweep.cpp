// The fusion-gain sweep: each parameter set where it belongs, every point and grid cell in the spec's order,
// the bound's ratio never above 1 (the RSSI only adds information), and bad values refused by name.
#include "acda/studies/fusion_gain_sweep.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "acda/error.hpp"

namespace acda::studies {
namespace {

FusionGainSweepSpec small_spec() {
  FusionGainSweepSpec spec;
  spec.bound.estimation.realizations = 2;
  spec.bound.estimation.remote_estimators = {"mpcm-ukf moment-matched"};
  spec.rssi_noise_db = {0.2, 2.0};
  spec.separation_m = {10.0, 400.0};
  spec.gps_noise_m = {1.0, 8.0};
  return spec;
}

TEST(FusionGainSweep, EachParameterIsSetWhereItBelongs) {
  const sim::Scenario base;
  EXPECT_EQ(with_swept(base, SweptParameter::kRssiNoise, 0.3).rssi_noise_std_db, 0.3);
  const sim::Scenario gps = with_swept(base, SweptParameter::kGpsNoise, 4.0);
  EXPECT_EQ(gps.uavs[0].gps.noise_std_m, 4.0);
  EXPECT_EQ(gps.uavs[1].gps.noise_std_m, 4.0);
  const sim::Scenario far = with_swept(base, SweptParameter::kSeparation, 250.0);
  EXPECT_NEAR((far.uavs[1].initial_state.head<2>() - far.uavs[0].initial_state.head<2>()).norm(), 250.0,
              1e-9);
  EXPECT_STREQ(to_string(SweptParameter::kSeparation), "separation_m");
}

TEST(FusionGainSweep, EveryPointAndCellInTheSpecsOrder) {
  const FusionGainSweepSpec spec = small_spec();
  int calls = 0, last_total = 0;
  const FusionGainSweep sweep = run_fusion_gain_sweep(spec, [&](int done, int total) {
    EXPECT_EQ(done, ++calls);
    last_total = total;
  });
  EXPECT_EQ(calls, 6 + 4);
  EXPECT_EQ(last_total, 10);
  ASSERT_EQ(sweep.points.size(), 6u);
  const SweptParameter order[] = {SweptParameter::kRssiNoise,  SweptParameter::kRssiNoise,
                                  SweptParameter::kSeparation, SweptParameter::kSeparation,
                                  SweptParameter::kGpsNoise,   SweptParameter::kGpsNoise};
  const double values[] = {0.2, 2.0, 10.0, 400.0, 1.0, 8.0};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(sweep.points[i].parameter, order[i]);
    EXPECT_EQ(sweep.points[i].value, values[i]);
    ASSERT_EQ(sweep.points[i].result.measured.size(), 1u);
    EXPECT_LE(sweep.points[i].result.bound_ratio, 1.0 + 1e-12);
  }
  // A larger GPS noise raises both the bound and the measured error.
  EXPECT_GT(sweep.points[5].result.bound_gps_only.mean, 4.0 * sweep.points[4].result.bound_gps_only.mean);
  EXPECT_GT(sweep.points[5].result.measured[0].gps_only.mean,
            4.0 * sweep.points[4].result.measured[0].gps_only.mean);
  ASSERT_EQ(sweep.grid.size(), 2u);
  for (const auto& row : sweep.grid) {
    ASSERT_EQ(row.size(), 2u);
    for (const sim::PositionBoundResult& cell : row) {
      EXPECT_TRUE(cell.measured.empty());
      EXPECT_LE(cell.bound_ratio, 1.0 + 1e-12);
    }
  }
  // Less noise or a shorter link: more information.
  EXPECT_LT(sweep.grid[0][0].bound_ratio, sweep.grid[1][0].bound_ratio);
  EXPECT_LT(sweep.grid[0][0].bound_ratio, sweep.grid[0][1].bound_ratio);
}

TEST(FusionGainSweep, BadValuesAreRefusedByName) {
  FusionGainSweepSpec spec = small_spec();
  spec.separation_m = {10.0, 0.0};
  try {
    run_fusion_gain_sweep(spec);
    ADD_FAILURE() << "accepted";
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "fusion_sweep.separation_m[1]");
  }
  spec = small_spec();
  spec.rssi_noise_db = {std::nan("")};
  EXPECT_THROW(run_fusion_gain_sweep(spec), InvalidArgument);
}

}  // namespace
}  // namespace acda::studies
