// The alignment-gap sweep: the model's gap in closed form, each parameter set on both antennas, every point
// in the spec's order (a setting met twice run once, with the same numbers), and bad values refused by name.
#include "acda/studies/alignment_gap_sweep.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "../support/rejected_field.hpp"
#include "acda/error.hpp"

namespace acda::studies {
namespace {

TEST(AlignmentGapSweep, TheModelsGapIsWhatEachAntennaLosesAtItsShift) {
  sim::Scenario scenario;
  double expected = 0.0;
  for (const sim::UavConfig& uav : scenario.uavs) {
    const model::AntennaPattern& p = uav.antenna.pattern;
    expected += (p.gain_max_dbi - p.gain_min_dbi) * (1.0 - p.array_factor(uav.antenna.environment_shift_rad));
  }
  EXPECT_NEAR(model_gap_db(scenario), expected, 1e-12);
  EXPECT_GT(model_gap_db(scenario), 0.0);
  EXPECT_EQ(model_gap_db(with_gap_parameter(scenario, GapParameter::kEnvironmentShiftScale, 1e-12)), 0.0);
  // A narrower beam (more elements) loses more at the same shift.
  EXPECT_GT(model_gap_db(with_gap_parameter(scenario, GapParameter::kElementCount, 16)),
            model_gap_db(scenario));
}

TEST(AlignmentGapSweep, EachParameterIsSetOnBothAntennas) {
  const sim::Scenario base;
  const sim::Scenario scaled = with_gap_parameter(base, GapParameter::kEnvironmentShiftScale, 2.0);
  const sim::Scenario counted = with_gap_parameter(base, GapParameter::kElementCount, 16);
  const sim::Scenario spaced = with_gap_parameter(base, GapParameter::kElementSpacing, 0.3);
  const sim::Scenario deep = with_gap_parameter(base, GapParameter::kGainMin, -25.0);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(scaled.uavs[i].antenna.environment_shift_rad, 2.0 * base.uavs[i].antenna.environment_shift_rad);
    EXPECT_EQ(counted.uavs[i].antenna.pattern.element_count, 16);
    EXPECT_EQ(spaced.uavs[i].antenna.pattern.element_spacing_wavelengths, 0.3);
    EXPECT_EQ(deep.uavs[i].antenna.pattern.gain_min_dbi, -25.0);
  }
  EXPECT_STREQ(to_string(GapParameter::kElementSpacing), "element_spacing_wavelengths");
}

AlignmentGapSpec small_spec() {
  AlignmentGapSpec spec;
  spec.scenario.duration_s = 20.0;  // the learning phase (15 s) and 5 control steps
  spec.realizations = 2;
  spec.control.particle_filter_particles = 100;
  spec.environment_shift_scale = {1.0, 2.0};
  spec.element_count = {8};
  spec.element_spacing = {0.2};
  spec.gain_min_dbi = {-10.0};
  spec.grid_element_count = {4, 8};
  spec.grid_element_spacing = {0.1};
  return spec;
}

TEST(AlignmentGapSweep, EveryPointInTheSpecsOrderAndASettingMetTwiceGivesTheSameNumbers) {
  const AlignmentGapSpec spec = small_spec();
  const AlignmentGapSweep sweep = run_alignment_gap_sweep(spec);
  ASSERT_EQ(sweep.points.size(), 5u);
  EXPECT_EQ(sweep.points[0].parameter, GapParameter::kEnvironmentShiftScale);
  EXPECT_EQ(sweep.points[1].value, 2.0);
  EXPECT_EQ(sweep.points[2].parameter, GapParameter::kElementCount);
  EXPECT_EQ(sweep.points[3].parameter, GapParameter::kElementSpacing);
  EXPECT_EQ(sweep.points[4].parameter, GapParameter::kGainMin);
  // The scenario's own count and G_min are the first point's setting.
  for (std::size_t i : {2u, 4u}) {
    EXPECT_EQ(sweep.points[i].measured_gap_db.mean, sweep.points[0].measured_gap_db.mean);
    EXPECT_EQ(sweep.points[i].gps_angle_error_rad.mean, sweep.points[0].gps_angle_error_rad.mean);
  }
  // GPS alignment's angle error follows |theta_env|: doubling both shifts (0.3 and 0.2 rad) adds their mean,
  // 0.25 rad, to it (the short flight's first steps of slewing aside).
  EXPECT_NEAR(sweep.points[1].gps_angle_error_rad.mean - sweep.points[0].gps_angle_error_rad.mean, 0.25,
              0.05);
  ASSERT_EQ(sweep.grid.size(), 2u);
  EXPECT_EQ(sweep.grid[1].element_count, 8.0);
  EXPECT_NEAR(sweep.grid[1].model_gap_db, model_gap_db(sim::Scenario{}), 1e-12);
}

TEST(AlignmentGapSweep, BadValuesAreRefusedByName) {
  const auto field_of = [](const AlignmentGapSpec& spec) {
    return testing_support::rejected_field([&] { spec.validate(); });
  };
  AlignmentGapSpec spec = small_spec();
  EXPECT_EQ(field_of(spec), "");
  spec.element_count = {8, 2.5};
  EXPECT_EQ(field_of(spec), "gap_sweep.element_count[1]");
  spec = small_spec();
  spec.element_spacing = {0.0};
  EXPECT_EQ(field_of(spec), "gap_sweep.element_spacing[0]");
  spec = small_spec();
  spec.gain_min_dbi = {20.0};
  EXPECT_EQ(field_of(spec), "gap_sweep.gain_min_dbi");
  spec = small_spec();
  spec.environment_shift_scale = {std::nan("")};
  EXPECT_EQ(field_of(spec), "gap_sweep.environment_shift_scale[0]");
  spec = small_spec();
  spec.realizations = 0;
  EXPECT_EQ(field_of(spec), "table2.realizations");
}

}  // namespace
}  // namespace acda::studies
