// The local UAV's filter: NEES consistency over many seeds (chi-square bounds), headings crossing +-pi, and
// GPS gaps. Truth is generated here from acda::model with process noise drawn from the filter's own Q.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Dense>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/random/normal_distribution.hpp>

#include "acda/estimation/local_filter.hpp"
#include "acda/model/angles.hpp"

namespace acda::estimation {
namespace {

Eigen::Vector3d draw(const Eigen::Matrix3d& covariance, Rng& rng) {
  boost::random::normal_distribution<double> normal;
  const Eigen::Matrix3d lower = covariance.llt().matrixL();
  // drawn in a fixed order: the last component first, as GCC evaluated these constructor arguments
  // (their order is unspecified, and clang evaluates the first first)
  const double z = normal(rng);
  const double y = normal(rng);
  const double x = normal(rng);
  return lower * Eigen::Vector3d(x, y, z);
}

TEST(LocalFilter, NeesWithinChiSquareBoundsAtEveryStep) {
  constexpr int kSeeds = 300;
  constexpr int kSteps = 40;
  LocalFilterOptions options;
  options.process_noise = {0.3, 0.02};
  const Eigen::Matrix3d q = options.process_noise.covariance();
  const Eigen::Matrix3d p0 = Eigen::Vector3d(1.0, 1.0, 0.05).asDiagonal();
  const model::MobilityModel mobility;
  std::vector<double> nees_sum(kSteps, 0.0);
  for (int seed = 0; seed < kSeeds; ++seed) {
    Rng rng = make_stream(static_cast<std::uint64_t>(seed), 7);
    boost::random::normal_distribution<double> normal;
    const model::ManeuverSchedule schedule = model::sample_maneuver_schedule(mobility, kSteps, 1.0, rng);
    model::UavState truth(0.0, 0.0, 3.0);
    LocalUavFilter filter(options);
    filter.initialize(truth + draw(p0, rng), p0);
    for (int k = 0; k < kSteps; ++k) {
      const model::Maneuver& maneuver = schedule.maneuvers[static_cast<std::size_t>(k)];
      truth = model::step_smooth_turn(truth, maneuver, 1.0) + draw(q, rng);
      truth[2] = model::wrap_angle(truth[2]);
      // drawn in a fixed order: the last component first, as GCC evaluated these constructor arguments
      // (their order is unspecified, and clang evaluates the first first)
      const double noise_y = normal(rng);
      const double noise_x = normal(rng);
      const Eigen::Vector2d gps = truth.head<2>() + Eigen::Vector2d(noise_x, noise_y);
      filter.step(maneuver, gps);
      Eigen::Vector3d error = filter.state() - truth;
      error[2] = model::wrap_angle(error[2]);
      nees_sum[static_cast<std::size_t>(k)] += error.dot(filter.covariance().ldlt().solve(error));
    }
  }
  // sum over seeds of NEES ~ chi2(3 S) at each step for a consistent filter; Bonferroni over the steps.
  const boost::math::chi_squared chi2(3.0 * kSeeds);
  const double tail = 0.001 / (2.0 * kSteps);
  const double lower = boost::math::quantile(chi2, tail) / kSeeds;
  const double upper = boost::math::quantile(boost::math::complement(chi2, tail)) / kSeeds;
  for (int k = 0; k < kSteps; ++k) {
    const double nees = nees_sum[static_cast<std::size_t>(k)] / kSeeds;
    EXPECT_GT(nees, lower) << "step " << k;
    EXPECT_LT(nees, upper) << "step " << k;
  }
}

TEST(LocalFilter, HeadingCrossingPiManyTimesIsTrackedWithoutAJump) {
  const model::Maneuver circling{12.0, 0.05};  // 0.6 rad/s: about 10 crossings of +-pi in 100 s
  Rng rng = make_stream(11, 0);
  boost::random::normal_distribution<double> normal;
  model::UavState truth(0.0, 0.0, 3.0);
  LocalUavFilter filter;
  filter.initialize(truth, Eigen::Vector3d(1.0, 1.0, 0.01).asDiagonal());
  int crossings = 0;
  double previous_estimate = filter.state()[2];
  for (int k = 0; k < 100; ++k) {
    const model::UavState next = model::step_smooth_turn(truth, circling, 1.0);
    crossings += (next[2] < truth[2]) ? 1 : 0;
    truth = next;
    // drawn in a fixed order: the last component first, as GCC evaluated these constructor arguments
    // (their order is unspecified, and clang evaluates the first first)
    const double noise_y = normal(rng);
    const double noise_x = normal(rng);
    filter.step(circling, Eigen::Vector2d(truth.head<2>() + Eigen::Vector2d(noise_x, noise_y)));
    const double heading = filter.state()[2];
    EXPECT_LT(std::abs(model::angle_difference(heading, truth[2])), 0.1) << "step " << k;
    EXPECT_LT(std::abs(model::angle_difference(heading, previous_estimate) - 0.6), 0.1) << "step " << k;
    EXPECT_LE(heading, model::kPi);
    EXPECT_GT(heading, -model::kPi);
    previous_estimate = heading;
  }
  EXPECT_GE(crossings, 9);
}

TEST(LocalFilter, LongGpsGapIsPredictOnlyAndCounted) {
  const model::Maneuver straight{12.0, 0.0};
  LocalUavFilter filter;
  model::UavState truth(0.0, 0.0, 0.0);
  filter.initialize(truth, Eigen::Matrix3d::Identity());
  for (int k = 0; k < 60; ++k) {
    truth = model::step_smooth_turn(truth, straight, 1.0);
    const bool denied = k >= 10 && k < 50;
    filter.step(straight, denied ? std::nullopt : std::optional<Eigen::Vector2d>(truth.head<2>()));
    EXPECT_TRUE(filter.state().allFinite());
    if (k == 49) {
      EXPECT_GT(filter.covariance().trace(), 3.0);  // grew through the gap
    }
  }
  const LocalFilterSummary summary = filter.summary();
  EXPECT_EQ(summary.steps, 60);
  EXPECT_EQ(summary.predict_only_steps, 40);
  EXPECT_EQ(summary.ukf.updates, 20);
  EXPECT_LT((filter.state() - truth).head<2>().norm(), 1.0);
  EXPECT_NE(summary.report().find("predict-only steps (no GPS): 40"), std::string::npos);
}

}  // namespace
}  // namespace acda::estimation
