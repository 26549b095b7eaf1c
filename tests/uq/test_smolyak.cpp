// Smolyak sparse grids on Gauss rules: exact on the monomials its combination covers, not beyond.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "acda/error.hpp"
#include "acda/uq/distributions.hpp"
#include "acda/uq/expectation.hpp"
#include "acda/uq/smolyak.hpp"

namespace acda::uq {
namespace {

// Three inputs with closed-form moments: U[-1, 1], N(0, 1), Exp(1).
JointDistribution three_inputs() {
  return JointDistribution({std::make_shared<Uniform>(-1.0, 1.0), std::make_shared<Normal>(0.0, 1.0),
                            std::make_shared<Exponential>(1.0)});
}
double moment(int input, int k) {
  auto factorial = [](int n) { return std::tgamma(n + 1.0); };
  if (input == 0)
    return k % 2 ? 0.0 : 1.0 / (k + 1);
  if (input == 1) {
    double m = k % 2 ? 0.0 : 1.0;
    for (int j = k - 1; j > 1; j -= 2)
      m *= j;
    return m;
  }
  return factorial(k);
}

// The theorem of smolyak.hpp: some level index with |i| = L + m - 1 covers degree d_k <= 2 n(i_k) - 1.
bool covered(const SmolyakOptions& options, const int (&degree)[3]) {
  const int budget = options.level - 1;  // sum of (i_k - 1)
  int needed = 0;
  for (int d : degree) {
    int i = 1;
    while (2 * options.points_of_level(i) - 1 < d)
      ++i;
    needed += i - 1;
  }
  return needed <= budget;
}

TEST(Smolyak, ExactOnEveryCoveredMonomialAndNotOnTheFirstUncovered) {
  for (SmolyakGrowth growth : {SmolyakGrowth::kLinear, SmolyakGrowth::kOdd}) {
    const SmolyakOptions options{4, growth};
    const WeightedPoints set = SmolyakBackend(options).generate(three_inputs());
    int checked = 0;
    for (int a = 0; a <= 9; ++a)
      for (int b = 0; b <= 9; ++b)
        for (int c = 0; c <= 9; ++c) {
          const int degree[3] = {a, b, c};
          if (!covered(options, degree))
            continue;
          const double exact = moment(0, a) * moment(1, b) * moment(2, c);
          const double estimate =
              expectation(
                  [&](const auto& x) { return std::pow(x[0], a) * std::pow(x[1], b) * std::pow(x[2], c); },
                  set)
                  .mean;
          EXPECT_NEAR(
              estimate, exact,
              1e-11 * std::max(1.0, std::abs(moment(0, a + a % 2) * moment(1, b + b % 2) * moment(2, c))))
              << a << " " << b << " " << c;
          ++checked;
        }
    EXPECT_GT(checked, 20);
    // Degree 2 n(L) in one input alone needs level L + 1: the first monomial of one input not covered.
    const int beyond = 2 * options.points_of_level(options.level);
    const double estimate = expectation([&](const auto& x) { return std::pow(x[1], beyond); }, set).mean;
    EXPECT_GT(std::abs(estimate - moment(1, beyond)), 1e-3 * moment(1, beyond));
  }
}

TEST(Smolyak, UsesFarFewerPointsThanTheTensorGridOfTheSameExactness) {
  std::vector<std::shared_ptr<const Distribution>> six(6, std::make_shared<Normal>(0.0, 1.0));
  GenerationSummary summary;
  const WeightedPoints set =
      SmolyakBackend({3, SmolyakGrowth::kOdd}).generate(JointDistribution(six), &summary);
  EXPECT_LT(set.size(), 200);  // the 5-point tensor grid has 5^6 = 15625
  EXPECT_NEAR(set.weights.sum(), 1.0, 1e-13);
  EXPECT_NE(summary.details.find("merged"), std::string::npos);
}

TEST(Smolyak, RejectsLevelZero) {
  EXPECT_THROW(SmolyakBackend({0, SmolyakGrowth::kLinear}), InvalidArgument);
}

}  // namespace
}  // namespace acda::uq
