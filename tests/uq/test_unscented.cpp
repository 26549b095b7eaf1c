// The unscented transform: exact mean of any quadratic of Gaussian inputs, exact variance of a quadratic
// of one Gaussian input with Julier's kappa = 3 - n, bad options and covariances rejected.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "acda/error.hpp"
#include "acda/uq/distributions.hpp"
#include "acda/uq/expectation.hpp"
#include "acda/uq/unscented.hpp"

namespace acda::uq {
namespace {

// g(x) = c + b^T x + x^T A x for x ~ N(m, P): E[g] = c + b^T m + m^T A m + tr(A P).
TEST(Unscented, MeanOfAQuadraticOfGaussianInputsIsExact) {
  const Eigen::Vector3d m(1.0, -2.0, 0.5), b(0.3, 1.0, -2.0);
  Eigen::Matrix3d A, L;
  A << 2.0, 0.5, -1.0, 0.5, 1.0, 0.2, -1.0, 0.2, 3.0;
  L << 1.0, 0.0, 0.0, 0.4, 0.7, 0.0, -0.3, 0.2, 0.5;
  const Eigen::Matrix3d P = L * L.transpose();
  auto g = [&](const auto& x) { return 4.0 + b.dot(x) + x.dot(A * x); };
  const double exact = 4.0 + b.dot(m) + m.dot(A * m) + (A * P).trace();
  UnscentedOptions julier, julier_kappa, merwe;
  julier_kappa.kappa = 1.5;
  merwe.scheme = SigmaPointScheme::kMerwe;
  merwe.alpha = 0.5;
  for (const UnscentedOptions& options : {julier, julier_kappa, merwe}) {
    const WeightedPoints set = unscented_points(m, P, options);
    EXPECT_EQ(set.size(), 7);
    EXPECT_NEAR(expectation(g, set).mean, exact, 1e-12);
  }
}

// y = a + b x + c x^2, x ~ N(mu, s^2): Var y = (b + 2 c mu)^2 s^2 + 2 c^2 s^4.
TEST(Unscented, VarianceOfAQuadraticOfOneGaussianInputIsExact) {
  const double mu = 0.7, s = 1.3, a = 1.0, b = -2.0, c = 0.8;
  auto g = [&](const auto& x) { return a + b * x[0] + c * x[0] * x[0]; };
  const double exact = std::pow(b + 2 * c * mu, 2) * s * s + 2 * c * c * std::pow(s, 4);
  UnscentedOptions merwe;
  merwe.scheme = SigmaPointScheme::kMerwe;
  merwe.alpha =
      0.5;  // with kappa = 0, beta = 2 the centre's extra covariance weight makes it exact for any alpha
  const JointDistribution joint({std::make_shared<Normal>(mu, s)});
  for (const UnscentedOptions& options : {UnscentedOptions{}, merwe}) {
    const auto estimate = moments(g, UnscentedBackend(options).generate(joint));
    EXPECT_NEAR(estimate.covariance, exact, 1e-12 * exact);
  }
}

TEST(Unscented, MerweCovarianceWeightsDifferAtTheCentreOnly) {
  UnscentedOptions merwe;
  merwe.scheme = SigmaPointScheme::kMerwe;
  const WeightedPoints set = unscented_points(Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity(), merwe);
  ASSERT_EQ(set.covariance_weights.size(), 5);
  EXPECT_NEAR(set.covariance_weights[0] - set.weights[0], 1.0 - merwe.alpha * merwe.alpha + merwe.beta, 1e-9);
  EXPECT_EQ(set.covariance_weights.tail(4), set.weights.tail(4));
  EXPECT_NEAR(set.weights.sum(), 1.0, 1e-9);
}

TEST(Unscented, RejectsBadOptionsAndCovariances) {
  UnscentedOptions bad_kappa;
  bad_kappa.kappa = -2.0;  // n + kappa = 0 for n = 2
  EXPECT_THROW(unscented_points(Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity(), bad_kappa),
               InvalidArgument);
  UnscentedOptions bad_alpha;
  bad_alpha.alpha = 0.0;
  EXPECT_THROW(bad_alpha.validate(2), InvalidArgument);
  Eigen::Matrix2d indefinite;
  indefinite << 1.0, 2.0, 2.0, 1.0;
  EXPECT_THROW(unscented_points(Eigen::Vector2d(0, 0), indefinite), InvalidArgument);
  EXPECT_THROW(unscented_points(Eigen::Vector2d(0, 0), Eigen::Matrix3d::Identity()), InvalidArgument);
}

}  // namespace
}  // namespace acda::uq
