// A maneuver pdf other than the paper's flows from the scenario to everything that integrates over a new
// maneuver: the learned controller's remote estimator and value function take the beta's Gauss nodes.
#include <algorithm>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "acda/control/value_function.hpp"
#include "acda/estimation/switching_estimator.hpp"
#include "acda/studies/control_settings.hpp"
#include "acda/uq/distributions.hpp"
#include "acda/uq/gauss_rule.hpp"

namespace acda::studies {
namespace {

/// The distinct values of row `row` of `points`, increasing.
std::vector<double> distinct(const Eigen::MatrixXd& points, Eigen::Index row) {
  std::vector<double> values;
  for (Eigen::Index j = 0; j < points.cols(); ++j)
    values.push_back(points(row, j));
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

TEST(MobilitySeam, ABetaSpeedOfTheRemoteGivesTheEstimatorAndTheValueFunctionTheBetasGaussNodes) {
  const auto beta = std::make_shared<uq::Beta>(2.0, 5.0, 20.0, 30.0);
  sim::Scenario scenario;
  scenario.uavs[1].mobility.speed_pdf = beta;  // UAV 1's remote
  ControlSettings settings;                    // MPCM 3 x 3
  const control::LearnedControllerOptions options =
      learned_options(settings, scenario, 0, estimation::MeasurementMode::kFused);
  const uq::GaussRule rule = uq::gauss_rule(*beta, 3);
  const std::vector<double> nodes(rule.nodes.data(), rule.nodes.data() + rule.size());

  const estimation::RandomSwitchingEstimator estimator(options.remote_estimator);
  const std::vector<double> estimator_speeds = distinct(estimator.new_maneuver_points().points, 0);
  ASSERT_EQ(estimator_speeds.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(estimator_speeds[i], nodes[i], 1e-12);

  const control::LookAheadValueFunction value(options.value, learning::RssiModel{},
                                              options.remote_estimator.mobility);
  const std::vector<double> value_speeds = distinct(value.new_maneuver_points().points, 0);
  ASSERT_EQ(value_speeds.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(value_speeds[i], nodes[i], 1e-12);
  // The curvature stays the scenario's normal: its 3-point Gauss-Hermite nodes are 0 and +- sqrt(3) sigma.
  const std::vector<double> curvatures = distinct(estimator.new_maneuver_points().points, 1);
  ASSERT_EQ(curvatures.size(), 3u);
  EXPECT_NEAR(curvatures[2], std::sqrt(3.0) * 0.01, 1e-12);
}

}  // namespace
}  // namespace acda::studies
