// The registry of remote estimators: Table I's rows by name, a user's estimator run beside the library's on
// the same realisations.
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "acda/sim/estimation_study.hpp"

namespace acda::sim {
namespace {

using estimation::MeasurementMode;

/// A user's estimator: the remote held where it was first estimated (the worst sensible estimate).
class FrozenEstimator final : public estimation::RemoteEstimator {
 public:
  std::string name() const override { return "frozen"; }
  void initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance) override {
    mean_ = mean;
    covariance_ = covariance;
  }
  void step(const estimation::RemoteObservation&) override {}
  model::UavState state() const override { return mean_; }
  Eigen::Matrix3d covariance() const override { return covariance_; }
  std::string report() const override { return "steps: ignored"; }

 private:
  model::UavState mean_ = model::UavState::Zero();
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Identity();
};

TEST(RemoteEstimatorRegistry, HoldsTableOnesEstimatorsWithTheirModes) {
  for (const std::string& name : table1_estimators())
    EXPECT_TRUE(remote_estimator_registry().contains(name)) << name;
  // Raw GPS has one row (gps), every other remote estimator three, the local filter two.
  EXPECT_EQ(estimation_rows().size(), 6u * 3u + 1u + 2u);
  EXPECT_EQ(estimation_rows().back().estimator, kLocalFilterLabel);
}

TEST(RemoteEstimatorRegistry, AnUnknownOrRepeatedEstimatorIsRefusedByItsPlace) {
  EstimationStudyOptions options;
  options.remote_estimators = {"imm", "kalman-smoother"};
  try {
    options.validate();
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "estimation.remote_estimators[1]");
    EXPECT_NE(std::string(error.what()).find("must be one of mpcm-ukf paper"), std::string::npos);
  }
  options.remote_estimators = {"imm", "imm"};
  EXPECT_THROW(options.validate(), InvalidArgument);
}

TEST(RemoteEstimatorRegistry, AUsersEstimatorRunsInTableOneBesideTheLibrarys) {
  remote_estimator_registry().add(
      "frozen", "the first estimate, held",
      {[](const RemoteEstimatorRequest&) { return std::make_unique<FrozenEstimator>(); },
       {MeasurementMode::kGps}});
  EstimationStudyOptions options;
  options.realizations = 2;
  options.jobs = 1;
  options.remote_estimators = {"raw gps", "frozen"};
  const EstimationStudyResult result = run_estimation_study(Scenario{}, options);
  ASSERT_EQ(result.rows.size(), 4u);  // raw gps, frozen, the local filter with and without GPS
  const EstimationRow& frozen = result.row({"frozen", MeasurementMode::kGps});
  const EstimationRow& raw = result.row({"raw gps", MeasurementMode::kGps});
  // The remote flies 10-15 m/s for 44 s: an estimate held at the start is off by hundreds of metres on
  // average, raw GPS (1 m per axis) by about 1.25 m.
  EXPECT_GT(frozen.error_m.mean, 50.0);
  EXPECT_LT(raw.error_m.mean, 3.0);
}

/// An estimator whose numeric trouble it does not recover: its x turns NaN after its third step.
class FailingEstimator final : public estimation::RemoteEstimator {
 public:
  std::string name() const override { return "failing"; }
  void initialize(const model::UavState& mean, const Eigen::Matrix3d&) override {
    mean_ = mean;
    steps_ = 0;
  }
  void step(const estimation::RemoteObservation&) override {
    if (++steps_ == 3)
      mean_.x() = std::nan("");
  }
  model::UavState state() const override { return mean_; }
  Eigen::Matrix3d covariance() const override { return Eigen::Matrix3d::Identity(); }
  std::string report() const override { return ""; }

 private:
  model::UavState mean_ = model::UavState::Zero();
  int steps_ = 0;
};

// A non-finite estimate never reaches Table I: the study throws, naming the seed, the step, the estimator and
// the quantity.
TEST(RemoteEstimatorRegistry, ANonFiniteEstimateThrowsNamingSeedStepEstimatorAndQuantity) {
  remote_estimator_registry().add(
      "failing", "NaN after three steps",
      {[](const RemoteEstimatorRequest&) { return std::make_unique<FailingEstimator>(); },
       {MeasurementMode::kGps}});
  EstimationStudyOptions options;
  options.realizations = 1;
  options.first_seed = 7;
  options.remote_estimators = {"failing"};
  try {
    run_estimation_study(Scenario{}, options);
    FAIL() << "no NonFiniteResult";
  } catch (const NonFiniteResult& e) {
    EXPECT_EQ(std::string(e.what()), "seed 7, step 3: failing estimate x_m = nan: not a finite number");
  }
}

// The remote's mobility must have a spread for the estimators: refused under the scenario's key.
TEST(RemoteEstimatorRegistry, ARemoteWithoutACurvatureSpreadIsRefusedUnderItsKey) {
  Scenario scenario;
  scenario.uavs[1].mobility.curvature_std_per_m = 0.0;
  EstimationStudyOptions options;
  options.realizations = 1;
  try {
    run_estimation_study(scenario, options);
    FAIL() << "no InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "uav2.mobility.curvature_std_per_m");
    EXPECT_NE(std::string(e.what()).find("needs a spread"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace acda::sim
