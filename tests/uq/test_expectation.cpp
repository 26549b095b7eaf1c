// The helpers over a weighted point set: vector means, covariances, evaluation counts, empty sets.
#include <cmath>

#include <gtest/gtest.h>

#include "acda/error.hpp"
#include "acda/uq/expectation.hpp"

namespace acda::uq {
namespace {

WeightedPoints three_points() {
  WeightedPoints set;
  set.points.resize(2, 3);
  set.points << 0.0, 1.0, 2.0, 1.0, -1.0, 3.0;
  set.weights = Eigen::Vector3d(0.25, 0.5, 0.25);
  return set;
}

TEST(Expectation, MeanAndCovarianceOfAVectorFunctionAndItsEvaluations) {
  int calls = 0;
  auto g = [&calls](const auto& x) -> Eigen::Vector2d {
    ++calls;
    return {x[0] + x[1], 2.0 * x[0]};
  };
  // values: (1, 0), (0, 2), (5, 4); mean (1.5, 2); deviations (-0.5, -2), (-1.5, 0), (3.5, 2).
  const auto estimate = moments(g, three_points());
  EXPECT_EQ(estimate.evaluations, 3);
  EXPECT_EQ(calls, 3);
  EXPECT_TRUE(estimate.mean.isApprox(Eigen::Vector2d(1.5, 2.0)));
  Eigen::Matrix2d expected;
  expected << 0.25 * 0.25 + 0.5 * 2.25 + 0.25 * 12.25, 0.25 * 1.0 + 0.25 * 7.0, 0.25 * 1.0 + 0.25 * 7.0,
      0.25 * 4.0 + 0.25 * 4.0;
  EXPECT_TRUE(estimate.covariance.isApprox(expected));
  EXPECT_FALSE(estimate.standard_error.has_value());
  EXPECT_EQ(expectation(g, three_points()).evaluations, 3);
}

TEST(Expectation, StandardErrorOfEqualWeightDrawsIsSampleStdOverRootM) {
  WeightedPoints draws;
  draws.points.resize(1, 4);
  draws.points << 1.0, 2.0, 3.0, 6.0;
  draws.weights = Eigen::Vector4d::Constant(0.25);
  draws.independent_draws = true;
  const auto estimate = moments([](const auto& x) { return x[0]; }, draws);
  // mean 3; squared deviations 4, 1, 0, 9; sample variance 14 / 3; standard error sqrt(14 / 3 / 4).
  EXPECT_NEAR(*estimate.standard_error, std::sqrt(14.0 / 3.0 / 4.0), 1e-15);
}

TEST(Expectation, RejectsAnEmptySet) {
  EXPECT_THROW(expectation([](const auto& x) { return x[0]; }, WeightedPoints{}), InvalidArgument);
}

}  // namespace
}  // namespace acda::uq
