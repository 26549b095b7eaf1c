// The tracking predictor's neighbour estimator taken from the estimation study's registry: a user's own
// estimator tracks the swarm's neighbours and is handed the fixes, and the RSSI through the horizontal cut
// of the link only where its options say; the predictor's names; an unknown estimator refused by its field.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../support/rejected_field.hpp"
#include "acda/model/angles.hpp"
#include "acda/sim/network_simulator.hpp"
#include "acda/sim/tracking_network_predictor.hpp"

namespace acda::sim {
namespace {

using testing_support::rejected_field;

/// What a user's estimator was given: where it started, and every step's observation.
struct EstimatorLog {
  model::UavState initial = model::UavState::Zero();
  std::vector<estimation::RemoteObservation> observations;
};

/// A user's estimator: the last fix (its heading 0), else where it was; each call logged.
class RecordingEstimator final : public estimation::RemoteEstimator {
 public:
  explicit RecordingEstimator(EstimatorLog& log) : log_(log) {}
  std::string name() const override { return "recording"; }
  void initialize(const model::UavState& mean, const Eigen::Matrix3d&) override {
    log_.initial = mean;
    mean_ = mean;
  }
  void step(const estimation::RemoteObservation& observation) override {
    log_.observations.push_back(observation);
    if (observation.gps_m)
      mean_ = model::UavState(observation.gps_m->x(), observation.gps_m->y(), 0.0);
  }
  model::UavState state() const override { return mean_; }
  Eigen::Matrix3d covariance() const override { return Eigen::Matrix3d::Identity(); }
  std::string report() const override { return "steps: logged"; }

