#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "acda/error.hpp"
#include "acda/uq/distributions.hpp"

namespace acda::uq {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(Distributions, RejectBadParametersNamingThem) {
  EXPECT_THROW(Beta(0.0, 1.0), InvalidArgument);
  EXPECT_THROW(Beta(-1.0, 1.0), InvalidArgument);
  EXPECT_THROW(Beta(1.0, kNaN), InvalidArgument);
  EXPECT_THROW(Normal(0.0, 0.0), InvalidArgument);
  EXPECT_THROW(Normal(0.0, -1.0), InvalidArgument);
  EXPECT_THROW(Normal(kNaN, 1.0), InvalidArgument);
  EXPECT_THROW(Uniform(1.0, 1.0), InvalidArgument);
  EXPECT_THROW(Uniform(kNaN, 1.0), InvalidArgument);
  EXPECT_THROW(Exponential(0.0), InvalidArgument);
  EXPECT_THROW(TruncatedNormal(0.0, 1.0, 2.0, 1.0), InvalidArgument);
  EXPECT_THROW(TruncatedNormal(0.0, 1.0, 50.0, 60.0), InvalidArgument);  // no mass left in double precision
  try {
    Normal(0.0, -2.0);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "normal.sigma");
    EXPECT_EQ(e.value(), "-2");
  }
}

TEST(Distributions, MomentsOfTheClosedForms) {
  EXPECT_DOUBLE_EQ(Uniform(10.0, 15.0).variance(), 25.0 / 12.0);
  EXPECT_DOUBLE_EQ(Beta(2.0, 3.0).mean(), 0.4);
  EXPECT_DOUBLE_EQ(Beta(2.0, 3.0).variance(), 6.0 / (25.0 * 6.0));
  EXPECT_DOUBLE_EQ(Beta(2.0, 3.0, 10.0, 20.0).mean(), 14.0);
  // Half-normal: mean sigma sqrt(2/pi), variance sigma^2 (1 - 2/pi).
  const TruncatedNormal half(0.0, 2.0, 0.0, std::numeric_limits<double>::infinity());
  EXPECT_NEAR(half.mean(), 2.0 * std::sqrt(2.0 / M_PI), 1e-15);
  EXPECT_NEAR(half.variance(), 4.0 * (1.0 - 2.0 / M_PI), 1e-14);
}

TEST(Distributions, QuantilesInvertKnownCdfs) {
  EXPECT_NEAR(Normal(1.0, 2.0).quantile(0.975), 1.0 + 2.0 * 1.959963984540054, 1e-13);
  EXPECT_NEAR(Normal(0.0, 1.0).quantile(1e-10), -6.361340902404056, 1e-12);
  EXPECT_NEAR(Exponential(2.0).quantile(0.5), std::log(2.0) / 2.0, 1e-16);
  EXPECT_NEAR(Beta(2.0, 1.0).quantile(0.25), 0.5, 1e-15);  // cdf t^2
  EXPECT_NEAR(Uniform(10.0, 15.0).quantile(0.2), 11.0, 1e-15);
  const TruncatedNormal tail(0.0, 1.0, 5.0, std::numeric_limits<double>::infinity());
  const double median = tail.quantile(0.5);  // upper tail Q(median) = Q(5) / 2, in the far tail
  EXPECT_NEAR(std::erfc(median / std::sqrt(2.0)) / std::erfc(5.0 / std::sqrt(2.0)), 0.5, 1e-12);
}

TEST(Distributions, ParseTheCommandLineForms) {
  EXPECT_EQ(parse_distribution("dist", "uniform:10,15")->describe(), "uniform:10,15");
  EXPECT_EQ(parse_distribution("dist", "normal:0,0.01")->describe(), "normal:0,0.01");
  EXPECT_EQ(parse_distribution("dist", "exponential:0.5")->describe(), "exponential:0.5");
  EXPECT_EQ(parse_distribution("dist", "beta:2,3")->describe(), "beta:2,3");
  EXPECT_THROW(parse_distribution("dist", "gamma:1,2"), InvalidArgument);
  EXPECT_THROW(parse_distribution("dist", "uniform:10"), InvalidArgument);
  EXPECT_THROW(parse_distribution("dist", "normal:0,x"), InvalidArgument);
  EXPECT_THROW(parse_distribution("dist", "beta:0,1"), InvalidArgument);
}

}  // namespace
}  // namespace acda::uq
