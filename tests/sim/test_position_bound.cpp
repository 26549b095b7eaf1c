// The posterior Cramer-Rao bound of the remote's position: a closed form on a flight without maneuver
// uncertainty, information that only adds, the range information's dependence on distance x RSSI noise
// alone, bad options refused, and on the study's flights the bound below what the estimators measure.
#include "acda/sim/position_bound.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "../support/rejected_field.hpp"
#include "acda/error.hpp"

namespace acda::sim {
namespace {

/// The study's scenario with the remote's maneuver known exactly: one speed, straight flight.
Scenario known_maneuver_scenario() {
  Scenario scenario;
  model::MobilityModel& remote = scenario.uavs[1].mobility;
  remote.speed_min_mps = remote.speed_max_mps = 12.0;
  remote.curvature_std_per_m = 0.0;
  return scenario;
}

TEST(PositionBound, WithTheManeuverKnownGpsOnlyIsTheAverageOfTheFixesSoFar) {
  // Nothing but the position is uncertain (heading std 1e-9 rad, one speed, no curvature): after k fixes of
  // std s per axis on a prior of std s0, each axis has variance 1 / (1 / s0^2 + k / s^2).
  const Scenario scenario = known_maneuver_scenario();
  EstimationStudyOptions options;
  options.initial_position_std_m = 3.0;
  options.initial_heading_std_rad = 1e-9;
  const EstimationInputs inputs = make_estimation_inputs(scenario, options, 4);
  const PositionBoundTrack bound = position_bound(scenario, inputs);
  ASSERT_EQ(bound.gps_only_m.size(), inputs.observations[1].size());
  int fixes = 0;
  for (std::size_t k = 0; k < bound.gps_only_m.size(); ++k) {
    fixes += inputs.observations[1][k].gps_m.has_value();
    const double per_axis = 1.0 / (1.0 / 9.0 + fixes / 1.0);
    EXPECT_NEAR(bound.gps_only_m[k], std::sqrt(2.0 * per_axis), 1e-9) << "step " << k + 1;
  }
  EXPECT_GT(fixes, 40);
}

TEST(PositionBound, TheRssiOnlyAddsInformation) {
  Scenario scenario;
  scenario.rssi_noise_std_db = 0.5;
  const EstimationInputs inputs = make_estimation_inputs(scenario, EstimationStudyOptions{}, 2);
  const PositionBoundTrack bound = position_bound(scenario, inputs);
  double gain = 0.0;
  for (std::size_t k = 0; k < bound.fused_m.size(); ++k) {
    EXPECT_LE(bound.fused_m[k], bound.gps_only_m[k] * (1.0 + 1e-12)) << "step " << k + 1;
    gain = std::max(gain, 1.0 - bound.fused_m[k] / bound.gps_only_m[k]);
  }
  EXPECT_GT(gain, 1e-3);
  scenario.rssi_noise_std_db = 1e4;  // an RSSI that tells nothing
  const PositionBoundTrack useless = position_bound(scenario, inputs);
  for (std::size_t k = 0; k < useless.fused_m.size(); ++k)
    EXPECT_NEAR(useless.fused_m[k], useless.gps_only_m[k], 1e-6 * useless.gps_only_m[k]);
}

TEST(PositionBound, AtTheOptimalAimsOnlyDistanceTimesRssiNoiseMatters) {
  // Table I's antennas are on the oracle: only the path loss varies, with information (20 / (d ln 10
  // sigma))^2: the bound at (d, sigma) equals that at (2 d, sigma / 2).
  Scenario scenario;
  const EstimationInputs inputs = make_estimation_inputs(scenario, EstimationStudyOptions{}, 3);
  scenario.rssi_noise_std_db = 0.4;
  const PositionBoundTrack near_noisy = position_bound(scenario, inputs, 10.0);
  scenario.rssi_noise_std_db = 0.2;
  const PositionBoundTrack far_clean = position_bound(scenario, inputs, 20.0);
  for (std::size_t k = 0; k < near_noisy.fused_m.size(); ++k)
    EXPECT_NEAR(near_noisy.fused_m[k], far_clean.fused_m[k], 1e-9) << "step " << k + 1;
  EXPECT_LT(near_noisy.fused_m.back(), 0.95 * near_noisy.gps_only_m.back());
}

TEST(PositionBound, BadOptionsAreRefusedByName) {
  const auto field_of = [](const PositionBoundOptions& options) {
    return testing_support::rejected_field([&] { options.validate(); });
  };
  PositionBoundOptions options;
  options.estimation.remote_estimators = {"mpcm-ukf moment-matched"};
  EXPECT_EQ(field_of(options), "");
  options.fixed_separation_m = -1.0;
  EXPECT_EQ(field_of(options), "estimation.fixed_separation_m");
  options.fixed_separation_m = std::nan("");
  EXPECT_EQ(field_of(options), "estimation.fixed_separation_m");
  options.fixed_separation_m = 10.0;  // the estimators cannot fly a fixed separation
  EXPECT_EQ(field_of(options), "estimation.remote_estimators");
  options.fixed_separation_m = 0.0;
  options.estimation.remote_estimators = {"raw gps"};  // no fused mode
  EXPECT_EQ(field_of(options), "estimation.remote_estimators");
  options.estimation.remote_estimators = {"no such estimator"};
  EXPECT_THROW(options.validate(), InvalidArgument);
}

TEST(PositionBound, TheStudyIsTheSameWhateverTheJobs) {
  PositionBoundOptions options;
  options.estimation.realizations = 3;
  options.estimation.remote_estimators = {"mpcm-ukf moment-matched"};
  options.estimation.jobs = 1;
  const PositionBoundResult one = run_position_bound_study(Scenario{}, options);
  options.estimation.jobs = 3;
  const PositionBoundResult three = run_position_bound_study(Scenario{}, options);
  EXPECT_EQ(one.bound_fused_m, three.bound_fused_m);
  EXPECT_EQ(one.measured[0].fused_m, three.measured[0].fused_m);
  EXPECT_EQ(one.seeds, (std::vector<std::uint64_t>{1, 2, 3}));
}

/// The study's flights (Table I's 10 seeds) with the particle filter (the study's 10000 particles) and the
/// moment-matched MPCM-UKF.
const PositionBoundResult& study_flights() {
  static const PositionBoundResult result = [] {
    PositionBoundOptions options;
    options.estimation.remote_estimators = {"mpcm-ukf moment-matched", "particle filter"};
    options.estimation.jobs = 0;
    return run_position_bound_study(Scenario{}, options);
  }();
  return result;
}

TEST(PositionBoundStudy, TheBoundIsNeverAboveWhatTheEstimatorsMeasureBeyondTheirStandardError) {
  const PositionBoundResult& r = study_flights();
  ASSERT_EQ(r.measured.size(), 2u);
  for (const MeasuredRmsRow& row : r.measured) {
    EXPECT_LE(r.bound_gps_only.mean, row.gps_only.mean + row.gps_only.standard_error) << row.estimator;
    EXPECT_LE(r.bound_fused.mean, row.fused.mean + row.fused.standard_error) << row.estimator;
  }
}

TEST(PositionBoundStudy, TheMpcmUkfSitsNearItsBound) {
  // Within 5 % above the bound in both modes on the study's flights (measured: about 2 %).
  const MeasuredRmsRow& mpcm = study_flights().measured[0];
  EXPECT_LT(mpcm.gps_only.mean, 1.05 * study_flights().bound_gps_only.mean);
  EXPECT_LT(mpcm.fused.mean, 1.05 * study_flights().bound_fused.mean);
}

}  // namespace
}  // namespace acda::sim
