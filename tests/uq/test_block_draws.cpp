// Block draws (block_draws.hpp) against truth that is not the code's: the engines of random.hpp for the
// uniforms' bits and order, and the standard normal's moments, distribution function and tail mass, with
// tolerances of five standard errors of the sample size (KS: the 0.1 % critical value).
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "acda/random.hpp"
#include "acda/uq/block_draws.hpp"

namespace acda::uq {
namespace {

constexpr std::ptrdiff_t kSample = 2'000'000;

double standard_normal_cdf(double x) {
  return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

/// The Kolmogorov-Smirnov statistic of `sample` (sorted in place) against `cdf`.
template <class Cdf>
double ks_statistic(std::vector<double>& sample, Cdf cdf) {
  std::sort(sample.begin(), sample.end());
  const double n = static_cast<double>(sample.size());
  double largest = 0.0;
  for (std::size_t i = 0; i < sample.size(); ++i) {
    const double f = cdf(sample[i]);
    largest = std::max({largest, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  return largest;
}

TEST(BlockDraws, UniformsAreTheTwoStreamsTopBitsInTurn) {
  BlockDraws draws(42, 7);
  std::vector<double> out(5);
  draws.fill_uniform(out.data(), 5);
  Rng even = make_stream(42, 7), odd = make_stream(42, 8);
  const auto top_bits = [](Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1p-53; };
  EXPECT_EQ(out[0], top_bits(even));
  EXPECT_EQ(out[1], top_bits(odd));
  EXPECT_EQ(out[2], top_bits(even));
  EXPECT_EQ(out[3], top_bits(odd));
  EXPECT_EQ(out[4], top_bits(even));  // an odd count ends on the first engine
}

TEST(BlockDraws, TheSameSeedAndStreamsGiveTheSameDrawsAndOthersDiffer) {
  std::vector<double> a(1001), b(1001), c(1001);
  BlockDraws first(3, 1), second(3, 1), other(3, 5);
  first.fill_standard_normal(a.data(), 1001);
  second.fill_standard_normal(b.data(), 1001);
  other.fill_standard_normal(c.data(), 1001);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  double untouched = 9.0;
  first.fill_uniform(&untouched, 0);
  first.fill_standard_normal(&untouched, 0);
  EXPECT_EQ(untouched, 9.0);
}

TEST(BlockDraws, UniformsHaveTheMomentsAndDistributionOfUZeroOne) {
  BlockDraws draws(11, 1);
  std::vector<double> u(kSample);
  draws.fill_uniform(u.data(), kSample);
  const double n = static_cast<double>(kSample);
  double sum = 0.0, squares = 0.0;
  for (double x : u) {
    ASSERT_GE(x, 0.0);
    ASSERT_LT(x, 1.0);
    sum += x;
    squares += (x - 0.5) * (x - 0.5);
  }
  EXPECT_NEAR(sum / n, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(squares / n, 1.0 / 12.0, 5.0 * std::sqrt(1.0 / 180.0 / n));  // Var((U - 1/2)^2) = 1/180
  EXPECT_LT(ks_statistic(u, [](double x) { return x; }), 1.95 / std::sqrt(n));
}

TEST(BlockDraws, NormalsHaveTheMomentsDistributionAndTailOfNZeroOne) {
  BlockDraws draws(12, 3);
  std::vector<double> z(kSample);
  draws.fill_standard_normal(z.data(), kSample);
  const double n = static_cast<double>(kSample);
  const double tail_start = 3.6541528853610088;  // the ziggurat's base layer ends here: the tail's own draw
  double sum = 0.0, squares = 0.0, fourth = 0.0, beyond_tail = 0.0, beyond_four_and_a_half = 0.0;
  for (double x : z) {
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    squares += x * x;
    fourth += x * x * x * x;
    beyond_tail += std::abs(x) > tail_start ? 1.0 : 0.0;
    beyond_four_and_a_half += std::abs(x) > 4.5 ? 1.0 : 0.0;
  }
  EXPECT_NEAR(sum / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(squares / n, 1.0, 5.0 * std::sqrt(2.0 / n));  // Var(Z^2) = 2
  EXPECT_NEAR(fourth / n, 3.0, 5.0 * std::sqrt(96.0 / n));  // Var(Z^4) = 105 - 9
  // Counts beyond a point: Poisson to a good approximation, 5 standard deviations.
  for (const auto& [count, point] :
       {std::pair{beyond_tail, tail_start}, std::pair{beyond_four_and_a_half, 4.5}}) {
    const double expected = n * std::erfc(point / std::sqrt(2.0));
    EXPECT_NEAR(count, expected, 5.0 * std::sqrt(expected)) << "beyond " << point;
  }
  EXPECT_LT(ks_statistic(z, standard_normal_cdf), 1.95 / std::sqrt(n));
}

}  // namespace
}  // namespace acda::uq
