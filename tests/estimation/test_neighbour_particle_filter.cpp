// The 3-D particle filter of a swarm's neighbour against the truth of simulated flights: with every fix it
// beats the fixes' own error (2 sigma^2 horizontally, sigma_v^2 vertically: closed forms; 10^4 particles,
// since a bootstrap cloud of 10^3 barely does), and through a 25-s GPS gap the RSSI brings it nearer the
// truth than the open-loop cloud, and the aim a neighbour sends nearer than its best gain taken when it
// looks away (paired over 30 flights, a Student-t interval); its bearing's spread against quadrature; the
// altitude limits are honoured; a lost cloud is drawn again around a fix it cannot reach; a run is fixed by
// its seed; bad input is dropped and counted, bad options and null geometry refused by name.
#include "acda/estimation/neighbour_particle_filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <vector>

#include <gtest/gtest.h>
#include <boost/random/normal_distribution.hpp>

#include "../support/rejected_field.hpp"

namespace acda::estimation {
namespace {

using testing_support::rejected_field;

/// The swarm's defaults (sim::NetworkScenario's, which this layer does not see).
struct Swarm {
  model::MobilityModel mobility;
  model::VerticalMobility vertical = [] {
    model::VerticalMobility v;
    v.climb_rate_std_mps = 1.0;
    v.switch_rate_per_s = 0.2;
    return v;
  }();
  model::GpsModel3d gps;
  model::PanTiltAntenna antenna;
  model::LinkBudget link;
  double rssi_noise_std_db = 2.0;
  double step_s = 1.0;
};

/// One neighbour's flight of the swarm's default processes, from (40, 0, 100) heading +y, and its fixes.
struct Flight {
  std::vector<Eigen::Vector3d> truth;
  std::vector<std::optional<Eigen::Vector3d>> fixes;
};

Flight fly(std::uint64_t seed, int steps, const Swarm& scenario) {
  Rng maneuvers = make_stream(seed, 1), climbs = make_stream(seed, 2), gps = make_stream(seed, 3);
  const model::ManeuverSchedule schedule =
      model::sample_maneuver_schedule(scenario.mobility, steps, scenario.step_s, maneuvers);
  const model::ClimbSchedule climb =
      model::sample_climb_schedule(scenario.vertical, steps, scenario.step_s, climbs);
  Flight flight;
  model::UavState3d state(40.0, 0.0, M_PI / 2, 100.0);
  for (int k = 0; k < steps; ++k) {
    const auto index = static_cast<std::size_t>(k);
    flight.truth.push_back(model::position_of(state));
    flight.fixes.push_back(model::measure_gps_3d(state, scenario.gps, k * scenario.step_s, gps));
    state = model::step_flight_3d(state, schedule.maneuvers[index], climb.climb_rates_mps[index],
                                  scenario.vertical, scenario.step_s);
  }
  return flight;
}

NeighbourParticleFilterOptions options_of(const Swarm& scenario, int particles = 1000) {
  NeighbourParticleFilterOptions options;
  options.mobility = scenario.mobility;
  options.vertical = scenario.vertical;
  options.step_s = scenario.step_s;
  options.gps = scenario.gps;
  options.particle_count = particles;
  return options;
}

NeighbourParticleFilter started(const NeighbourParticleFilterOptions& options) {
  NeighbourParticleFilter filter(options);
  filter.initialize(model::UavState(40.0, 0.0, M_PI / 2), Eigen::Vector3d(1.0, 1.0, 0.01).asDiagonal(), 100.0,
                    4.0);
  return filter;
}

struct MeanAndError {
  double mean = 0.0, standard_error = 0.0;
};
MeanAndError mean_and_error(const std::vector<double>& values) {
  const double n = static_cast<double>(values.size());
  double mean = 0.0, squares = 0.0;
  for (double v : values)
    mean += v / n;
  for (double v : values)
    squares += (v - mean) * (v - mean);
  return {mean, std::sqrt(squares / (n - 1.0) / n)};
}

TEST(NeighbourParticleFilter, WithEveryFixItBeatsTheFixesOwnError) {
  const Swarm scenario;
  const double sigma = scenario.gps.horizontal.noise_std_m;
  std::vector<double> horizontal, vertical;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Flight flight = fly(seed, 60, scenario);
    NeighbourParticleFilter filter = started(options_of(scenario, 10000));
    double h = 0.0, v = 0.0;
    for (std::size_t k = 0; k < flight.truth.size(); ++k) {
      if (k > 0)
        filter.predict();
      filter.update_gps(*flight.fixes[k]);
      EXPECT_NEAR(filter.weights().sum(), 1.0, 1e-12);
      if (k < 10)
        continue;
      const Eigen::Vector3d error = filter.position() - flight.truth[k];
      h += error.head<2>().squaredNorm() / 50.0;
      v += error[2] * error[2] / 50.0;
    }
    horizontal.push_back(h);
    vertical.push_back(v);
  }
  // A fix's own squared error: 2 sigma^2 horizontally, sigma_v^2 vertically (closed forms).
  const MeanAndError h = mean_and_error(horizontal), v = mean_and_error(vertical);
  EXPECT_LT(h.mean + 3.0 * h.standard_error, 2.0 * sigma * sigma);
  const double sigma_v = scenario.gps.vertical_noise_std_m;
  EXPECT_LT(v.mean + 3.0 * v.standard_error, sigma_v * sigma_v);
}

/// How the filter goes through the gap: on the predictions alone, on the RSSI with the neighbour's
/// antenna taken on its best gain, or on the RSSI with the aim the neighbour sends.
enum class GapModel { kPredictionsAlone, kRssiBestGain, kRssiWithAim };

/// The mean squared 3-D error over a gap of steps 15-39, the own UAV hovering at the origin at 100 m and
/// pointing its antenna where the filter expects the neighbour. The neighbour aims back at the own UAV,
/// off in azimuth by N(0, aim_error_rad^2) each step (its own belief's error; its aim says where it points).
double error_through_a_gap(std::uint64_t seed, GapModel model, double aim_error_rad = 0.0) {
  const Swarm scenario;
  const Flight flight = fly(seed, 40, scenario);
  NeighbourParticleFilter filter = started(options_of(scenario));
  const Eigen::Vector3d here(0.0, 0.0, 100.0);
  const model::PanTiltAntenna antenna = scenario.antenna;  // no shift at either end
  Rng noise = make_stream(seed, 9), aim_noise = make_stream(seed, 10);
  boost::random::normal_distribution<double> rssi_noise(0.0, scenario.rssi_noise_std_db), normal;
  double squares = 0.0;
  for (std::size_t k = 0; k < flight.truth.size(); ++k) {
    if (k > 0)
      filter.predict();
    const model::Pointing axis = model::direction_to(here, filter.position());
    if (k < 15) {
      filter.update_gps(*flight.fixes[k]);
      continue;
    }
    const model::Pointing back = model::direction_to(flight.truth[k], here);
    const model::Pointing aim =
        model::normalized({back.azimuth_rad + aim_error_rad * normal(aim_noise), back.elevation_rad});
    const double rssi =
        model::rssi_dbm(scenario.link, {here, axis, &antenna}, {flight.truth[k], aim, &antenna}) +
        rssi_noise(noise);
    RssiGeometry3d geometry{here, axis, &antenna, &antenna.pattern, &scenario.link, std::nullopt};
    if (model == GapModel::kRssiWithAim)
      geometry.neighbour_aim = aim;
    if (model != GapModel::kPredictionsAlone)
      filter.update_rssi(rssi, geometry);
    squares += (filter.position() - flight.truth[k]).squaredNorm() / 25.0;
  }
  return squares;
}

/// The geometric mean over flights 1-30 of the first model's error over the second's, and whether its
/// Student-t interval (29 degrees of freedom, 95 %) lies above 1. The errors of an open-loop cloud over a
/// 25-s gap run from tens to hundreds of metres, heavy-tailed: the paired statistic is their log ratio.
bool first_errs_more(GapModel first, GapModel second, double aim_error_rad, const char* what) {
  std::vector<double> log_ratios;
  for (std::uint64_t seed = 1; seed <= 30; ++seed)
    log_ratios.push_back(std::log(error_through_a_gap(seed, first, aim_error_rad) /
                                  error_through_a_gap(seed, second, aim_error_rad)));
  const MeanAndError gain = mean_and_error(log_ratios);
  std::printf("mean squared error through the gap, %s: %.2f (geometric mean)\n", what, std::exp(gain.mean));
  return gain.mean - 2.045 * gain.standard_error > 0.0;
}

TEST(NeighbourParticleFilter, ThroughAGpsGapTheRssiKeepsItNearerTheTruth) {
  // The neighbour points back exactly and the filter takes its gain as the pattern's best: the RSSI alone.
  EXPECT_TRUE(first_errs_more(GapModel::kPredictionsAlone, GapModel::kRssiBestGain, 0.0,
                              "on the predictions alone over on the RSSI"));
}

TEST(NeighbourParticleFilter, ANeighbourThatLooksAwayIsFollowedByTheAimItSends) {
  // The neighbour's antenna 0.2 rad off the line of sight (standard deviation): taken on its best gain,
  // the filter reads the loss as distance; the aim says the loss, and the direction the neighbour believes
  // the own UAV lies in.
  EXPECT_TRUE(first_errs_more(GapModel::kRssiBestGain, GapModel::kRssiWithAim, 0.2,
                              "with the best gain taken over with the aim"));
}

TEST(NeighbourParticleFilter, TheBearingsSpreadIsTheCloudsCrossRangeSpreadOverItsRange) {
  // 10^4 particles 100 m off along +x, 5 m of cross-range spread: the bearing is atan(y / 100), y ~
  // N(0, 5^2), whose circular standard deviation sqrt(-2 ln R), R = E[100 / sqrt(100^2 + y^2)], is
  // 0.049876 rad (Gauss-Hermite quadrature, 80 nodes); the sample's relative standard error is
  // 1 / sqrt(2 * 10^4) = 0.7 %.
  const Swarm scenario;
  NeighbourParticleFilter filter(options_of(scenario, 10000));
  filter.initialize(model::UavState(100.0, 0.0, 0.0), Eigen::Vector3d(1e-6, 25.0, 1e-6).asDiagonal(), 100.0,
                    1.0);
  EXPECT_NEAR(filter.bearing_std_rad(Eigen::Vector3d(0.0, 0.0, 100.0)), 0.049876, 3 * 0.007 * 0.049876);
  // Seen from the cloud's own centre it is no direction at all: the largest spread, not NaN.
  EXPECT_TRUE(std::isfinite(filter.bearing_std_rad(Eigen::Vector3d(100.0, 0.0, 100.0))));
}

TEST(NeighbourParticleFilter, TheCloudsRssiInBatchIsThe3dLinkModels) {
  // Every particle's predicted RSSI against model::rssi_dbm at the particle's x, y and the climb filter's
  // altitude: the own antenna with its believed shifts, the neighbour's along its aim (or at its best).
  const Swarm scenario;
  NeighbourParticleFilter filter(options_of(scenario, 500));
  filter.initialize(model::UavState(30.0, 10.0, 0.0), Eigen::Vector3d(400.0, 400.0, 1.0).asDiagonal(), 110.0,
                    1.0);
  model::PanTiltAntenna own = scenario.antenna;
  own.azimuth_shift_rad = 0.1;
  own.elevation_shift_rad = -0.05;
  const Eigen::Vector3d here(0.0, 0.0, 100.0);
  const model::Pointing axis{0.3, 0.05}, aim{M_PI + 0.2, -0.1};
  model::PanTiltAntenna neighbour = scenario.antenna;  // its aim is where its best gain points
  for (const std::optional<model::Pointing>& sent : {std::optional(aim), std::optional<model::Pointing>()}) {
    Eigen::VectorXd batch;
    filter.predict_rssi_dbm({here, axis, &own, &neighbour.pattern, &scenario.link, sent}, batch);
    ASSERT_EQ(batch.size(), 500);
    double largest = 0.0;
    for (Eigen::Index i = 0; i < batch.size(); ++i) {
      const Eigen::Vector3d there(filter.particles()(NeighbourParticleFilter::kX, i),
                                  filter.particles()(NeighbourParticleFilter::kY, i), filter.position()[2]);
      const double direct =
          sent ? model::rssi_dbm(scenario.link, {here, axis, &own}, {there, *sent, &neighbour})
               : model::rssi_dbm(scenario.link, {here, axis, &own},
                                 {there, model::direction_to(there, here), &neighbour});
      largest = std::max(largest, std::abs(batch[i] - direct));
    }
    EXPECT_LT(largest, 1e-9) << (sent ? "with the aim" : "at the best gain");
  }
}

TEST(NeighbourParticleFilter, TheAltitudeStaysWithinTheProcesssLimits) {
  Swarm scenario;
  scenario.vertical.climb_rate_mean_mps = 5.0;  // climbing hard towards the 400-m ceiling
  NeighbourParticleFilter filter(options_of(scenario, 500));
  filter.initialize(model::UavState(0.0, 0.0, 0.0), Eigen::Matrix3d::Identity(), 395.0, 25.0);
  for (int k = 0; k < 20; ++k)
    filter.predict();
  EXPECT_LE(filter.position()[2], scenario.vertical.altitude_max_m);
  EXPECT_LE(filter.predicted_position()[2], scenario.vertical.altitude_max_m);
  EXPECT_GT(filter.position()[2], 390.0);
}

TEST(NeighbourParticleFilter, ACloudThatCannotReachAFixIsDrawnAgainAroundIt) {
  const Swarm scenario;
  NeighbourParticleFilter filter = started(options_of(scenario, 500));
  filter.predict();
  const Eigen::Vector3d far(1040.0, 20.0, 130.0);  // a kilometre off
  filter.update_gps(far);
  EXPECT_EQ(filter.summary().regenerations, 1);
  EXPECT_LT((filter.position() - far).head<2>().norm(), 1.0);  // the altitude is the climb filter's
  NeighbourParticleFilterOptions off = options_of(scenario, 500);
  off.regeneration_distance_sigmas = 0.0;
  NeighbourParticleFilter kept = started(off);
  kept.update_gps(far);
  EXPECT_EQ(kept.summary().regenerations, 0);
}

TEST(NeighbourParticleFilter, ARunIsFixedByItsSeed) {
  const Swarm scenario;
  const Flight flight = fly(7, 20, scenario);
  const auto run = [&](std::uint64_t seed) {
    NeighbourParticleFilterOptions options = options_of(scenario, 300);
    options.seed = seed;
    NeighbourParticleFilter filter = started(options);
    for (std::size_t k = 0; k < flight.fixes.size(); ++k) {
      if (k > 0)
        filter.predict();
      if (k % 3 != 0)
        filter.update_gps(*flight.fixes[k]);
    }
    return filter.predicted_position();
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
}

TEST(NeighbourParticleFilter, NonFiniteMeasurementsAreDroppedAndCounted) {
  const Swarm scenario;
  NeighbourParticleFilter filter = started(options_of(scenario, 200));
  filter.predict();
  const Eigen::VectorXd before = filter.weights();
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  filter.update_gps(Eigen::Vector3d(1.0, nan, 100.0));
  const model::PanTiltAntenna antenna = scenario.antenna;
  const RssiGeometry3d geometry{Eigen::Vector3d::Zero(), {},          &antenna, &antenna.pattern,
                                &scenario.link,          std::nullopt};
  filter.update_rssi(nan, geometry);
  RssiGeometry3d lost = geometry;
  lost.own_position_m.x() = nan;
  filter.update_rssi(-50.0, lost);
  EXPECT_EQ(filter.summary().rejected_measurements, 3);
  EXPECT_EQ(filter.summary().gps_updates + filter.summary().rssi_updates, 0);
  EXPECT_EQ(filter.weights(), before);
  RssiGeometry3d unnamed = geometry;
  unnamed.link = nullptr;
  EXPECT_THROW(filter.update_rssi(-50.0, unnamed), InvalidArgument);
  EXPECT_THROW(filter.initialize(model::UavState(nan, 0.0, 0.0), Eigen::Matrix3d::Identity(), 100.0, 1.0),
               InvalidArgument);
  EXPECT_THROW(filter.initialize(model::UavState(0.0, 0.0, 0.0), Eigen::Matrix3d::Identity(), 100.0, -1.0),
               InvalidArgument);
}

TEST(NeighbourParticleFilter, BadOptionsAreRefusedByName) {
  const auto refused = [](auto change) {
    NeighbourParticleFilterOptions options;
    change(options);
    return rejected_field([&] { options.validate(); });
  };
  EXPECT_EQ(refused([](auto& o) { o.particle_count = 0; }), "neighbour_filter.particle_count");
  EXPECT_EQ(refused([](auto& o) { o.resample_threshold = 1.5; }), "neighbour_filter.resample_threshold");
  EXPECT_EQ(refused([](auto& o) { o.rssi_noise_std_db = 0.0; }), "neighbour_filter.rssi_noise_std_db");
  EXPECT_EQ(refused([](auto& o) { o.rssi_model_std_db = -1.0; }), "neighbour_filter.rssi_model_std_db");
  EXPECT_EQ(refused([](auto& o) { o.outlier_sigmas = 0.0; }), "neighbour_filter.outlier_sigmas");
  EXPECT_EQ(refused([](auto& o) { o.curvature_std_per_m = -0.1; }), "neighbour_filter.curvature_std_per_m");
  EXPECT_EQ(refused([](auto& o) { o.mobility.curvature_std_per_m = -1.0; }),
            "neighbour_filter.mobility.curvature_std_per_m");
  EXPECT_EQ(refused([](auto& o) { o.vertical.altitude_max_m = 0.0; }),
            "neighbour_filter.vertical.altitude_max_m");
  EXPECT_EQ(refused([](auto& o) { o.gps.vertical_noise_std_m = 0.0; }),
            "neighbour_filter.gps.vertical_noise_std_m");
}

}  // namespace
}  // namespace acda::estimation
