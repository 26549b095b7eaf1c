// The helpers over a weighted point set: vector means, covariances, evaluation counts, empty sets.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "acda/error.hpp"
#include "acda/uq/batch_math.hpp"
#include "acda/uq/expectation.hpp"
#include "acda/uq/monte_carlo.hpp"
#include "acda/uq/mpcm.hpp"
#include "paper_inputs.hpp"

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

// The paper's test mapping g = v cos(0.3 + v w), per point (glibc cos) and as a batch (batch_cos).
double per_point_mapping(const Eigen::Ref<const Eigen::VectorXd>& x) {
  return x[0] * std::cos(0.3 + x[0] * x[1]);
}
struct BatchTestMapping {
  using Value = double;
  mutable int calls = 0;
  mutable Eigen::Index evaluated = 0;
  void operator()(const Eigen::Ref<const Eigen::MatrixXd>& x, BatchValues<double> y) const {
    ++calls;
    evaluated += x.cols();
    EXPECT_LE(x.cols(), 128);
    y.array() = 0.3 + x.row(0).array() * x.row(1).array();
    batch_cos(y.data(), y.data(), y.size());
    y.array() *= x.row(0).array();
  }
};
static_assert(BatchMapping<BatchTestMapping>);
static_assert(!BatchMapping<decltype(&per_point_mapping)>);

// Each batch value is within 3 eps |y_j| of the per-point one (2 ULP between SLEEF's and glibc's cos, one
// rounding of the product); the two sums of n terms, in different orders, add (n - 1) eps sum |w_j y_j| each.
double batch_tolerance(const WeightedPoints& set) {
  double magnitude = 0.0;
  for (Eigen::Index j = 0; j < set.size(); ++j)
    magnitude += std::abs(set.weights[j] * per_point_mapping(set.points.col(j)));
  return (3.0 + 2.0 * static_cast<double>(set.size() - 1)) * std::numeric_limits<double>::epsilon() *
         magnitude;
}

TEST(Expectation, ABatchMappingEqualsItsPerPointFormOnAnyBackend) {
  const JointDistribution joint = testing::paper_maneuver();
  for (const WeightedPoints& set :
       {MpcmBackend({{5, 5}}).generate(joint), MonteCarloBackend({1000, 3}).generate(joint)}) {
    SCOPED_TRACE(set.size());
    const BatchTestMapping batch_mapping;
    const auto batch = expectation(batch_mapping, set);
    const auto point = expectation(per_point_mapping, set);
    EXPECT_EQ(batch.evaluations, set.size());
    EXPECT_EQ(batch_mapping.evaluated, set.size());
    EXPECT_EQ(batch_mapping.calls, (set.size() + 127) / 128);
    EXPECT_NEAR(batch.mean, point.mean, batch_tolerance(set));
    const auto batch_moments = moments(batch_mapping, set);
    const auto point_moments = moments(per_point_mapping, set);
    EXPECT_NEAR(batch_moments.mean, point_moments.mean, batch_tolerance(set));
    EXPECT_NEAR(batch_moments.covariance, point_moments.covariance, 1e-12 * point_moments.covariance);
    EXPECT_EQ(batch_moments.standard_error.has_value(), set.independent_draws);
    if (set.independent_draws) {
      EXPECT_NEAR(*batch_moments.standard_error, *point_moments.standard_error,
                  1e-12 * *point_moments.standard_error);
    }
  }
}

TEST(Expectation, AVectorBatchMappingFromALambdaEqualsItsPerPointForm) {
  const WeightedPoints set = MpcmBackend({{4, 3}}).generate(testing::paper_maneuver());
  auto per_point = [](const auto& x) -> Eigen::Vector2d { return {x[0] * x[1], x[0] + 2.0 * x[1]}; };
  const auto batch = uq::batch<Eigen::Vector2d>([](const auto& x, auto y) {
    y.row(0) = x.row(0).cwiseProduct(x.row(1));
    y.row(1) = x.row(0) + 2.0 * x.row(1);
  });
  EXPECT_TRUE(expectation(batch, set).mean.isApprox(expectation(per_point, set).mean, 1e-14));
  const auto a = moments(batch, set), b = moments(per_point, set);
  EXPECT_TRUE(a.mean.isApprox(b.mean, 1e-14));
  EXPECT_TRUE(a.covariance.isApprox(b.covariance, 1e-12));
  const TensorGaussGrid grid(testing::paper_maneuver(), MpcmOptions{{4, 3}});
  EXPECT_TRUE(fit_reduced_mapping(batch, grid)
                  .coefficients()
                  .isApprox(fit_reduced_mapping(per_point, grid).coefficients(), 1e-12));
}

}  // namespace
}  // namespace acda::uq
