#include "acda/estimation/running_moments.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <boost/random/normal_distribution.hpp>

#include "acda/random.hpp"

namespace acda::estimation {
namespace {

TEST(RunningMoments, EqualsTheTwoPassMeanAndUnbiasedVariance) {
  Rng rng = make_stream(1, 0);
  boost::random::normal_distribution<double> normal(1e8, 0.5);  // a large offset tests the stability
  std::vector<double> samples(1000);
  RunningMoments moments;
  for (double& s : samples) {
    s = normal(rng);
    moments.add(s);
  }
  double mean = 0.0;
  for (double s : samples)
    mean += s;
  mean /= samples.size();
  double squares = 0.0;
  for (double s : samples)
    squares += (s - mean) * (s - mean);
  EXPECT_EQ(moments.count(), 1000);
  EXPECT_NEAR(moments.mean(), mean, 1e-7);
  EXPECT_NEAR(moments.variance(), squares / 999.0, 1e-9);
}

TEST(RunningMoments, IgnoresAndCountsNonFiniteSamples) {
  RunningMoments moments;
  moments.add(1.0);
  moments.add(std::nan(""));
  moments.add(INFINITY);
  moments.add(3.0);
  EXPECT_EQ(moments.count(), 2);
  EXPECT_EQ(moments.rejected(), 2);
  EXPECT_DOUBLE_EQ(moments.mean(), 2.0);
  EXPECT_DOUBLE_EQ(moments.variance(), 2.0);
}

TEST(RunningMoments, FewerThanTwoSamplesHaveZeroVariance) {
  RunningMoments moments;
  EXPECT_EQ(moments.variance(), 0.0);
  moments.add(5.0);
  EXPECT_EQ(moments.variance(), 0.0);
  EXPECT_EQ(moments.mean(), 5.0);
}

}  // namespace
}  // namespace acda::estimation
