// Gauss rules against published tables (Legendre, Hermite: Abramowitz & Stegun Tables 25.4, 25.10) and
// the classical closed forms (Laguerre, Jacobi), plus the failure modes of Golub-Welsch.
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "acda/error.hpp"
#include "acda/uq/distributions.hpp"
#include "acda/uq/gauss_rule.hpp"

namespace acda::uq {
namespace {

struct PublishedRule {
  std::vector<double> positive_nodes;  // the table's non-negative half, increasing
  std::vector<double> weights;         // matching weights
};

// Expects the symmetric rule (nodes -x, +x) to match the table's half to `tolerance`.
void expect_symmetric_rule(const GaussRule& rule, const PublishedRule& table, double node_scale,
                           double weight_scale, double tolerance) {
  const Eigen::Index n = rule.size();
  for (size_t t = 0; t < table.positive_nodes.size(); ++t) {
    const Eigen::Index upper = n - 1 - static_cast<Eigen::Index>(table.positive_nodes.size() - 1 - t);
    const Eigen::Index lower = n - 1 - upper;
    EXPECT_NEAR(rule.nodes[upper], node_scale * table.positive_nodes[t], tolerance) << "node " << upper;
    EXPECT_NEAR(rule.nodes[lower], -node_scale * table.positive_nodes[t], tolerance) << "node " << lower;
    EXPECT_NEAR(rule.weights[upper], weight_scale * table.weights[t], tolerance) << "weight " << upper;
    EXPECT_NEAR(rule.weights[lower], weight_scale * table.weights[t], tolerance) << "weight " << lower;
  }
}

TEST(GaussLegendre, MatchesPublishedTableForFiveEightAndTenPoints) {
  const Uniform unit(-1.0, 1.0);
  // Weights of the table integrate over [-1, 1] (sum 2); ours are a probability measure (sum 1).
  expect_symmetric_rule(
      gauss_rule(unit, 5),
      {{0.0, 0.5384693101056830910363144, 0.9061798459386639927976269},
       {0.5688888888888888888888889, 0.4786286704993664680412915, 0.2369268850561890875142640}},
      1.0, 0.5, 1e-13);
  expect_symmetric_rule(gauss_rule(unit, 8),
                        {{0.1834346424956498049394761, 0.5255324099163289858177390,
                          0.7966664774136267395915539, 0.9602898564975362316835609},
                         {0.3626837833783619829651504, 0.3137066458778872873379622,
                          0.2223810344533744705443560, 0.1012285362903762591525314}},
                        1.0, 0.5, 1e-13);
  expect_symmetric_rule(
      gauss_rule(unit, 10),
      {{0.1488743389816312108848260, 0.4333953941292471907992659, 0.6794095682990244062343274,
        0.8650633666889845107320967, 0.9739065285171717200779640},
       {0.2955242247147528701738930, 0.2692667193099963550912269, 0.2190863625159820439955349,
        0.1494513491505805931457763, 0.0666713443086881375935688}},
      1.0, 0.5, 1e-13);
}

TEST(GaussHermite, MatchesPublishedPhysicistsTableConvertedToProbabilists) {
  // Physicists' weight e^{-x^2}: the probabilists' nodes are sqrt(2) x, the probability weights w / sqrt(pi).
  const Normal standard(0.0, 1.0);
  const double sqrt2 = std::sqrt(2.0), inv_sqrt_pi = 1.0 / std::sqrt(M_PI);
  expect_symmetric_rule(gauss_rule(standard, 5),
                        {{0.0, 0.958572464613818507112770593893, 2.02018287045608563292872408814},
                         {0.945308720482941881225689324449, 0.393619323152241159828495620852,
                          0.0199532420590459132077434585942}},
                        sqrt2, inv_sqrt_pi, 1e-13);
  expect_symmetric_rule(
      gauss_rule(standard, 9),
      {{0.0, 0.723551018752837573322639864579, 1.46855328921666793166701573925,
        2.26658058453184311180209693284, 3.19099320178152760723004779538},
       {0.720235215606050957124334723389, 0.432651559002555750199812112956, 0.0884745273943765732879751147476,
        0.00494362427553694721722456597763, 0.0000396069772632643819045862946425}},
      sqrt2, inv_sqrt_pi, 1e-13);
  expect_symmetric_rule(
      gauss_rule(standard, 10),
      {{0.342901327223704608789165025557, 1.03661082978951365417749191676, 1.75668364929988177345140122011,
        2.53273167423278979640896079775, 3.43615911883773760332672549432},
       {0.610862633735325798783564990433, 0.240138611082314686416523295006, 0.0338743944554810631361647312776,
        0.00134364574678123269220156558585, 0.00000764043285523262062915936785960}},
      sqrt2, inv_sqrt_pi, 1e-13);
}

// Classical Laguerre polynomial L_n and L_{n-1} by their own recurrence
// (k+1) L_{k+1} = (2k+1-x) L_k - k L_{k-1}, in extended precision so that the closed forms below are
// truth to well beyond double precision.
std::pair<long double, long double> laguerre_and_previous(int n, long double x) {
  long double previous = 1.0L, current = 1.0L - x;
  if (n == 0)
    return {1.0L, 0.0L};
  for (int k = 1; k < n; ++k) {
    const long double next = ((2.0L * k + 1.0L - x) * current - k * previous) / (k + 1.0L);
    previous = current;
    current = next;
  }
  return {current, previous};
}

TEST(GaussLaguerre, NodesAreRootsOfLaguerrePolynomialAndWeightsFollowTheClosedForm) {
  for (int n : {2, 5, 10}) {
    const GaussRule rule = gauss_rule(Exponential(1.0), n);
    for (Eigen::Index i = 0; i < n; ++i) {
      // The root itself, by Newton's method on L_n from our node (x L_n' = n (L_n - L_{n-1})).
      long double root = rule.nodes[i];
      for (int iteration = 0; iteration < 4; ++iteration) {
        const auto [value, previous] = laguerre_and_previous(n, root);
        root -= value / (n * (value - previous) / root);
      }
      EXPECT_NEAR(rule.nodes[i], double(root), 1e-13 * std::max(1.0L, root)) << "n = " << n << ", node " << i;
      // w_i = x_i / ((n+1)^2 L_{n+1}(x_i)^2) at the root: it varies fast near small roots, so not at our
      // node.
      const long double next = laguerre_and_previous(n + 1, root).first;
      const double weight = double(root / ((n + 1.0L) * (n + 1.0L) * next * next));
      EXPECT_NEAR(rule.weights[i], weight, 1e-13 * std::max(weight, 1e-3)) << "n = " << n << ", weight " << i;
    }
  }
}

TEST(GaussLaguerre, RateScalesTheNodes) {
  const GaussRule unit = gauss_rule(Exponential(1.0), 6), fast = gauss_rule(Exponential(4.0), 6);
  for (Eigen::Index i = 0; i < 6; ++i)
    EXPECT_NEAR(fast.nodes[i], unit.nodes[i] / 4.0, 1e-14 * unit.nodes[i]);
}

// Jacobi P_n^(a,b)(y) by the explicit sum (Szego 4.3.2).
double jacobi_polynomial(int n, double a, double b, double y) {
  auto binomial = [](double top, int k) {
    return std::exp(std::lgamma(top + 1) - std::lgamma(k + 1.0) - std::lgamma(top - k + 1));
  };
  double sum = 0.0;
  for (int s = 0; s <= n; ++s)
    sum +=
        binomial(n + a, n - s) * binomial(n + b, s) * std::pow((y - 1) / 2, s) * std::pow((y + 1) / 2, n - s);
  return sum;
}

TEST(GaussJacobi, BetaNodesAreRootsOfTheJacobiPolynomial) {
  // Beta(A, B) on [0, 1] is the Jacobi weight (1-y)^(B-1) (1+y)^(A-1) of y = 2t - 1.
  for (auto [A, B] : {std::pair{2.0, 3.0}, std::pair{0.5, 0.5}, std::pair{5.0, 1.5}}) {
    for (int n : {3, 7}) {
      const GaussRule rule = gauss_rule(Beta(A, B), n);
      for (Eigen::Index i = 0; i < n; ++i) {
        const double y = 2.0 * rule.nodes[i] - 1.0;
        const double derivative =
            0.5 * (n + A + B - 1.0) * jacobi_polynomial(n - 1, B, A, y);  // d/dy P_n^(B-1,A-1)
        EXPECT_LT(std::abs(jacobi_polynomial(n, B - 1.0, A - 1.0, y) / derivative), 1e-13)
            << "Beta(" << A << ", " << B << "), n = " << n << ", node " << i;
      }
    }
  }
}

TEST(GaussJacobi, BetaRuleIsExactForMomentsUpToTwoNMinusOneAndNotAtTwoN) {
  const double A = 2.5, B = 1.5;
  const int n = 4;
  const GaussRule rule = gauss_rule(Beta(A, B), n);
  double moment = 1.0;  // E[t^k] = prod_{j<k} (A + j) / (A + B + j)
  for (int k = 0; k <= 2 * n; ++k) {
    const double quadrature = rule.weights.dot(rule.nodes.array().pow(k).matrix());
    if (k < 2 * n)
      EXPECT_NEAR(quadrature, moment, 1e-14) << "degree " << k;
    else
      EXPECT_GT(std::abs(quadrature - moment), 1e-6) << "degree 2n must not be exact";
    moment *= (A + k) / (A + B + k);
  }
}

TEST(GolubWelsch, WeightsAreAProbabilityMeasure) {
  for (int n : {1, 2, 17, 64})
    EXPECT_NEAR(gauss_rule(Uniform(10.0, 15.0), n).weights.sum(), 1.0, 1e-15);
}

TEST(GolubWelsch, RejectsZeroPointsAndBadCoefficients) {
  EXPECT_THROW(gauss_rule(Normal(0.0, 1.0), 0), InvalidArgument);
  RecurrenceCoefficients bad = hermite_recurrence(4);
  bad.beta[2] = -1.0;
  EXPECT_THROW(golub_welsch(bad), InvalidArgument);
  bad = hermite_recurrence(4);
  bad.alpha[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(golub_welsch(bad), InvalidArgument);
}

}  // namespace
}  // namespace acda::uq
