// The parameter ranges of the distributions: a Gauss rule computed in double precision must exist and have
// distinct nodes. Outside them, the constructor (and parse_distribution, naming what the user typed)
// refuses; at their edges, the rule is still a probability measure with the distribution's mean.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "acda/error.hpp"
#include "acda/uq/distributions.hpp"
#include "acda/uq/gauss_rule.hpp"

namespace acda::uq {
namespace {

using ::testing::HasSubstr;

// The message of the InvalidArgument that `make` throws ("" when it throws none).
template <class Make>
std::string refusal(Make make) {
  try {
    make();
  } catch (const InvalidArgument& error) {
    return error.what();
  }
  return "";
}

// A 20-point rule of `d` whose nodes are distinct, whose weights sum to 1 and whose mean is d's: to the
// rounding of 20 nodes at d's distance from 0 (1e-14 of it), and 1e-12 of its spread.
void expect_sound_rule(const Distribution& d) {
  const GaussRule rule = gauss_rule(d, 20);
  EXPECT_EQ(std::set<double>(rule.nodes.begin(), rule.nodes.end()).size(), 20u) << d.describe();
  EXPECT_NEAR(rule.weights.sum(), 1.0, 1e-14) << d.describe();
  EXPECT_NEAR(rule.nodes.dot(rule.weights), d.mean(),
              1e-14 * std::abs(d.mean()) + 1e-12 * std::sqrt(d.variance()))
      << d.describe();
}

TEST(RepresentableDistributions, ScalesOutsideDoublePrecisionAreRefusedNamingTheParameter) {
  EXPECT_THAT(refusal([] { Normal(0.0, 1e-300); }),
              HasSubstr("normal.sigma = 1e-300: sigma = 1e-300 must be in [1e-12, 1e100]"));
  EXPECT_THAT(refusal([] { Normal(0.0, 1e200); }), HasSubstr("normal.sigma"));
  EXPECT_THAT(refusal([] { Normal(1e308, 1.0); }),
              HasSubstr("normal.mean = 1e+308: must be in [-1e100, 1e100]"));
  EXPECT_THAT(refusal([] { Exponential(1e-320); }), HasSubstr("exponential.rate"));
  EXPECT_THAT(refusal([] { Exponential(1e308); }), HasSubstr("1 / rate"));
  EXPECT_THAT(refusal([] { Uniform(-1e308, 1e308); }), HasSubstr("uniform.lower = -1e+308"));
  EXPECT_THAT(refusal([] { Uniform(0.0, 1e-320); }), HasSubstr("uniform.[lower, upper]"));
  EXPECT_THAT(refusal([] { Beta(1.0, 1.0, 0.0, 1e-20); }), HasSubstr("beta.[lower, upper]"));
  EXPECT_THAT(refusal([] { TruncatedNormal(0.0, 1e-300, -1.0, 1.0); }), HasSubstr("truncated_normal.sigma"));
}

TEST(RepresentableDistributions, SpreadsTooNarrowForTheirPlaceAreRefused) {
  // At 1e12 a spread of 1e-3 is 1e-15 of the place: 16-digit doubles cannot keep 20 nodes apart.
  EXPECT_THAT(refusal([] { Normal(1e12, 1e-3); }),
              HasSubstr("must be at least 1e-12 of the distance from 0"));
  EXPECT_THAT(refusal([] { Uniform(1e12, 1e12 + 1e-3); }), HasSubstr("not distinct doubles"));
  expect_sound_rule(Normal(1e9, 1.0));  // 1e-9 of the place: accepted, and sound
  expect_sound_rule(Uniform(1e9, 1e9 + 1.0));
}

TEST(RepresentableDistributions, BetaShapesOutsideTheirRangeAreRefusedAndItsEdgesAreSound) {
  EXPECT_EQ(refusal([] { Beta(1e-300, 1.0); }), "beta.a = 1e-300: must be in [1e-6, 1e12]");
  EXPECT_EQ(refusal([] { Beta(1.0, 1e300); }), "beta.b = 1.0000000000000001e+300: must be in [1e-6, 1e12]");
  expect_sound_rule(Beta(1e-6, 1.0));
  expect_sound_rule(Beta(1e12, 1e12));
  expect_sound_rule(Normal(0.0, 1e-12));
  expect_sound_rule(Normal(0.0, 1e100));
  expect_sound_rule(Exponential(1e12));
}

TEST(RepresentableDistributions, ParsedTextIsNamedFirstThenTheParameter) {
  EXPECT_EQ(refusal([] { parse_distribution("--dist", "beta:1e300,1"); }),
            "--dist = beta:1e300,1: beta.a = 1.0000000000000001e+300: must be in [1e-6, 1e12]");
  EXPECT_THAT(refusal([] { parse_distribution("uav1.mobility.speed_pdf", "normal:0,1e308"); }),
              HasSubstr("uav1.mobility.speed_pdf = normal:0,1e308: normal.sigma = 1e+308"));
}

// A distribution whose recurrence is not finite: gauss_rule names the distribution, not the recurrence.
class BrokenRecurrence final : public Distribution {
 public:
  std::string describe() const override { return "broken:1"; }
  Support support() const override { return {0.0, 1.0}; }
  double mean() const override { return 0.5; }
  double variance() const override { return 1.0 / 12.0; }
  double pdf(double) const override { return 1.0; }
  double quantile(double probability) const override { return probability; }
  RecurrenceCoefficients recurrence(int count) const override {
    RecurrenceCoefficients r{Eigen::VectorXd::Constant(count, std::nan("")), Eigen::VectorXd::Ones(count)};
    return r;
  }
};

TEST(RepresentableDistributions, ARuleOutOfDoublePrecisionIsANumericalFailureNamingTheDistribution) {
  try {
    gauss_rule(BrokenRecurrence(), 5);
    FAIL() << "no failure";
  } catch (const NumericalFailure& failure) {
    EXPECT_THAT(failure.what(),
                HasSubstr("broken:1: its 5-point Gauss rule is out of double precision's reach"));
  }
}

}  // namespace
}  // namespace acda::uq
