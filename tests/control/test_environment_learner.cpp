// The environment learner: on which steps the fitter is fed, what it refuses, and the estimators' form of
// the learned model.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "acda/control/environment_learner.hpp"
#include "acda/error.hpp"

namespace acda::control {
namespace {

/// A fitter that counts its fits and moves theta_env by 0.01 rad on each.
class CountingFitter final : public learning::EnvironmentFitter {
 public:
  explicit CountingFitter(const learning::FitSetup& setup = {}) : EnvironmentFitter(setup, 3, 3) {}
  std::string name() const override { return "counting"; }

 private:
  void fit(std::span<const learning::PreparedSample>, Eigen::Vector3d& estimate,
           learning::FitSummary& summary) override {
    estimate.z() += 0.01;
    summary.termination = learning::FitTermination::converged;
  }
};

const Eigen::Vector2d kOwn(0.0, 0.0), kRemote(50.0, 10.0);

TEST(EnvironmentLearner, FitsInTheLearningPhaseAndWithBothFixesOnlyWhenAskedTo) {
  const EnvironmentLearner paper(std::make_unique<CountingFitter>(), {true, false});
  EXPECT_TRUE(paper.fits_on(true, false));
  EXPECT_FALSE(paper.fits_on(false, true));
  const EnvironmentLearner keeps(std::make_unique<CountingFitter>(), {true, true});
  EXPECT_TRUE(keeps.fits_on(false, true));
  EXPECT_FALSE(keeps.fits_on(false, false));
  const EnvironmentLearner frozen(std::make_unique<CountingFitter>(), {false, true});
  EXPECT_FALSE(frozen.fits_on(true, true));
}

TEST(EnvironmentLearner, FeedsFiniteRssiOnItsStepsAndForgetsOnReset) {
  EnvironmentLearner learner(std::make_unique<CountingFitter>(), {true, false});
  const double shift0 = learner.parameters().environment_shift_rad;
  for (int k = 0; k < 3; ++k)
    learner.observe(true, true, kOwn, kRemote, 0.1, -50.0 - k);
  EXPECT_EQ(learner.fitter().totals().samples, 3);
  EXPECT_EQ(learner.fitter().totals().fits, 1);
  EXPECT_NEAR(learner.parameters().environment_shift_rad, shift0 + 0.01, 1e-12);
  EXPECT_EQ(learner.observe(true, true, kOwn, kRemote, 0.1, NAN),
            learning::FitTermination::waiting_for_samples);
  EXPECT_EQ(learner.observe(false, true, kOwn, kRemote, 0.1, -50.0),
            learning::FitTermination::waiting_for_samples);
  EXPECT_EQ(learner.fitter().totals().samples, 3);  // neither was fed
  learner.reset();
  EXPECT_EQ(learner.fitter().totals().samples, 0);
  EXPECT_EQ(learner.parameters().environment_shift_rad, shift0);
}

TEST(EnvironmentLearner, TheEstimatorsModelHasTheLearnedOwnAntennaAndTheRemoteOnItsOptimum) {
  learning::FitSetup setup;
  setup.initial_guess.gain_max_dbi = 9.0;
  setup.initial_guess.gain_min_dbi = -12.0;
  setup.initial_guess.environment_shift_rad = 0.3;
  setup.model.remote_model = learning::RemoteAntennaModel::same_type;
  setup.model.remote_antenna.environment_shift_rad = 0.7;
  const EnvironmentLearner learner(std::make_unique<CountingFitter>(setup), {true, false});
  const learning::EnvironmentParameters& p = learner.parameters();
  const estimation::RssiModel rssi = learner.estimator_model(2.5);
  EXPECT_EQ(rssi.noise_std_db, 2.5);
  EXPECT_EQ(rssi.local_antenna.environment_shift_rad, p.environment_shift_rad);
  EXPECT_EQ(rssi.local_antenna.pattern.gain_max_dbi, p.gain_max_dbi);
  EXPECT_EQ(rssi.remote_antenna.environment_shift_rad, 0.0);
  EXPECT_EQ(rssi.remote_antenna.pattern.gain_max_dbi, p.gain_max_dbi);  // same type: the learned pattern
  EXPECT_EQ(rssi.remote_antenna.pattern.gain_min_dbi, p.gain_min_dbi);
}

TEST(EnvironmentLearner, RefusesANullFitter) {
  EXPECT_THROW(EnvironmentLearner(nullptr, {}), InvalidArgument);
}

}  // namespace
}  // namespace acda::control
