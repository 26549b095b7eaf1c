// Monte Carlo: seeded, unbiased, error ~ 1/sqrt(M), with tolerances from its own standard error.
#include <cmath>

#include <gtest/gtest.h>

#include "acda/error.hpp"
#include "acda/uq/expectation.hpp"
#include "acda/uq/monte_carlo.hpp"
#include "paper_inputs.hpp"

namespace acda::uq {
namespace {

// E[v^2 + 100 w] = E[v^2] for the paper's maneuver, exactly.
double quadratic(const Eigen::Ref<const Eigen::VectorXd>& x) {
  return x[0] * x[0] + 100.0 * x[1];
}
const double kExact = testing::uniform_moment(10.0, 15.0, 2);

TEST(MonteCarlo, IsReproducibleFromItsSeed) {
  const JointDistribution joint = testing::paper_maneuver();
  const WeightedPoints a = MonteCarloBackend({500, 7}).generate(joint),
                       b = MonteCarloBackend({500, 7}).generate(joint);
  const WeightedPoints c = MonteCarloBackend({500, 8}).generate(joint);
  EXPECT_EQ(a.points, b.points);
  EXPECT_NE(a.points, c.points);
  EXPECT_TRUE(a.independent_draws);
}

TEST(MonteCarlo, ErrorShrinksAsOneOverSquareRootOfM) {
  // Over many seeds, the root-mean-square error at M and 16 M must be close to their standard errors
  // (and so in ratio close to 4). Tolerances: the RMS over S seeds has relative spread ~ 1/sqrt(2 S).
  const JointDistribution joint = testing::paper_maneuver();
  const int seeds = 200;
  double rms_error[2] = {0.0, 0.0}, mean_standard_error[2] = {0.0, 0.0};
  const Eigen::Index sizes[2] = {100, 1600};
  for (int s = 0; s < 2; ++s)
    for (int seed = 0; seed < seeds; ++seed) {
      const auto estimate =
          moments(quadratic, MonteCarloBackend({sizes[s], std::uint64_t(seed)}).generate(joint));
      rms_error[s] += std::pow(estimate.mean - kExact, 2) / seeds;
      mean_standard_error[s] += *estimate.standard_error / seeds;
    }
  for (double& e : rms_error)
    e = std::sqrt(e);
  const double spread = 4.0 / std::sqrt(2.0 * seeds);  // four standard deviations of an RMS estimate
  for (int s = 0; s < 2; ++s)
    EXPECT_NEAR(rms_error[s] / mean_standard_error[s], 1.0, spread) << "M = " << sizes[s];
  EXPECT_NEAR(rms_error[0] / rms_error[1], 4.0, 4.0 * 2.0 * spread);
  // The standard error itself follows 1/sqrt(M) closely (it is an average of many).
  EXPECT_NEAR(mean_standard_error[0] / mean_standard_error[1], 4.0, 0.1);
}

TEST(MonteCarlo, DrawsEachFamilyWithItsMoments) {
  const JointDistribution joint({std::make_shared<Exponential>(2.0), std::make_shared<Beta>(2.0, 3.0),
                                 std::make_shared<TruncatedNormal>(0.0, 1.0, 0.0, 1e300)});
  const WeightedPoints set = MonteCarloBackend({200000, 3}).generate(joint);
  const auto estimate = moments([](const auto& x) -> Eigen::Vector3d { return x; }, set);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(estimate.mean[i], joint.marginal(i).mean(), 5.0 * (*estimate.standard_error)[i])
        << "input " << i;
    // Relative standard error of a sample variance: sqrt((kurtosis - 1) / M) <= sqrt(8 / M) = 0.0063 here
    // (the exponential's kurtosis 9 is the largest): five of them.
    EXPECT_NEAR(estimate.covariance(i, i), joint.marginal(i).variance(), 0.032 * joint.marginal(i).variance())
        << i;
  }
}

TEST(MonteCarlo, RejectsZeroSamples) {
  EXPECT_THROW(MonteCarloBackend({0, 1}), InvalidArgument);
}

}  // namespace
}  // namespace acda::uq
