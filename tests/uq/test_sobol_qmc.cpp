// Randomised Sobol points: the net property survives the digital shift, and the error is far below
// Monte Carlo's at the same size.
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "acda/error.hpp"
#include "acda/uq/distributions.hpp"
#include "acda/uq/expectation.hpp"
#include "acda/uq/mpcm.hpp"
#include "acda/uq/sobol_qmc.hpp"
#include "paper_inputs.hpp"

namespace acda::uq {
namespace {

TEST(Sobol, FirstPowerOfTwoPointsStratifyEveryCoordinate) {
  const JointDistribution unit({std::make_shared<Uniform>(0.0, 1.0), std::make_shared<Uniform>(0.0, 1.0),
                                std::make_shared<Uniform>(0.0, 1.0)});
  for (bool shift : {false, true}) {
    const WeightedPoints set = SobolBackend({64, 5, shift}).generate(unit);
    for (Eigen::Index i = 0; i < 3; ++i) {
      std::vector<int> hits(64, 0);
      for (Eigen::Index j = 0; j < 64; ++j)
        ++hits[static_cast<size_t>(std::floor(set.points(i, j) * 64.0))];
      for (int h : hits)
        EXPECT_EQ(h, 1) << "coordinate " << i << (shift ? " shifted" : "");
    }
  }
}

TEST(Sobol, ShiftedEstimatesAreCentredAndFarMoreAccurateThanMonteCarlo) {
  // g = v cos(0.3 + v w); reference: a 20 x 20 Gauss rule (tested elsewhere, exact to rounding here).
  const JointDistribution joint = testing::paper_maneuver();
  auto g = [](const auto& x) { return x[0] * std::cos(0.3 + x[0] * x[1]); };
  const auto reference = moments(g, MpcmBackend({{20, 20}}).generate(joint));
  const int seeds = 100;
  double mean_error = 0.0, squared_error = 0.0;
  for (int seed = 0; seed < seeds; ++seed) {
    const double error =
        expectation(g, SobolBackend({1024, std::uint64_t(seed), true}).generate(joint)).mean - reference.mean;
    mean_error += error / seeds;
    squared_error += error * error / seeds;
  }
  const double rms = std::sqrt(squared_error);
  const double monte_carlo_standard_error = std::sqrt(reference.covariance / 1024.0);
  EXPECT_LT(rms, 0.1 * monte_carlo_standard_error);
  EXPECT_LT(std::abs(mean_error), 5.0 * rms / std::sqrt(double(seeds)));  // unbiased: the shift is uniform
}

TEST(Sobol, RejectsZeroPointsAndTooManyInputs) {
  EXPECT_THROW(SobolBackend({0, 1, true}), InvalidArgument);
  std::vector<std::shared_ptr<const Distribution>> many(static_cast<size_t>(sobol_max_dimension() + 1),
                                                        std::make_shared<Uniform>(0.0, 1.0));
  EXPECT_THROW(SobolBackend({8, 1, true}).generate(JointDistribution(many)), InvalidArgument);
}

}  // namespace
}  // namespace acda::uq
