// The random-switching MPCM-UKF of Theorem 1: with switch rate 0 it is the plain UKF (to 1e-12); its point
// set is the backend's; it survives NaN, gaps and headings crossing +-pi.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include <boost/random/normal_distribution.hpp>

#include "acda/error.hpp"
#include "acda/estimation/imm_estimator.hpp"
#include "acda/estimation/smooth_turn_process.hpp"
#include "acda/estimation/switching_estimator.hpp"
#include "acda/uq/monte_carlo.hpp"
#include "acda/uq/unscented.hpp"
#include "two_uav_data.hpp"

namespace acda::estimation {
namespace {

SwitchingEstimatorOptions options_with_rate(double rate) {
  SwitchingEstimatorOptions options;
  options.mobility.switch_rate_per_s = rate;
  options.rssi = testing::default_rssi_model();
  return options;
}

/// The plain UKF of Step 3 on the same data; `remark1`: the maneuver from its own two last estimates,
/// computed here from the paper's formulas (speed from positions, turn rate from wrapped headings).
void expect_plain_ukf(bool remark1) {
  const testing::TwoUavData data = testing::make_two_uav_data(5);
  const SwitchingEstimatorOptions options = options_with_rate(0.0);
  RandomSwitchingEstimator switching(options);
  UnscentedKalmanFilter<3> plain(options.ukf, uav_state_angles());
  const Eigen::Matrix3d p0 = Eigen::Vector3d(1.0, 1.0, 0.01).asDiagonal();
  switching.initialize(data.remote_truth[0], p0);
  plain.initialize(data.remote_truth[0], p0);
  Vector<3> earlier = plain.mean();
  for (int k = 1; k < data.steps(); ++k) {
    const auto kk = static_cast<std::size_t>(k);
    model::Maneuver maneuver = data.remote_maneuvers[kk - 1];
    if (remark1) {
      maneuver = {12.5, 0.0};
      if (k > 1) {
        const double speed = (plain.mean().head<2>() - earlier.head<2>()).norm();
        const double turn = std::remainder(plain.mean()[2] - earlier[2], 2.0 * model::kPi);
        maneuver = {std::clamp(speed, 10.0, 15.0), std::clamp(turn / speed, -0.04, 0.04)};
      }
    } else {
      switching.set_previous_maneuver(maneuver);
    }
    earlier = plain.mean();
    RemoteObservation observation;
    observation.gps_m = data.remote_gps[kk];
    switching.step(observation);
    plain.predict(SmoothTurnProcess{maneuver, 1.0, model::MotionIntegrator::kPaperEuler},
                  options.process_noise.covariance());
    plain.update(GpsMeasurement<3>{1.0}, *data.remote_gps[kk]);
    EXPECT_LT((switching.state() - plain.mean()).cwiseAbs().maxCoeff(), 1e-12) << "step " << k;
    EXPECT_LT((switching.covariance() - plain.covariance()).cwiseAbs().maxCoeff(), 1e-12) << "step " << k;
  }
}

TEST(SwitchingEstimator, RateZeroWithKnownManeuverIsThePlainUkf) {
  expect_plain_ukf(false);
}

TEST(SwitchingEstimator, RateZeroWithRemarkOneManeuverIsThePlainUkf) {
  expect_plain_ukf(true);
}

TEST(SwitchingEstimator, PaperPointSetIsMpcmThreeByThree) {
  const RandomSwitchingEstimator estimator(options_with_rate(0.5));
  const uq::WeightedPoints& points = estimator.new_maneuver_points();
  ASSERT_EQ(points.size(), 9);
  EXPECT_NEAR(points.weights.sum(), 1.0, 1e-12);
  EXPECT_NEAR(points.points.row(0).dot(points.weights), 12.5, 1e-12);  // E[speed]
  EXPECT_NEAR(points.points.row(1).dot(points.weights), 0.0, 1e-12);   // E[curvature]
  EXPECT_DOUBLE_EQ(estimator.summary().switch_probability, 0.5);
}

TEST(SwitchingEstimator, OtherBackendsAndMixingsRunOnTheSameData) {
  const testing::TwoUavData data = testing::make_two_uav_data(9);
  std::vector<RemoteObservation> observations;
  for (int k = 1; k < data.steps(); ++k)
    observations.push_back({data.remote_gps[static_cast<std::size_t>(k)], std::nullopt, {}});
  for (int variant = 0; variant < 4; ++variant) {
    SwitchingEstimatorOptions options = options_with_rate(0.5);
    if (variant == 0)
      options.backend = std::make_shared<uq::MonteCarloBackend>(uq::MonteCarloOptions{50, 3});
    if (variant == 1)
      options.backend = std::make_shared<uq::UnscentedBackend>();
    if (variant == 2)
      options.covariance_mixing = CovarianceMixing::kMomentMatched;
    if (variant == 3)
      options.branch_weighting = BranchWeighting::kPosterior;
    RandomSwitchingEstimator estimator(options);
    const auto track = estimate_track(estimator, data.remote_truth[0], Eigen::Matrix3d::Identity(),
                                      observations, MeasurementMode::kGps);
    for (std::size_t k = 0; k < track.size(); ++k)
      EXPECT_LT((track[k] - data.remote_truth[k]).head<2>().norm(), 8.0) << estimator.name() << " step " << k;
  }
}

// A model set midway acts as if it had been there from the start: RSSI-free steps do not read it, and the
// estimate and Remark 1's history are kept (the learned controller's switch to its learned model).
TEST(SwitchingEstimator, AnRssiModelSetMidwayKeepsTheEstimateAndItsHistory) {
  const testing::TwoUavData data = testing::make_two_uav_data(4);
  RssiModel learned = testing::default_rssi_model();
  learned.local_antenna.pattern.gain_max_dbi = 11.0;
  learned.local_antenna.environment_shift_rad = 0.1;
  SwitchingEstimatorOptions from_start = options_with_rate(0.5);
  from_start.rssi = learned;
  RandomSwitchingEstimator reference(from_start), switched(options_with_rate(0.5));
  const std::vector<RemoteObservation> observations = testing::remote_observations(data, data.local_truth);
  for (RandomSwitchingEstimator* estimator : {&reference, &switched})
    estimator->initialize(data.remote_truth[0], Eigen::Vector3d(1.0, 1.0, 0.01).asDiagonal());
  for (std::size_t k = 0; k < observations.size(); ++k) {
    RemoteObservation observation = observations[k];
    if (k < 15)
      observation.rssi_dbm.reset();  // GPS alone while "learning"
    else
      observation.gps_m.reset();  // then RSSI alone
    if (k == 15)
      switched.set_rssi_model(learned);
    reference.step(observation);
    switched.step(observation);
    ASSERT_EQ(switched.state(), reference.state()) << "step " << k;
    ASSERT_EQ(switched.covariance(), reference.covariance()) << "step " << k;
  }
  EXPECT_EQ(switched.summary().steps, static_cast<long>(observations.size()));
  learned.noise_std_db = 0.0;
  try {
    switched.set_rssi_model(learned);
    ADD_FAILURE() << "no throw";
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "rssi.noise_std_db");
  }
}

TEST(SwitchingEstimator, NanMeasurementsAndLongGapsAreCounted) {
  const testing::TwoUavData data = testing::make_two_uav_data(3, 60);
  RandomSwitchingEstimator estimator(options_with_rate(0.5));
  estimator.initialize(data.remote_truth[0], Eigen::Matrix3d::Identity());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 1; k < data.steps(); ++k) {
    RemoteObservation observation;
    if (k < 20 || k >= 50)
      observation.gps_m = data.remote_gps[static_cast<std::size_t>(k)];
    if (k == 5)
      observation.gps_m = Eigen::Vector2d(nan, 0.0);
    if (k == 6)
      observation.gps_m = Eigen::Vector2d(std::numeric_limits<double>::infinity(), 0.0);
    estimator.step(observation);
    EXPECT_TRUE(estimator.state().allFinite());
    EXPECT_TRUE(estimator.covariance().allFinite());
  }
  const SwitchingEstimatorSummary summary = estimator.summary();
  EXPECT_EQ(summary.rejected_measurements, 2);
  EXPECT_EQ(summary.predict_only_steps, 30 + 2);
  EXPECT_EQ(summary.steps, 59);
  EXPECT_LT((estimator.state() - data.remote_truth.back()).head<2>().norm(), 5.0);
  EXPECT_NE(summary.report().find("predict-only steps: 32"), std::string::npos);
}