 private:
  EstimatorLog& log_;
  model::UavState mean_ = model::UavState::Zero();
};

/// The logs of every recording estimator made, in the order made.
std::vector<std::unique_ptr<EstimatorLog>>& logs() {
  static std::vector<std::unique_ptr<EstimatorLog>> made;
  return made;
}

void register_recording_estimator() {
  if (remote_estimator_registry().contains("recording"))
    return;
  remote_estimator_registry().add("recording", "a test's: each observation logged",
                                  {[](const RemoteEstimatorRequest&) {
                                    logs().push_back(std::make_unique<EstimatorLog>());
                                    return std::make_unique<RecordingEstimator>(*logs().back());
                                  }});
}

/// Two UAVs with an antenna each, every GPS denied from 10 to 20 s.
NetworkScenario pair_with_a_gap() {
  NetworkScenario scenario;
  scenario.uav_count = 2;
  scenario.antennas_per_uav = 1;
  scenario.gps.horizontal.denied_windows = {{10.0, 20.0}};
  return scenario;
}

struct TrackedRun {
  EstimatorLog log;                                   // UAV 1's estimator of UAV 0
  std::vector<double> own_axis_azimuth_rad;           // UAV 1's antenna, step k
  std::vector<double> neighbour_axis_azimuth_rad;     // UAV 0's, step k
  std::vector<double> rssi_true_dbm;                  // the pair's, step k
  std::vector<Eigen::Vector2d> own_estimate_m;        // UAV 1's estimate of itself after step k's predict
  std::vector<Eigen::Vector2d> neighbour_estimate_m;  // and of UAV 0
};

/// A flight of pair_with_a_gap() with `tracking` on both UAVs, UAV 1 believing its antenna's shift is
/// `believed_shift_rad` in azimuth.
TrackedRun fly(const NeighbourTracking& tracking, double believed_shift_rad) {
  register_recording_estimator();
  logs().clear();
  std::vector<TrackingNetworkPredictor*> trackers;
  NetworkSimulation simulation(pair_with_a_gap(), 5, [&] {
    auto predictor = std::make_unique<TrackingNetworkPredictor>(tracking);
    trackers.push_back(predictor.get());
    return predictor;
  });
  const std::vector<model::Pointing> believed = {{believed_shift_rad, 0.0}};
  trackers[1]->set_antenna_shifts(believed);
  TrackedRun run;
  const Eigen::Vector2d neighbour_start = simulation.states()[0].head<2>();
  while (!simulation.done()) {
    run.own_axis_azimuth_rad.push_back(simulation.axes()[1].azimuth_rad);
    run.neighbour_axis_azimuth_rad.push_back(simulation.axes()[0].azimuth_rad);
    run.rssi_true_dbm.push_back(simulation.rssi_true_dbm()[0]);
    simulation.step();
    run.own_estimate_m.push_back(trackers[1]->estimated_positions()[1].head<2>());
    run.neighbour_estimate_m.push_back(trackers[1]->estimated_positions()[0].head<2>());
  }
  // UAV 1's estimator is the one started at UAV 0's place.
  for (const auto& log : logs())
    if (log->initial.head<2>() == neighbour_start)
      run.log = *log;
  EXPECT_EQ(run.log.observations.size() + 1, run.own_axis_azimuth_rad.size());  // no step at step 0
  return run;
}

bool denied_at(std::size_t step) {
  return step >= 10 && step < 20;
}

TEST(TrackingEstimators, AUsersEstimatorIsHandedTheFixesAloneByDefault) {
  NeighbourTracking tracking;
  tracking.estimator = "recording";
  const TrackedRun run = fly(tracking, 0.25);
  for (std::size_t k = 1; k < run.log.observations.size() + 1; ++k) {
    const estimation::RemoteObservation& seen = run.log.observations[k - 1];
    EXPECT_EQ(seen.gps_m.has_value(), !denied_at(k)) << k;
    EXPECT_FALSE(seen.rssi_dbm) << k;
    // The predictor's estimate of the neighbour is the estimator's.
    if (seen.gps_m)
      EXPECT_EQ(run.neighbour_estimate_m[k], *seen.gps_m) << k;
  }
}

TEST(TrackingEstimators, WeighingTheRssiItGetsTheHorizontalCutWhereNoFixCame) {
  NeighbourTracking tracking;
  tracking.estimator = "recording";
  tracking.estimator_weighs_rssi = true;
  constexpr double kBelievedShift = 0.25;
  for (const bool with_fix : {false, true}) {
    tracking.rssi_with_fix = with_fix;
    const TrackedRun run = fly(tracking, kBelievedShift);
    for (std::size_t k = 1; k < run.log.observations.size() + 1; ++k) {
      const estimation::RemoteObservation& seen = run.log.observations[k - 1];
      EXPECT_EQ(seen.gps_m.has_value(), !denied_at(k)) << k;
      ASSERT_EQ(seen.rssi_dbm.has_value(), with_fix || denied_at(k)) << k;
      if (!seen.rssi_dbm)
        continue;
      // The measured RSSI about the pair's noise-free one (2 dB noise: within 6 standard deviations).
      EXPECT_NEAR(*seen.rssi_dbm, run.rssi_true_dbm[k], 12.0) << k;
      // The own heading less the shift believed in; the neighbour's aim its axis (its predictor points
      // with no offset); the own position as the predictor estimates it.
      EXPECT_NEAR(model::angle_difference(seen.geometry.local_antenna_heading_rad,
                                          run.own_axis_azimuth_rad[k] - kBelievedShift),
                  0.0, 1e-12)
          << k;
      EXPECT_NEAR(model::angle_difference(seen.geometry.remote_antenna_heading_rad,
                                          run.neighbour_axis_azimuth_rad[k]),
                  0.0, 1e-12)
          << k;
      EXPECT_EQ(seen.geometry.local_position_m, run.own_estimate_m[k]) << k;
    }
  }
}

TEST(TrackingEstimators, TheFixesDroppedFromATimeOn) {
  NeighbourTracking tracking;
  tracking.estimator = "recording";
  tracking.rssi_only_from_s = 30.0;
  const TrackedRun run = fly(tracking, 0.0);
  for (std::size_t k = 1; k < run.log.observations.size() + 1; ++k)
    EXPECT_EQ(run.log.observations[k - 1].gps_m.has_value(), !denied_at(k) && k < 30) << k;
}

TEST(TrackingEstimators, NamesSayTheEstimatorAndAnUnknownOneIsRefused) {
  EXPECT_EQ(TrackingNetworkPredictor().name(), "tracking");
  NeighbourTracking tracking;
  tracking.estimator = "imm";
  tracking.estimator_weighs_rssi = true;
  EXPECT_EQ(TrackingNetworkPredictor(tracking).name(), "tracking (imm)+rssi");
  tracking.rssi_with_fix = true;
  EXPECT_EQ(TrackingNetworkPredictor(tracking).name(), "tracking (imm)+fused");
  tracking.rssi_only_from_s = 15.0;
  EXPECT_EQ(TrackingNetworkPredictor(tracking).name(), "tracking (imm)-rssi");
  tracking.estimator_weighs_rssi = false;
  EXPECT_EQ(TrackingNetworkPredictor(tracking).name(), "tracking (imm)-pdfs");
  tracking.estimator = "kalman-smoother";
  TrackingNetworkPredictor unknown(tracking);
  const NetworkScenario scenario = pair_with_a_gap();
  const std::vector<model::UavState3d> start(2, model::UavState3d(0.0, 0.0, 0.0, 100.0));
  EXPECT_EQ(rejected_field([&] { unknown.reset(scenario, 0, start); }), "tracking.estimator");
}

}  // namespace
}  // namespace acda::sim
