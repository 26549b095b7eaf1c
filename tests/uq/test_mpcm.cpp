// MPCM (Lemma 1): exactness up to degree 2 n_i - 1 per input and not beyond; the reduced mapping G'.
#include <cmath>

#include <gtest/gtest.h>

#include "acda/error.hpp"
#include "acda/uq/expectation.hpp"
#include "acda/uq/mpcm.hpp"
#include "paper_inputs.hpp"

namespace acda::uq {
namespace {

using testing::centred_normal_moment;
using testing::paper_maneuver;
using testing::uniform_moment;

double monomial_mean(const WeightedPoints& set, int a, int b) {
  return expectation([a, b](const auto& x) { return std::pow(x[0], a) * std::pow(x[1], b); }, set).mean;
}

TEST(Mpcm, IntegratesTensorMonomialsExactlyUpToDegreeTwoNMinusOnePerInput) {
  const int n_speed = 3, n_curvature = 4;
  const WeightedPoints set = MpcmBackend({{n_speed, n_curvature}}).generate(paper_maneuver());
  ASSERT_EQ(set.size(), n_speed * n_curvature);
  for (int a = 0; a <= 2 * n_speed - 1; ++a)
    for (int b = 0; b <= 2 * n_curvature - 1; ++b) {
      const double exact = uniform_moment(10.0, 15.0, a) * centred_normal_moment(0.01, b);
      // The size of v^a w^b itself (odd moments vanish): E[v^a] sigma^b E[|z|^(b + b%2)].
      const double scale =
          uniform_moment(10.0, 15.0, a) * std::pow(0.01, b) * centred_normal_moment(1.0, b + b % 2);
      EXPECT_NEAR(monomial_mean(set, a, b), exact, 1e-13 * scale) << "v^" << a << " w^" << b;
    }
}

TEST(Mpcm, IsNotExactAtDegreeTwoNInEitherInput) {
  const int n = 3;
  const WeightedPoints set = MpcmBackend({{n, n}}).generate(paper_maneuver());
  const double speed_exact = uniform_moment(10.0, 15.0, 2 * n);
  EXPECT_GT(std::abs(monomial_mean(set, 2 * n, 0) - speed_exact), 1e-6 * speed_exact);
  const double curvature_exact =
      centred_normal_moment(0.01, 2 * n);  // 15 sigma^6; 3-point Gauss gives 9 sigma^6
  EXPECT_NEAR(monomial_mean(set, 0, 2 * n), 9.0 / 15.0 * curvature_exact, 1e-13 * curvature_exact);
}

TEST(Mpcm, RejectsZeroPointsAndSizesForTheWrongNumberOfInputs) {
  EXPECT_THROW(MpcmBackend({{5, 0}}).generate(paper_maneuver()), InvalidArgument);
  EXPECT_THROW(MpcmBackend({{5, 5, 5}}).generate(paper_maneuver()), InvalidArgument);
  MpcmOptions none;
  none.default_points = 0;
  EXPECT_THROW(MpcmBackend{none}, InvalidArgument);
}

TEST(Mpcm, SummarySaysWhatWasBuilt) {
  GenerationSummary summary;
  MpcmBackend({{5, 5}}).generate(paper_maneuver(), &summary);
  EXPECT_EQ(summary.points, 25);
  EXPECT_EQ(summary.backend, "mpcm 5x5");
  EXPECT_NE(summary.report().find("uniform:10,15"), std::string::npos);
}

// The paper's test mapping g = v cos(0.3 + v w), vector-valued here with a second output.
Eigen::Vector2d paper_test_mapping(const Eigen::Ref<const Eigen::VectorXd>& x) {
  return {x[0] * std::cos(0.3 + x[0] * x[1]), x[0] * x[1]};
}

TEST(ReducedMapping, InterpolatesGAtTheGridAndSharesItsMean) {
  const TensorGaussGrid grid(paper_maneuver(), MpcmOptions{{4, 5}});
  const ReducedMapping surrogate = fit_reduced_mapping(paper_test_mapping, grid);
  const WeightedPoints& set = grid.points();
  for (Eigen::Index j = 0; j < set.size(); ++j)
    EXPECT_LT((surrogate.evaluate(set.points.col(j)) - paper_test_mapping(set.points.col(j))).norm(), 1e-12);
  const Eigen::Vector2d quadrature_mean = expectation(paper_test_mapping, set).mean;
  EXPECT_LT((surrogate.mean() - quadrature_mean).norm(), 1e-13);
  // Var[G'] (Parseval) is the quadrature variance of G' = G at the nodes.
  const auto moments_on_grid = moments(paper_test_mapping, set);
  EXPECT_NEAR(surrogate.variance()[0], moments_on_grid.covariance(0, 0), 1e-12);
  EXPECT_NEAR(surrogate.variance()[1], moments_on_grid.covariance(1, 1), 1e-16);
}

TEST(ReducedMapping, IsGItselfForAPolynomialOfDegreeBelowNPerInput) {
  auto polynomial = [](const auto& x) { return 1.0 + 2.0 * x[0] - x[0] * x[0] * x[1] + 3.0 * x[1] * x[1]; };
  const TensorGaussGrid grid(paper_maneuver(), MpcmOptions{{3, 3}});
  const ReducedMapping surrogate = fit_reduced_mapping(polynomial, grid);
  for (Eigen::Vector2d x : {Eigen::Vector2d(11.0, 0.02), Eigen::Vector2d(14.5, -0.03)})
    EXPECT_NEAR(surrogate.evaluate(x)[0], polynomial(x), 1e-11);
  // Exact variance of the polynomial from moments: v ~ U[10, 15], w ~ N(0, s^2).
  const double s = 0.01;
  auto ev = [](int a) { return testing::uniform_moment(10.0, 15.0, a); };
  const double mean = 1.0 + 2.0 * ev(1) + 3.0 * s * s;
  // E[g^2] term by term (odd powers of w vanish).
  const double second = 1.0 + 4.0 * ev(2) + 9.0 * 3.0 * s * s * s * s + 4.0 * ev(1) + 6.0 * s * s +
                        12.0 * ev(1) * s * s + ev(4) * s * s;
  EXPECT_NEAR(surrogate.mean()[0], mean, 1e-12);
  EXPECT_NEAR(surrogate.variance()[0], second - mean * mean, 1e-9);
}

}  // namespace
}  // namespace acda::uq
