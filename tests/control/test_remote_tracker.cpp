// The remote tracker: which estimator is stepped and read in each phase, the hand-over, and the failure
// modes of its estimator makers.
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <vector>

#include "acda/control/remote_tracker.hpp"
#include "acda/error.hpp"

namespace acda::control {
namespace {

/// An estimator that records what it is given; its estimate is the last state it was given or stepped to.
class RecordingEstimator final : public estimation::RemoteEstimator {
 public:
  RecordingEstimator(double offset_m, std::optional<model::Maneuver> maneuver)
      : offset_m_(offset_m), maneuver_(maneuver) {}
  std::string name() const override { return "recording"; }
  void initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance) override {
    state_ = mean;
    covariance_ = covariance;
    ++initializations;
  }
  void step(const estimation::RemoteObservation& observation) override {
    observations.push_back(observation);
    state_.x() += offset_m_;
  }
  model::UavState state() const override { return state_; }
  Eigen::Matrix3d covariance() const override { return covariance_; }
  std::string report() const override { return "steps: " + std::to_string(observations.size()); }
  std::optional<model::Maneuver> maneuver_estimate() const override { return maneuver_; }
  void set_rssi_model(const estimation::RssiModel& rssi) override { rssi_noise_std_db = rssi.noise_std_db; }

  std::vector<estimation::RemoteObservation> observations;
  int initializations = 0;
  double rssi_noise_std_db = 0.0;

 private:
  double offset_m_;
  std::optional<model::Maneuver> maneuver_;
  model::UavState state_ = model::UavState::Zero();
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Identity();
};

/// Makers that keep a pointer to the last estimator they made.
struct Makers {
  RecordingEstimator* first = nullptr;
  RecordingEstimator* second = nullptr;
  int made = 0;
  RemoteEstimatorMaker learning(std::optional<model::Maneuver> maneuver) {
    return [this, maneuver] {
      ++made;
      auto e = std::make_unique<RecordingEstimator>(1.0, maneuver);
      first = e.get();
      return e;
    };
  }
  RemoteEstimatorMaker control(std::optional<model::Maneuver> maneuver) {
    return [this, maneuver] {
      auto e = std::make_unique<RecordingEstimator>(10.0, maneuver);
      second = e.get();
      return e;
    };
  }
};

/// An observation that carries the estimate and maneuver it was built for (in its geometry and RSSI).
estimation::RemoteObservation tagged(const model::UavState& state, const model::Maneuver& maneuver) {
  estimation::RemoteObservation o;
  o.geometry.local_position_m = state.head<2>();
  o.rssi_dbm = maneuver.speed_mps;
  return o;
}

const model::Maneuver kFallback{12.5, 0.0};

TEST(RemoteTracker, WithoutASuccessorTheFirstEstimatorTracksThroughBothPhases) {
  Makers makers;
  RemoteTracker tracker(makers.learning(model::Maneuver{11.0, 0.01}), {}, kFallback);
  tracker.initialize(model::UavState(5.0, 0.0, 0.0), Eigen::Matrix3d::Identity());
  tracker.step(tagged);
  estimation::RssiModel learned;
  learned.noise_std_db = 3.5;
  tracker.start_control_phase(learned);
  tracker.step(tagged);
  EXPECT_EQ(&tracker.tracking(), makers.first);
  EXPECT_EQ(makers.first->observations.size(), 2u);
  EXPECT_EQ(makers.first->rssi_noise_std_db, 3.5);
  EXPECT_DOUBLE_EQ(tracker.state().x(), 7.0);
  EXPECT_DOUBLE_EQ(tracker.maneuver().speed_mps, 11.0);
}

TEST(RemoteTracker, TheSuccessorIsFedFromTheFirstFixAndTracksFromTheControlPhaseOn) {
  Makers makers;
  RemoteTracker tracker(makers.learning(model::Maneuver{11.0, 0.0}),
                        makers.control(model::Maneuver{14.0, 0.0}), kFallback);
  const Eigen::Matrix3d covariance = Eigen::Vector3d(4.0, 4.0, 0.1).asDiagonal();
  tracker.initialize(model::UavState(5.0, 1.0, 0.2), covariance);
  EXPECT_EQ(makers.second->state(), makers.first->state());
  EXPECT_EQ(makers.second->covariance(), covariance);
  tracker.step(tagged);
  // Learning phase: both stepped, each with the observation of its own estimate; the first is read.
  ASSERT_EQ(makers.first->observations.size(), 1u);
  ASSERT_EQ(makers.second->observations.size(), 1u);
  EXPECT_DOUBLE_EQ(makers.first->observations[0].rssi_dbm.value(), 11.0);
  EXPECT_DOUBLE_EQ(makers.second->observations[0].rssi_dbm.value(), 14.0);
  EXPECT_EQ(&tracker.tracking(), makers.first);
  estimation::RssiModel learned;
  learned.noise_std_db = 2.5;
  tracker.start_control_phase(learned);
  EXPECT_EQ(makers.first->rssi_noise_std_db, 2.5);
  EXPECT_EQ(makers.second->rssi_noise_std_db, 2.5);
  tracker.step(tagged);
  // Control phase: the successor alone is stepped and read.
  EXPECT_EQ(makers.first->observations.size(), 1u);
  EXPECT_EQ(makers.second->observations.size(), 2u);
  EXPECT_EQ(&tracker.tracking(), makers.second);
  EXPECT_EQ(&tracker.learning_phase_estimator(), makers.first);
  EXPECT_DOUBLE_EQ(tracker.state().x(), 25.0);
  EXPECT_DOUBLE_EQ(tracker.maneuver().speed_mps, 14.0);
  // Relocation moves the tracking estimator only.
  tracker.relocate(model::UavState(-3.0, 0.0, 0.0), Eigen::Matrix3d::Identity());
  EXPECT_EQ(makers.second->initializations, 2);
  EXPECT_EQ(makers.first->initializations, 1);
  EXPECT_DOUBLE_EQ(tracker.state().x(), -3.0);
}

TEST(RemoteTracker, ResetMakesFreshEstimatorsBackInTheLearningPhase) {
  Makers makers;
  RemoteTracker tracker(makers.learning(std::nullopt), makers.control(std::nullopt), kFallback);
  tracker.start_control_phase({});
  EXPECT_EQ(&tracker.tracking(), makers.second);
  tracker.reset();
  EXPECT_EQ(makers.made, 2);
  EXPECT_EQ(&tracker.tracking(), makers.first);
  EXPECT_TRUE(makers.first->observations.empty());
}

TEST(RemoteTracker, AnEstimatorWithoutAManeuverEstimateGetsTheFallback) {
  Makers makers;
  RemoteTracker tracker(makers.learning(std::nullopt), {}, kFallback);
  tracker.step(tagged);
  EXPECT_DOUBLE_EQ(makers.first->observations[0].rssi_dbm.value(), kFallback.speed_mps);
  EXPECT_DOUBLE_EQ(tracker.maneuver().speed_mps, kFallback.speed_mps);
}

TEST(RemoteTracker, RefusesMissingOrNullEstimators) {
  EXPECT_THROW(RemoteTracker({}, {}, kFallback), InvalidArgument);
  const RemoteEstimatorMaker null_maker = [] { return std::unique_ptr<estimation::RemoteEstimator>(); };
  EXPECT_THROW(RemoteTracker(null_maker, {}, kFallback), InvalidArgument);
  Makers makers;
  EXPECT_THROW(RemoteTracker(makers.learning(std::nullopt), null_maker, kFallback), InvalidArgument);
}

}  // namespace
}  // namespace acda::control
