// The global least-squares reference of the fitters: checked against a brute-force search of the whole box
// (a 3-D grid that shares nothing with the variable projection but the model), the noise-free truth, the
// mirror ambiguity of a steady line-of-sight aim, and a minimum on the box's edge.
#include "acda/learning/least_squares_minimum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "../support/rejected_field.hpp"
#include "acda/learning/environment_fitter.hpp"
#include "acda/learning/synthetic_samples.hpp"

namespace acda::learning {
namespace {

const EnvironmentParameters kTruth{11.0, -8.0, 0.25};

struct Problem {
  RssiModel model;
  std::vector<PreparedSample> samples;
};

Problem problem(const EnvironmentParameters& truth, double noise_db, double aim_offset_rad, double sweep_rad,
                int count, std::uint64_t seed) {
  SyntheticLinkOptions link = same_type_link(truth);
  link.rssi_noise_sigma_db = noise_db;
  link.aim_offset_rad = aim_offset_rad;
  link.sweep_amplitude_rad = sweep_rad;
  Rng rng = make_stream(seed, 3);
  Problem p{rssi_model_of(link, RemoteAntennaModel::same_type), {}};
  for (const RssiSample& s : synthetic_samples(link, count, rng))
    p.samples.push_back(p.model.prepare(s));
  return p;
}

double cost_db2(const Problem& p, const EnvironmentParameters& parameters) {
  const double rms = rms_residual_db(p.model, parameters, p.samples);
  return rms * rms * static_cast<double>(p.samples.size());
}

/// The lowest S on a 3-D grid of the box: 40 x 60 x 141 points.
double brute_force_cost_db2(const Problem& p, const ParameterBounds& bounds) {
  double best = std::numeric_limits<double>::infinity();
  const auto at = [](double low, double high, int i, int n) { return low + (high - low) * i / (n - 1); };
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 60; ++j)
      for (int k = 0; k < 141; ++k)
        best = std::min(best, cost_db2(p, {at(bounds.gain_max_lower_dbi, bounds.gain_max_upper_dbi, i, 40),
                                           at(bounds.gain_min_lower_dbi, bounds.gain_min_upper_dbi, j, 60),
                                           at(-bounds.environment_shift_limit_rad,
                                              bounds.environment_shift_limit_rad, k, 141)}));
  return best;
}

TEST(LeastSquaresMinimum, NoiseFreeSweepingDataGiveTheTruthWithNoResidual) {
  const Problem p = problem(kTruth, 0.0, kTruth.environment_shift_rad, 0.5, 20, 1);
  const LeastSquaresMinimum minimum = least_squares_minimum(p.model, p.samples, ParameterBounds{});
  EXPECT_NEAR(minimum.parameters.gain_max_dbi, kTruth.gain_max_dbi, 1e-6);
  EXPECT_NEAR(minimum.parameters.gain_min_dbi, kTruth.gain_min_dbi, 1e-6);
  EXPECT_NEAR(minimum.parameters.environment_shift_rad, kTruth.environment_shift_rad, 1e-7);
  EXPECT_LT(minimum.rms_residual_db, 1e-6);
  EXPECT_GT(minimum.runner_up_cost_db2, 1.0);  // no shift 0.05 rad away fits noise-free data
}

TEST(LeastSquaresMinimum, NoPointOfTheBoxFitsNoisyDataBetter) {
  const ParameterBounds bounds;
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const Problem p = problem(kTruth, 2.0, kTruth.environment_shift_rad, 0.3, 12, seed);
    const LeastSquaresMinimum minimum = least_squares_minimum(p.model, p.samples, bounds);
    // The minimum is a point of the model: its reported cost is the model's there.
    EXPECT_NEAR(minimum.cost_db2, cost_db2(p, minimum.parameters), 1e-9 * (1.0 + minimum.cost_db2));
    EXPECT_LE(minimum.cost_db2, cost_db2(p, kTruth) + 1e-12) << seed;
    EXPECT_LE(minimum.cost_db2, brute_force_cost_db2(p, bounds) + 1e-9) << seed;
  }
}

TEST(LeastSquaresMinimum, ASteadyAimLeavesOtherShiftsAsGoodAFit) {
  // GPS alignment without a sweep: every sample has the same offset, so the gains absorb any shift (rank 1,
  // identifiability.hpp): a second basin fits as well as the first.
  const Problem p = problem(kTruth, 0.0, 0.0, 0.0, 10, 1);
  const LeastSquaresMinimum minimum = least_squares_minimum(p.model, p.samples, ParameterBounds{});
  EXPECT_LT(minimum.rms_residual_db, 1e-6);
  EXPECT_LT(minimum.runner_up_cost_db2, 1e-9);
  EXPECT_GE(std::abs(minimum.runner_up_shift_rad - minimum.parameters.environment_shift_rad), 0.05);
}

TEST(LeastSquaresMinimum, AGainBeyondItsBoundEndsOnTheBound) {
  const EnvironmentParameters beyond{16.0, -8.0, 0.25};  // G_max above the datasheet's 13 dBi
  const ParameterBounds bounds;
  const Problem p = problem(beyond, 0.0, beyond.environment_shift_rad, 0.5, 15, 1);
  const LeastSquaresMinimum minimum = least_squares_minimum(p.model, p.samples, bounds);
  EXPECT_DOUBLE_EQ(minimum.parameters.gain_max_dbi, bounds.gain_max_upper_dbi);
  EXPECT_GT(minimum.rms_residual_db, 0.1);
  EXPECT_LE(minimum.cost_db2, brute_force_cost_db2(p, bounds) + 1e-9);
}

TEST(LeastSquaresMinimum, BadInputIsRefusedByName) {
  const Problem p = problem(kTruth, 0.0, 0.0, 0.5, 5, 1);
  const RssiModel& model = p.model;
  EXPECT_EQ(testing_support::rejected_field(
                [&] { least_squares_minimum(model, std::span<const PreparedSample>{}, {}); }),
            "samples");
  std::vector<PreparedSample> broken = p.samples;
  broken[2].rssi_dbm = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(testing_support::rejected_field([&] { least_squares_minimum(model, broken, {}); }), "samples");
  EXPECT_EQ(testing_support::rejected_field([&] { least_squares_minimum(model, p.samples, {}, 2); }),
            "shift_grid_points");
  EXPECT_EQ(testing_support::rejected_field([&] { least_squares_minimum(model, p.samples, {}, 721, 0.0); }),
            "distinct_shift_rad");
}

}  // namespace
}  // namespace acda::learning
