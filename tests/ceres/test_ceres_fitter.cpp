// Ceres least squares over a sliding window: truth from model::rssi_dbm, noise tolerances from the
// linearised covariance sigma^2 (J^T J)^-1.
#include <cmath>
#include <cstdio>
#include <map>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>
#include <Eigen/QR>

#include "../support/rejected_field.hpp"
#include "acda/error.hpp"
#include "acda/learning/synthetic_samples.hpp"
#include "acda/solvers/ceres/ceres_fitter.hpp"

namespace acda::solvers::ceres {
namespace {

using learning::EnvironmentParameters;
using learning::FitSummary;
using learning::FitTermination;
using learning::RssiSample;

const EnvironmentParameters kTruth{11.0, -8.0, 0.25};

learning::SyntheticLinkOptions swept_link(const EnvironmentParameters& truth, double noise_db) {
  learning::SyntheticLinkOptions link = learning::same_type_link(truth);
  link.aim_offset_rad = truth.environment_shift_rad;
  link.sweep_amplitude_rad = 0.8;  // wide enough for G_min (tests/learning/test_identifiability.cpp)
  link.rssi_noise_sigma_db = noise_db;
  return link;
}

CeresFitterOptions options_for(const learning::SyntheticLinkOptions& link, RobustLoss loss) {
  CeresFitterOptions options;
  options.setup.model = learning::rssi_model_of(link, learning::RemoteAntennaModel::same_type);
  options.loss = loss;
  return options;
}

/// Feeds `count` samples of `link` drawn with `seed`; returns the last summary.
FitSummary feed(learning::EnvironmentFitter& fitter, const learning::SyntheticLinkOptions& link, int count,
                std::uint64_t seed) {
  Rng rng = make_stream(seed, 0);
  FitSummary summary;
  for (const RssiSample& sample : learning::synthetic_samples(link, count, rng))
    summary = fitter.update(sample);
  return summary;
}

double max_error(const EnvironmentParameters& estimate, const EnvironmentParameters& truth) {
  return (estimate.as_vector() - truth.as_vector()).cwiseAbs().maxCoeff();
}

TEST(CeresFitter, RecoversTheTruthFromNoiseFreeDataWithEveryLoss) {
  const auto link = swept_link(kTruth, 0.0);
  for (const auto loss : {RobustLoss::none, RobustLoss::huber, RobustLoss::cauchy}) {
    CeresFitter fitter(options_for(link, loss));  // cold start: datasheet gains, no shift
    const FitSummary summary = feed(fitter, link, 20, 1);
    EXPECT_EQ(summary.termination, FitTermination::converged) << summary;
    EXPECT_LT(max_error(summary.parameters, kTruth), 1e-6) << fitter.name() << "\n" << summary;
    EXPECT_EQ(summary.samples_used, 20);
    EXPECT_GT(summary.reciprocal_condition, 0.0);
  }
}

TEST(CeresFitter, NoisyEstimatesSpreadAsTheLinearisedCovarianceSays) {
  // (p_hat - p)^T C^-1 (p_hat - p), C = sigma^2 (J^T J)^-1, is about chi-square(3): mean 3, sd sqrt(6/n).
  constexpr double kNoiseDb = 1.0;
  constexpr int kSeeds = 300;
  const auto link = swept_link(kTruth, kNoiseDb);
  CeresFitterOptions options = options_for(link, RobustLoss::none);
  options.setup.rssi_noise_sigma_db = kNoiseDb;
  double sum = 0.0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    CeresFitter fitter(options);
    const FitSummary summary = feed(fitter, link, 20, 1000 + seed);
    ASSERT_TRUE(summary.covariance.has_value());
    ASSERT_FALSE(summary.at_bound) << summary;
    const Eigen::Vector3d error = summary.parameters.as_vector() - kTruth.as_vector();
    sum += error.dot(summary.covariance->ldlt().solve(error));
  }
  std::printf("normalised squared error over %d seeds: %.3f (chi-square(3) mean 3)\n", kSeeds, sum / kSeeds);
  EXPECT_NEAR(sum / kSeeds, 3.0, 4.0 * std::sqrt(6.0 / kSeeds));
}

TEST(CeresFitter, RobustLossesResistOutliers) {
  // 15 % of samples 15 dB off: the plain fit's shift error grows well beyond the noise; Huber and Cauchy
  // stay within a few standard deviations of the outlier-free bound.
  auto link = swept_link(kTruth, 1.0);
  link.outlier_probability = 0.15;
  constexpr int kSeeds = 60;
  std::map<RobustLoss, double> squared_shift_error;
  for (const auto loss : {RobustLoss::none, RobustLoss::huber, RobustLoss::cauchy}) {
    for (int seed = 0; seed < kSeeds; ++seed) {
      CeresFitterOptions options = options_for(link, loss);
      options.setup.rssi_noise_sigma_db = 1.0;
      CeresFitter fitter(options);
      const FitSummary summary = feed(fitter, link, 20, 2000 + seed);
      const double error = summary.parameters.environment_shift_rad - kTruth.environment_shift_rad;
      squared_shift_error[loss] += error * error / kSeeds;
    }
  }
  CeresFitterOptions clean = options_for(swept_link(kTruth, 1.0), RobustLoss::none);
  clean.setup.rssi_noise_sigma_db = 1.0;
  CeresFitter reference(clean);
  const double bound = std::sqrt((*feed(reference, swept_link(kTruth, 0.0), 20, 1).covariance)(2, 2));
  for (const auto& [loss, squared] : squared_shift_error)
    std::printf("15 %% outliers: rms shift error %-6s %.4f rad (bound without outliers %.4f)\n",
                std::string(choice_text(loss)).c_str(), std::sqrt(squared), bound);
  EXPECT_GT(std::sqrt(squared_shift_error[RobustLoss::none]), 3.0 * bound);
  EXPECT_LT(std::sqrt(squared_shift_error[RobustLoss::cauchy]), 2.0 * bound);
  EXPECT_LT(std::sqrt(squared_shift_error[RobustLoss::huber]),
            std::sqrt(squared_shift_error[RobustLoss::none]));
}

TEST(CeresFitter, WarmStartsFromTheLastFit) {
  const auto link = swept_link(kTruth, 0.0);
  CeresFitter fitter(options_for(link, RobustLoss::none));
  Rng rng = make_stream(3, 0);
  const auto stream = learning::synthetic_samples(link, 21, rng);
  FitSummary first;
  for (int k = 0; k < 20; ++k)
    first = fitter.update(stream[k]);
  const FitSummary next = fitter.update(stream[20]);
  EXPECT_LT(next.initial_rms_residual_db, 1e-6);  // it starts where the last fit ended: already there
  EXPECT_LE(next.iterations, 1);
  EXPECT_EQ(next.samples_used, 20);  // the window slid: still 20
}

TEST(CeresFitter, BoundsHoldWhenTheTruthIsOutside) {
  const EnvironmentParameters outside{15.0, -8.0, 0.5};  // above the datasheet, beyond 20 degrees
  auto link = swept_link(outside, 0.0);
  link.aim_offset_rad = 0.0;
  CeresFitter fitter(options_for(link, RobustLoss::none));
  const FitSummary summary = feed(fitter, link, 20, 4);
  EXPECT_TRUE(summary.updated()) << summary;
  EXPECT_DOUBLE_EQ(summary.parameters.gain_max_dbi, 13.0);
  EXPECT_NEAR(summary.parameters.environment_shift_rad, fitter.setup().bounds.environment_shift_limit_rad,
              1e-9);
  EXPECT_TRUE(summary.at_bound);
}

TEST(CeresFitter, NonFiniteSamplesAreRejected) {
  const auto link = swept_link(kTruth, 0.0);
  CeresFitter fitter(options_for(link, RobustLoss::huber));
  Rng rng = make_stream(5, 0);
  auto stream = learning::synthetic_samples(link, 20, rng);
  stream[7].own_antenna_heading_rad = std::nan("");
  FitSummary summary;
  for (const RssiSample& sample : stream)
    summary = fitter.update(sample);
  EXPECT_EQ(fitter.totals().rejected_samples, 1);
  EXPECT_EQ(summary.samples_used, 19);
  EXPECT_LT(max_error(summary.parameters, kTruth), 1e-6);
}

/// The MAP estimate under the Gaussian prior on G_min, found without Ceres: for a fixed shift the model is
/// linear in (G_max, G_min) (eq. 11), so the prior is one more row of a linear least-squares problem; the
/// shift is scanned on a 1e-4 rad grid. Returns the minimiser.
EnvironmentParameters map_by_profile(const learning::RssiModel& model, const std::vector<RssiSample>& samples,
                                     double prior_mean_dbi, double prior_weight) {
  const auto n = static_cast<Eigen::Index>(samples.size());
  EnvironmentParameters best;
  double best_cost = INFINITY;
  for (double shift = -0.34; shift <= 0.34; shift += 1e-4) {
    Eigen::MatrixXd design(n + 1, 2);
    Eigen::VectorXd target(n + 1);
    for (Eigen::Index k = 0; k < n; ++k) {
      Eigen::RowVector3d row;
      target[k] = samples[k].rssi_dbm - model.predict_rssi_dbm({0.0, 0.0, shift}, samples[k], row);
      design.row(k) = row.head<2>();
    }
    design.row(n) << 0.0, prior_weight;
    target[n] = prior_weight * prior_mean_dbi;
    const Eigen::Vector2d gains = design.colPivHouseholderQr().solve(target);
    const double cost = (design * gains - target).squaredNorm();
    if (cost < best_cost) {
      best_cost = cost;
      best = {gains[0], gains[1], shift};
    }
  }
  return best;
}

TEST(CeresFitter, GainMinPriorGivesTheMapEstimate) {
  // A sweep of +-0.4 rad about the optimum under 2 dB noise identifies G_min poorly (sd ~ 10 dB,
  // test_identifiability.cpp), the shift well: the prior decides much of G_min. The fit must be the
  // posterior mode, whatever the truth (kTruth's G_min, -8 dBi, is not the prior's mean).
  constexpr double kNoiseDb = 2.0, kPriorSdDb = 3.0;
  auto link = swept_link(kTruth, kNoiseDb);
  link.sweep_amplitude_rad = 0.4;
  CeresFitterOptions options = options_for(link, RobustLoss::none);
  options.setup.rssi_noise_sigma_db = kNoiseDb;
  options.gain_min_prior_sd_db = kPriorSdDb;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    Rng rng = make_stream(6000 + seed, 0);
    const auto samples = learning::synthetic_samples(link, 20, rng);
    CeresFitter fitter(options);
    FitSummary summary;
    for (const RssiSample& sample : samples)
      summary = fitter.update(sample);
    ASSERT_FALSE(summary.at_bound) << summary;
    const EnvironmentParameters reference = map_by_profile(
        options.setup.model, samples, options.setup.initial_guess.gain_min_dbi, kNoiseDb / kPriorSdDb);
    EXPECT_NEAR(summary.parameters.environment_shift_rad, reference.environment_shift_rad, 2e-4) << seed;
    EXPECT_NEAR(summary.parameters.gain_min_dbi, reference.gain_min_dbi, 0.05) << seed;
    EXPECT_NEAR(summary.parameters.gain_max_dbi, reference.gain_max_dbi, 0.05) << seed;
  }
}