/// A remote UAV circling at 0.6 rad/s: the heading crosses +-pi about every 10 s.
void expect_tracks_circling(RemoteEstimator& estimator, RandomSwitchingEstimator* given_maneuver = nullptr) {
  const model::Maneuver circling{12.0, 0.05};
  Rng rng = make_stream(21, 0);
  boost::random::normal_distribution<double> normal;
  model::UavState truth(0.0, 0.0, 2.5);
  estimator.initialize(truth, Eigen::Vector3d(1.0, 1.0, 0.01).asDiagonal());
  double previous = estimator.state()[2];
  int crossings = 0;
  double error_at_crossings = 0.0, error_elsewhere = 0.0;
  for (int k = 1; k <= 100; ++k) {
    const model::UavState next = model::step_smooth_turn(truth, circling, 1.0);
    const bool crossing = next[2] < truth[2];
    crossings += crossing ? 1 : 0;
    truth = next;
    if (given_maneuver != nullptr)
      given_maneuver->set_previous_maneuver(circling);
    // drawn in a fixed order: the last component first, as GCC evaluated these constructor arguments
    // (their order is unspecified, and clang evaluates the first first)
    const double noise_y = normal(rng);
    const double noise_x = normal(rng);
    estimator.step({Eigen::Vector2d(truth.head<2>() + Eigen::Vector2d(noise_x, noise_y)), std::nullopt, {}});
    const double heading = estimator.state()[2];
    const double error = std::abs(model::angle_difference(heading, truth[2]));
    EXPECT_LE(heading, model::kPi);
    EXPECT_GT(heading, -model::kPi);
    if (k > 10) {  // after the turn rate has been learned. A linear mean of headings near +-pi errs by ~pi.
      EXPECT_LT(error, 0.6) << estimator.name() << " step " << k;
      EXPECT_LT(std::abs(model::angle_difference(heading, previous) - 0.6), 0.6)
          << estimator.name() << " step " << k;
      (crossing ? error_at_crossings : error_elsewhere) += error;
    }
    EXPECT_LT((estimator.state() - truth).head<2>().norm(), 5.0) << estimator.name() << " step " << k;
    previous = heading;
  }
  // No worse at the crossings than elsewhere (per step, with room for sampling).
  EXPECT_LT(error_at_crossings / crossings, 2.0 * error_elsewhere / (90 - crossings)) << estimator.name();
  EXPECT_GE(crossings, 9);
}

TEST(SwitchingEstimator, HeadingCrossingPiManyTimesIsTrackedWithoutAJump) {
  // The previous maneuver is given: Remark 1's estimate, fed back from the estimates, oscillates on this
  // trajectory (heading errors growing to ~1 rad by step 100 with switch rate 0), a property of Remark 1 and
  // not of the angle handling this test is about. Steps 4-5 mix headings near +-pi at every step.
  SwitchingEstimatorOptions options = options_with_rate(0.5);
  options.mobility.curvature_mean_per_m = 0.05;  // the circling curvature is likely under the maneuver pdf
  RandomSwitchingEstimator estimator(options);
  expect_tracks_circling(estimator, &estimator);
}

TEST(ImmEstimatorTest, HeadingCrossingPiManyTimesIsTrackedWithoutAJump) {
  ImmOptions options;
  options.mobility.curvature_mean_per_m = 0.05;
  ImmEstimator estimator(options);
  expect_tracks_circling(estimator);
}

}  // namespace
}  // namespace acda::estimation
