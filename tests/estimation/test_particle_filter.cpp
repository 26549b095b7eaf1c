// The bootstrap particle filter: as good as the UKF where the UKF is near-optimal (a known straight flight,
// GPS); reproducible by seed; degenerate weights, underflow and NaN/Inf measurements recovered and counted;
// a heading crossing +-pi tracked on the circle; a cloud out of reach of the fixes regenerated around them.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <boost/random/normal_distribution.hpp>

#include "../support/rejected_field.hpp"
#include "acda/estimation/local_filter.hpp"
#include "acda/estimation/particle_filter.hpp"
#include "acda/model/angles.hpp"
#include "acda/model/gps.hpp"
#include "two_uav_data.hpp"

namespace acda::estimation {
namespace {

const Eigen::Matrix3d kInitialCovariance = Eigen::Vector3d(1.0, 1.0, 0.01).asDiagonal();

/// One maneuver held for `steps` steps from `start`, with 1 m GPS at steps 1..steps-1.
struct Flight {
  std::vector<model::UavState> truth;
  std::vector<RemoteObservation> observations;
};

Flight fly(const model::UavState& start, const model::Maneuver& maneuver, int steps, std::uint64_t seed) {
  Rng gps_rng = make_stream(seed, 1);
  Flight flight{{start}, {}};
  for (int k = 1; k < steps; ++k) {
    flight.truth.push_back(model::step_smooth_turn(flight.truth.back(), maneuver, 1.0));
    RemoteObservation observation;
    observation.gps_m = model::measure_gps(flight.truth.back(), {}, k, gps_rng);
    flight.observations.push_back(observation);
  }
  return flight;
}

/// The remote UAV's pdfs narrowed onto one known maneuver that never switches; roughening as the UKF's
/// process noise (position and heading), none on the known maneuver.
ParticleFilterOptions known_maneuver_options(const model::Maneuver& maneuver, int particles) {
  ParticleFilterOptions options;
  options.mobility.speed_min_mps = maneuver.speed_mps;
  options.mobility.speed_max_mps = maneuver.speed_mps + 1e-9;
  options.mobility.curvature_mean_per_m = maneuver.curvature_per_m;
  options.mobility.curvature_std_per_m = 1e-12;
  options.mobility.switch_rate_per_s = 0.0;
  options.particle_count = particles;
  const ProcessNoise ukf_noise = LocalFilterOptions{}.process_noise;
  options.roughening = {ukf_noise.position_std_m, ukf_noise.heading_std_rad, 0.0, 0.0};
  options.rssi = testing::default_rssi_model();
  return options;
}

model::UavState noisy_start(const model::UavState& truth, std::uint64_t seed) {
  Rng rng = make_stream(seed, 2);
  boost::random::normal_distribution<double> normal;
  // drawn in a fixed order: the last component first, as GCC evaluated these constructor arguments
  // (their order is unspecified, and clang evaluates the first first)
  const double heading = 0.1 * normal(rng);
  const double y = normal(rng);
  const double x = normal(rng);
  return truth + Eigen::Vector3d(x, y, heading);
}

double mean_error(const std::vector<model::UavState>& track, const std::vector<model::UavState>& truth) {
  double sum = 0.0;
  for (std::size_t k = 1; k < truth.size(); ++k)
    sum += (track[k] - truth[k]).head<2>().norm();
  return sum / static_cast<double>(truth.size() - 1);
}

// Straight flight at a known speed, GPS only: the model is nearly linear-Gaussian and the UKF (the local
// filter, which knows the maneuver) near-optimal, so the particle filter's mean error must approach it:
// paired over 40 seeds, within three standard errors of the difference plus 3%.
TEST(ParticleFilter, MatchesTheUkfOnAKnownStraightFlight) {
  const model::Maneuver maneuver{12.5, 0.0};
  constexpr int kSeeds = 40;
  double pf_sum = 0.0, ukf_sum = 0.0, difference_sum = 0.0, difference_squares = 0.0;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const Flight flight = fly(model::UavState(40.0, 0.0, 0.3), maneuver, 45, seed);
    const model::UavState start = noisy_start(flight.truth[0], seed);
    ParticleFilterOptions options = known_maneuver_options(maneuver, 2000);
    options.seed = seed;
    ParticleFilter pf(options);
    const double pf_error =
        mean_error(estimate_track(pf, start, kInitialCovariance, flight.observations, MeasurementMode::kGps),
                   flight.truth);
    LocalUavFilter ukf;
    ukf.initialize(start, kInitialCovariance);
    std::vector<model::UavState> ukf_track{ukf.state()};
    for (const RemoteObservation& observation : flight.observations) {
      ukf.step(maneuver, observation.gps_m);
      ukf_track.push_back(ukf.state());
    }
    const double ukf_error = mean_error(ukf_track, flight.truth);
    pf_sum += pf_error;
    ukf_sum += ukf_error;
    difference_sum += pf_error - ukf_error;
    difference_squares += (pf_error - ukf_error) * (pf_error - ukf_error);
  }
  const double difference = difference_sum / kSeeds;
  const double standard_error =
      std::sqrt((difference_squares / kSeeds - difference * difference) / (kSeeds - 1));
  std::printf("known straight flight: pf %.4f m, ukf %.4f m, paired difference %.4f +- %.4f m\n",
              pf_sum / kSeeds, ukf_sum / kSeeds, difference, standard_error);
  EXPECT_LT(std::abs(difference), 3.0 * standard_error + 0.03 * ukf_sum / kSeeds);
}

std::vector<model::UavState> run(const ParticleFilterOptions& options, const testing::TwoUavData& data,
                                 MeasurementMode mode) {
  ParticleFilter pf(options);
  const auto observations = testing::remote_observations(data, data.local_truth);
  return estimate_track(pf, data.remote_truth[0], kInitialCovariance, observations, mode);
}

TEST(ParticleFilter, ResultsDependOnTheSeedAlone) {
  const testing::TwoUavData data = testing::make_two_uav_data(3);
  ParticleFilterOptions options;
  options.particle_count = 300;
  options.rssi = testing::default_rssi_model();
  options.seed = 7;
  const auto first = run(options, data, MeasurementMode::kFused);
  ParticleFilter reused(options);  // a second run of one filter starts again from the seed
  const auto observations = testing::remote_observations(data, data.local_truth);
  estimate_track(reused, data.remote_truth[0], kInitialCovariance, observations, MeasurementMode::kGps);
  const auto again =
      estimate_track(reused, data.remote_truth[0], kInitialCovariance, observations, MeasurementMode::kFused);
  options.seed = 8;
  const auto other = run(options, data, MeasurementMode::kFused);
  ASSERT_EQ(first.size(), again.size());
  for (std::size_t k = 0; k < first.size(); ++k)
    EXPECT_EQ(first[k], again[k]) << "step " << k;
  EXPECT_NE(first.back(), other.back());
}

// The initial cloud in its documented order, the same under every compiler: per particle three normals of
// stream 0 (the vector's last first), then its maneuver. A diagonal covariance in ascending order is its own
// eigen basis, so each normal is one component's.
TEST(ParticleFilter, DrawsTheInitialCloudInItsDocumentedOrder) {
  ParticleFilterOptions options;
  options.particle_count = 50;
  options.seed = 11;
  ParticleFilter pf(options);
  const model::UavState mean(40.0, -3.0, 0.5);
  const Eigen::Vector3d variance(0.25, 1.0, 2.25);
  pf.initialize(mean, variance.asDiagonal());
  Rng rng = make_stream(options.seed, 0);
  boost::random::normal_distribution<double> normal;
  for (Eigen::Index i = 0; i < options.particle_count; ++i) {
    const double heading = normal(rng);
    const double y = normal(rng);
    const double x = normal(rng);
    const model::Maneuver maneuver = model::draw_maneuver(options.mobility, rng);
    const auto particle = pf.particles().col(i);
    EXPECT_NEAR(particle[0], mean[0] + 0.5 * x, 1e-12) << i;
    EXPECT_NEAR(particle[1], mean[1] + 1.0 * y, 1e-12) << i;
    EXPECT_NEAR(particle[2], model::wrap_angle(mean[2] + 1.5 * heading), 1e-12) << i;
    EXPECT_EQ(particle[ParticleFilter::kSpeedRow], maneuver.speed_mps) << i;
    EXPECT_EQ(particle[ParticleFilter::kCurvatureRow], maneuver.curvature_per_m) << i;
  }
}

TEST(ParticleFilter, RejectsAndCountsNonFiniteMeasurements) {
  ParticleFilterOptions options;
  options.particle_count = 200;
  options.rssi = testing::default_rssi_model();
  ParticleFilter pf(options);
  pf.initialize(model::UavState(40.0, 0.0, 0.0), kInitialCovariance);
  RemoteObservation observation;
  observation.gps_m = Eigen::Vector2d(std::nan(""), 0.0);
  observation.rssi_dbm = std::numeric_limits<double>::infinity();
  pf.step(observation);
  observation.gps_m = Eigen::Vector2d(52.5, 0.0);
  pf.step(observation);
  const ParticleFilterSummary summary = pf.summary();
  EXPECT_EQ(summary.rejected_measurements, 3);
  EXPECT_EQ(summary.predict_only_steps, 1);
  EXPECT_TRUE(pf.state().allFinite());
  EXPECT_TRUE(pf.covariance().allFinite());
  EXPECT_NE(pf.report().find("rejected measurements (NaN/Inf): 3"), std::string::npos);
}

// An RSSI whose geometry is NaN gives every particle a NaN likelihood: the update is ignored and counted.
TEST(ParticleFilter, IgnoresAndCountsAnUpdateNoParticleExplains) {
  ParticleFilterOptions options;
  options.particle_count = 200;
  options.rssi = testing::default_rssi_model();
  ParticleFilter pf(options);
  pf.initialize(model::UavState(40.0, 0.0, 0.0), kInitialCovariance);
  RemoteObservation observation;
  observation.rssi_dbm = -40.0;
  observation.geometry.local_position_m = Eigen::Vector2d(std::nan(""), 0.0);
  pf.step(observation);
  const ParticleFilterSummary summary = pf.summary();
  EXPECT_EQ(summary.degenerate_updates, 1);
  EXPECT_EQ(summary.nonfinite_likelihoods, 200);
  EXPECT_EQ(summary.resamples, 0);
  EXPECT_NEAR(pf.weights().sum(), 1.0, 1e-12);
  EXPECT_TRUE(pf.state().allFinite());
}

// Without resampling, a fix far east puts all weight on the eastmost particle; a fix far west then favours
// particles whose weights underflowed to zero in the linear domain: combined in logs, nothing is lost.
TEST(ParticleFilter, CombinesWeightsInLogsThroughExtremeFixes) {
  ParticleFilterOptions options;
  options.particle_count = 200;
  options.resample_threshold = 0.0;
  options.rssi = testing::default_rssi_model();
  options.gate.probability = 0.0;  // the fixes 10 km off must reach the weights, not stop at the gate
  options.regeneration_distance_sigmas = 0.0;  // nor redraw the cloud around them
  ParticleFilter pf(options);
  pf.initialize(model::UavState(40.0, 0.0, 0.0), Eigen::Vector3d(25.0, 25.0, 0.01).asDiagonal());
  RemoteObservation observation;
  observation.gps_m = Eigen::Vector2d(1e4, 0.0);
  pf.step(observation);
  observation.gps_m = Eigen::Vector2d(-1e4, 0.0);
  pf.step(observation);
  const ParticleFilterSummary summary = pf.summary();
  EXPECT_EQ(summary.nonfinite_likelihoods, 0);
  EXPECT_GT(pf.weights().maxCoeff(), 0.99);
  EXPECT_EQ(summary.degenerate_updates, 0);
  EXPECT_NEAR(pf.weights().sum(), 1.0, 1e-12);
  EXPECT_TRUE(pf.state().allFinite());
}

// Started 300 m off the truth, the cloud cannot reach the fixes: the gate holds them 5 steps, its recovery
// admits the 6th, and the cloud is drawn again around it, once; it then tracks as a filter started there.
// With regeneration off the weights collapse onto the particle nearest the fix and stay about 300 m off.
TEST(ParticleFilter, RegeneratesOnceAroundAFixOutOfItsReach) {
  const model::Maneuver maneuver{12.5, 0.0};
  const Flight flight = fly(model::UavState(40.0, 0.0, 0.5), maneuver, 60, 5);
  const model::UavState wrong_start = flight.truth[0] + Eigen::Vector3d(300.0, 0.0, 0.0);
  const auto late_error = [&](double regeneration_sigmas, long& regenerations) {
    ParticleFilterOptions options = known_maneuver_options(maneuver, 2000);
    options.regeneration_distance_sigmas = regeneration_sigmas;
    ParticleFilter pf(options);
    const auto track =
        estimate_track(pf, wrong_start, kInitialCovariance, flight.observations, MeasurementMode::kGps);
    regenerations = pf.summary().regenerations;
    double sum = 0.0;
    for (std::size_t k = 40; k < flight.truth.size(); ++k)
      sum += (track[k] - flight.truth[k]).head<2>().norm();
    return sum / static_cast<double>(flight.truth.size() - 40);
  };
  long regenerations = 0;
  EXPECT_LT(late_error(6.0, regenerations), 1.5);  // 1 m GPS: a tracking filter's error is below 1.25 m
  EXPECT_EQ(regenerations, 1);
  EXPECT_GT(late_error(0.0, regenerations), 100.0);
  EXPECT_EQ(regenerations, 0);
}

TEST(ParticleFilter, RejectsANegativeRegenerationDistance) {
  ParticleFilterOptions options;
  options.regeneration_distance_sigmas = -1.0;
  EXPECT_EQ(testing_support::rejected_field([&] { ParticleFilter pf(options); }),
            "particle_filter.regeneration_distance_sigmas");
}

// A steady turn of 0.2 rad/s crosses +-pi every ~31 s: the circular mean follows it without a jump (a
// linear mean of headings straddling +-pi would be off by about pi).
TEST(ParticleFilter, TracksAHeadingAcrossPlusMinusPi) {
  const model::Maneuver maneuver{10.0, 0.02};
  const Flight flight = fly(model::UavState(40.0, 0.0, 3.0), maneuver, 100, 11);
  ParticleFilterOptions options;
  options.particle_count = 1000;
  options.mobility.speed_min_mps = 9.5;
  options.mobility.speed_max_mps = 10.5;
  options.mobility.curvature_mean_per_m = 0.02;
  options.mobility.curvature_std_per_m = 0.002;
  options.mobility.switch_rate_per_s = 0.0;
  options.rssi = testing::default_rssi_model();
  ParticleFilter pf(options);
  const auto track =
      estimate_track(pf, flight.truth[0], kInitialCovariance, flight.observations, MeasurementMode::kGps);
  int crossings = 0;
  for (std::size_t k = 1; k < flight.truth.size(); ++k) {
    crossings += std::abs(flight.truth[k][2] - flight.truth[k - 1][2]) > model::kPi ? 1 : 0;
    if (k >= 5) {
      EXPECT_LT(std::abs(model::angle_difference(track[k][2], flight.truth[k][2])), 0.3) << "step " << k;
    }
  }
  EXPECT_GE(crossings, 3);
}

}  // namespace
}  // namespace acda::estimation
