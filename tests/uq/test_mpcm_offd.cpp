// MPCM-OFFD: the design's resolution, agreement with full MPCM within the interaction order, and the
// aliasing beyond it.
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "acda/uq/distributions.hpp"
#include "acda/uq/expectation.hpp"
#include "acda/uq/mpcm.hpp"
#include "acda/uq/mpcm_offd.hpp"

namespace acda::uq {
namespace {

JointDistribution mixed_inputs(int count) {
  std::vector<std::shared_ptr<const Distribution>> marginals;
  for (int i = 0; i < count; ++i) {
    if (i % 3 == 0)
      marginals.push_back(std::make_shared<Uniform>(10.0, 15.0));
    if (i % 3 == 1)
      marginals.push_back(std::make_shared<Normal>(0.5, 0.2));
    if (i % 3 == 2)
      marginals.push_back(std::make_shared<Beta>(2.0, 5.0));
  }
  return JointDistribution(marginals);
}

// Every product of up to 2 tau columns of a resolution 2 tau + 1 design sums to zero over the runs.
void expect_orthogonal_interactions(const TwoLevelDesign& design, int tau) {
  const Eigen::Index m = design.levels.cols();
  std::vector<int> chosen;
  std::function<void(Eigen::Index)> visit = [&](Eigen::Index from) {
    if (!chosen.empty()) {
      Eigen::VectorXi product = Eigen::VectorXi::Ones(design.levels.rows());
      for (int c : chosen)
        product = product.cwiseProduct(design.levels.col(c));
      EXPECT_EQ(product.sum(), 0) << "an interaction of " << chosen.size()
                                  << " factors is aliased with the mean";
    }
    if (static_cast<int>(chosen.size()) == 2 * tau)
      return;
    for (Eigen::Index c = from; c < m; ++c) {
      chosen.push_back(static_cast<int>(c));
      visit(c + 1);
      chosen.pop_back();
    }
  };
  visit(0);
}

TEST(FractionalFactorialDesign, HasTheRunsAndResolutionOfPaperNotes) {
  const TwoLevelDesign three = fractional_factorial_design(3, 1);  // 2^(3-1), I = ABC
  EXPECT_FALSE(three.full);
  EXPECT_EQ(three.levels.rows(), 4);
  expect_orthogonal_interactions(three, 1);
  const TwoLevelDesign seven = fractional_factorial_design(7, 1);  // ceil(log2 8) = 3: 8 runs
  EXPECT_EQ(seven.levels.rows(), 8);
  expect_orthogonal_interactions(seven, 1);
  const TwoLevelDesign six = fractional_factorial_design(6, 2);  // 22 terms: at least 32 runs, resolution V
  EXPECT_GE(six.levels.rows(), 32);
  EXPECT_LT(six.levels.rows(), 64);
  expect_orthogonal_interactions(six, 2);
}

TEST(FractionalFactorialDesign, FallsBackToTheFullDesign) {
  EXPECT_TRUE(fractional_factorial_design(2, 1).full);  // m < 3
  EXPECT_EQ(fractional_factorial_design(2, 1).levels.rows(), 4);
  EXPECT_TRUE(fractional_factorial_design(4, 2).full);  // tau > ceil(m/2) - 1
  EXPECT_EQ(fractional_factorial_design(4, 2).levels.rows(), 16);
}

TEST(MpcmOffd, EqualsFullMpcmOnFunctionsWithinItsInteractionOrder) {
  const JointDistribution joint = mixed_inputs(6);
  const WeightedPoints full = MpcmBackend({{2, 2, 2, 2, 2, 2}}).generate(joint);
  // Main effects of degree <= 3 per input: within order 1.
  auto additive = [](const auto& x) {
    return std::pow(x[0], 3) - 2.0 * x[1] * x[1] + x[2] + 0.5 * std::pow(x[3], 3) + x[4] * x[4] - x[5];
  };
  const WeightedPoints order_one = MpcmOffdBackend({1}).generate(joint);
  EXPECT_LT(order_one.size(), full.size());
  EXPECT_NEAR(expectation(additive, order_one).mean, expectation(additive, full).mean, 1e-10);
  // Two-input interactions: within order 2.
  auto pairwise = [&](const auto& x) {
    return additive(x) + x[0] * x[1] * x[1] - 3.0 * x[2] * x[5] + x[3] * x[4];
  };
  const WeightedPoints order_two = MpcmOffdBackend({2}).generate(joint);
  EXPECT_LT(order_two.size(), full.size());
  EXPECT_NEAR(expectation(pairwise, order_two).mean, expectation(pairwise, full).mean, 1e-10);
  EXPECT_NEAR(order_two.weights.sum(), 1.0, 1e-14);
}

TEST(MpcmOffd, IsNotExactBeyondItsOrder) {
  // Three symmetric inputs, I = ABC: the three-way interaction is aliased with the mean.
  const JointDistribution joint({std::make_shared<Normal>(0.0, 1.0), std::make_shared<Normal>(0.0, 1.0),
                                 std::make_shared<Normal>(0.0, 1.0)});
  auto three_way = [](const auto& x) { return x[0] * x[1] * x[2]; };  // exact mean 0
  EXPECT_NEAR(std::abs(expectation(three_way, MpcmOffdBackend({1}).generate(joint)).mean), 1.0, 1e-12);
  EXPECT_NEAR(expectation(three_way, MpcmBackend({{2, 2, 2}}).generate(joint)).mean, 0.0, 1e-15);
}

}  // namespace
}  // namespace acda::uq