TEST(CeresFitter, GainMinPriorTightensAPoorlyIdentifiedGainMin) {
  // Truth G_min -10 dBi, the datasheet's (the prior's mean): over 100 noisy narrow-sweep windows the prior
  // brings the rms G_min error below its own sd, and well below the plain fit's.
  constexpr double kNoiseDb = 2.0;
  const EnvironmentParameters truth{11.0, -10.0, 0.25};
  auto link = swept_link(truth, kNoiseDb);
  link.sweep_amplitude_rad = 0.2;
  std::map<double, double> squared_error;
  for (const double prior_sd : {0.0, 3.0}) {
    CeresFitterOptions options = options_for(link, RobustLoss::none);
    options.setup.rssi_noise_sigma_db = kNoiseDb;
    options.gain_min_prior_sd_db = prior_sd;
    for (int seed = 0; seed < 100; ++seed) {
      CeresFitter fitter(options);
      const double error = feed(fitter, link, 20, 7000 + seed).parameters.gain_min_dbi - truth.gain_min_dbi;
      squared_error[prior_sd] += error * error / 100.0;
    }
  }
  std::printf("rms G_min error, narrow sweep, 2 dB: no prior %.2f dB, prior sd 3 dB %.2f dB\n",
              std::sqrt(squared_error[0.0]), std::sqrt(squared_error[3.0]));
  EXPECT_LT(std::sqrt(squared_error[3.0]), 3.0);
  EXPECT_LT(squared_error[3.0], 0.5 * squared_error[0.0]);
}

TEST(CeresFitter, OptionsAreValidatedNamingTheField) {
  CeresFitterOptions options;
  options.window_length = 2;
  EXPECT_EQ(testing_support::rejected_field([&] { CeresFitter fitter(options); }), "window_length");
  options = {};
  options.loss_scale_db = 0.0;
  EXPECT_THROW(CeresFitter{options}, InvalidArgument);
  options = {};
  options.gain_min_prior_sd_db = -1.0;
  EXPECT_THROW(CeresFitter{options}, InvalidArgument);
  EXPECT_EQ(parse_choice<RobustLoss>("ceres.loss", "cauchy"), RobustLoss::cauchy);
  try {
    parse_choice<RobustLoss>("ceres.loss", "tukey");
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_NE(std::string(error.what()).find("none, huber, cauchy"), std::string::npos);
  }
}

}  // namespace
}  // namespace acda::solvers::ceres
