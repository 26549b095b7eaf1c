// The 3-D environment fit by Ceres: the truth from noise-free samples of model::rssi_dbm's link with every
// loss; with noise, the global reference's minimum (learning/pan_tilt_least_squares_minimum.hpp), and errors
// whose Mahalanobis norm under the reported covariance averages the chi-square's 4 over 200 seeds;
// non-finite samples skipped, too few waited for, an axis that never moves reported singular; the
// registry and the options.
#include <gtest/gtest.h>
#include <Eigen/LU>

#include <cstdio>

#include "../support/pan_tilt_samples.hpp"
#include "../support/rejected_field.hpp"
#include "acda/learning/pan_tilt_least_squares_minimum.hpp"
#include "acda/solvers/ceres/ceres_pan_tilt_fitter.hpp"

namespace acda::solvers::ceres {
namespace {

using learning::FitTermination;
using learning::PanTiltEnvironment;
using learning::PanTiltFit;
using testing_support::PanTiltLink;

CeresPanTiltFitterOptions options_for(const PanTiltLink& link, RobustLoss loss = RobustLoss::none) {
  CeresPanTiltFitterOptions options;
  options.setup.model = testing_support::model_of(link);
  options.setup.rssi_noise_sigma_db = link.rssi_noise_db > 0.0 ? link.rssi_noise_db : 2.0;
  options.loss = loss;
  return options;
}

TEST(CeresPanTiltFitter, RecoversTheTruthFromNoiseFreeSamplesWithEveryLoss) {
  const PanTiltLink link;
  Rng rng = make_stream(21, 0);
  const auto samples = testing_support::pan_tilt_samples(link, 30, rng);
  for (const RobustLoss loss : {RobustLoss::none, RobustLoss::huber, RobustLoss::cauchy}) {
    CeresPanTiltFitter fitter(options_for(link, loss));
    const PanTiltFit fit = fitter.fit(samples, {});  // cold start: the datasheet pattern, no shift
    ASSERT_EQ(fit.termination, FitTermination::converged) << fit.message;
    EXPECT_EQ(fit.samples_used, 30);
    EXPECT_LT((fit.parameters.as_vector() - link.truth.as_vector()).cwiseAbs().maxCoeff(), 1e-6)
        << choice_text(loss);
    EXPECT_LT(fit.final_rms_residual_db, 1e-6);
    EXPECT_TRUE(fit.covariance.has_value());
  }
}

TEST(CeresPanTiltFitter, WithNoiseItReachesTheGlobalMinimum) {
  PanTiltLink link;
  link.rssi_noise_db = 2.0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Rng rng = make_stream(seed, 22);
    const auto samples = testing_support::pan_tilt_samples(link, 40, rng);
    CeresPanTiltFitter fitter(options_for(link));
    const PanTiltFit fit = fitter.fit(samples, {});
    const learning::PanTiltLeastSquaresMinimum reference =
        learning::pan_tilt_least_squares_minimum(fitter.setup().model, samples, fitter.setup().bounds);
    const double fit_cost = fit.final_rms_residual_db * fit.final_rms_residual_db * 40.0;
    ASSERT_LT(fit_cost, reference.cost_db2 * (1.0 + 1e-6)) << "seed " << seed;
    ASSERT_LT((fit.parameters.as_vector() - reference.parameters.as_vector()).cwiseAbs().maxCoeff(), 1e-3)
        << "seed " << seed;
  }
}

TEST(CeresPanTiltFitter, WithPriorsItReachesTheMaximumAPosteriori) {
  // The profile's minimum with the priors (learning/pan_tilt_least_squares_minimum.hpp: G_min's a row of the
  // linear problem, the shifts' a term of the profile) is the MAP estimate Ceres' cost defines: the same
  // cost, the same point (probing of 0.25 rad: G_min weakly seen). With G_min's prior alone, and with the
  // shifts' too.
  PanTiltLink link;
  link.rssi_noise_db = 2.0;
  link.probe_rad = 0.25;
  for (const double shift_sd : {0.0, 0.1}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      Rng rng = make_stream(seed, 26);
      const auto samples = testing_support::pan_tilt_samples(link, 30, rng);
      CeresPanTiltFitterOptions options = options_for(link);
      options.setup.gain_min_prior_sd_db = 1.5;
      options.setup.azimuth_shift_prior_sd_rad = shift_sd;
      options.setup.elevation_shift_prior_sd_rad = shift_sd / 2.0;
      CeresPanTiltFitter fitter(options);
      const PanTiltFit fit = fitter.fit(samples, {});
      std::vector<learning::PreparedPanTiltSample> prepared;
      for (const auto& sample : samples)
        prepared.push_back(fitter.setup().model.prepare(sample));
      const learning::PanTiltLeastSquaresMinimum reference =
          learning::pan_tilt_least_squares_minimum(fitter.setup(), prepared);
      double cost = std::pow(2.0 / 1.5 * (fit.parameters.gain_min_dbi + 10.0), 2);  // the priors' terms
      if (shift_sd > 0.0)
        cost += std::pow(2.0 / shift_sd * fit.parameters.azimuth_shift_rad, 2) +
                std::pow(2.0 / (shift_sd / 2.0) * fit.parameters.elevation_shift_rad, 2);
      for (const auto& sample : prepared)
        cost += std::pow(sample.rssi_dbm - fitter.setup().model.predict_rssi_dbm(fit.parameters, sample), 2);
      ASSERT_NEAR(cost, reference.cost_db2, 1e-6 * reference.cost_db2) << "seed " << seed;
      ASSERT_LT((fit.parameters.as_vector() - reference.parameters.as_vector()).cwiseAbs().maxCoeff(), 1e-3)
          << "seed " << seed << ": " << fit.parameters.as_vector().transpose() << " against "
          << reference.parameters.as_vector().transpose();
      if (shift_sd > 0.0) {  // the priors' information in the covariance: below each prior's variance
        ASSERT_TRUE(fit.covariance.has_value());
        EXPECT_LT((*fit.covariance)(2, 2), shift_sd * shift_sd);
        EXPECT_LT((*fit.covariance)(3, 3), shift_sd * shift_sd / 4.0);
      }
    }
  }
}

TEST(CeresPanTiltFitter, ItsCovarianceDescribesItsErrorsOverManySeeds) {
  // e^T C^-1 e of an efficient estimate is chi-square with 4 degrees of freedom: mean 4, variance 8; the
  // mean over n = 200 seeds within 4 standard errors, 4 sqrt(8 / n) = 0.8 (the linearisation aside: 60
  // samples of 1 dB noise, the truth well inside the bounds).
  PanTiltLink link;
  link.rssi_noise_db = 1.0;
  const int seeds = 200;
  double sum = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    Rng rng = make_stream(static_cast<std::uint64_t>(seed), 23);
    CeresPanTiltFitter fitter(options_for(link));
    const PanTiltFit fit = fitter.fit(testing_support::pan_tilt_samples(link, 60, rng), {});
    ASSERT_TRUE(fit.updated() && fit.covariance) << "seed " << seed;
    ASSERT_FALSE(fit.at_bound) << "seed " << seed;
    const Eigen::Vector4d error = fit.parameters.as_vector() - link.truth.as_vector();
    sum += error.dot(fit.covariance->inverse() * error);
  }
  std::printf("mean Mahalanobis norm %.3f over %d seeds\n", sum / seeds, seeds);
  EXPECT_NEAR(sum / seeds, 4.0, 4.0 * std::sqrt(8.0 / seeds));
}

TEST(CeresPanTiltFitter, SkipsNonFiniteSamplesAndWaitsForFour) {
  const PanTiltLink link;
  Rng rng = make_stream(24, 0);
  auto samples = testing_support::pan_tilt_samples(link, 6, rng);
  samples[1].rssi_dbm = NAN;
  samples[4].remote_position_m.z() = INFINITY;
  CeresPanTiltFitter fitter(options_for(link));
  const PanTiltFit fit = fitter.fit(samples, {});
  EXPECT_EQ(fit.rejected_samples, 2);
  EXPECT_EQ(fit.samples_used, 4);
  EXPECT_TRUE(fit.updated());
  samples[0].own_axis.azimuth_rad = NAN;
  const PanTiltEnvironment start{12.0, -9.0, 0.1, 0.0};
  const PanTiltFit waiting = fitter.fit(samples, start);
  EXPECT_EQ(waiting.termination, FitTermination::waiting_for_samples);
  EXPECT_EQ(waiting.parameters.as_vector(), start.as_vector());
  PanTiltEnvironment not_finite = start;
  not_finite.gain_max_dbi = NAN;
  EXPECT_EQ(fitter.fit(samples, not_finite).termination, FitTermination::failed);
}

TEST(CeresPanTiltFitter, AnAxisThatNeverMovesIsReportedSingular) {
  // The axis held on the best axis through a fixed geometry: every sample the same equation, only G_max's
  // column non-zero (dAF/dc at the axis times dc/d shift = 0): rank 1.
  const PanTiltLink link;
  const model::PanTiltAntenna own = testing_support::own_antenna_of(link);
  const Eigen::Vector3d here(0.0, 0.0, 100.0), there(300.0, 100.0, 150.0);
  const model::Pointing axis = model::optimal_pointing(here, there, own);
  std::vector<learning::PanTiltRssiSample> samples(10, {here, there, axis, -50.0});
  CeresPanTiltFitter fitter(options_for(link));
  const PanTiltFit fit = fitter.fit(samples, link.truth);
  EXPECT_LT(fit.reciprocal_condition, 1e-12);
  EXPECT_FALSE(fit.covariance.has_value());
  EXPECT_TRUE(fit.parameters.as_vector().allFinite());
}

TEST(CeresPanTiltFitter, ThePriorOnGainMinHoldsItWhereTheDataSayLittle) {
  // Probing within 0.1 rad of the axis shows little of G_min: with a 1-dB prior at -10 dBi, the estimate
  // stays within 3 prior sd of it, and its reported spread is below the prior's and the data's alone.
  PanTiltLink link;
  link.probe_rad = 0.1;
  link.rssi_noise_db = 2.0;
  link.truth.gain_min_dbi = -10.0;
  Rng rng = make_stream(25, 0);
  const auto samples = testing_support::pan_tilt_samples(link, 30, rng);
  CeresPanTiltFitterOptions options = options_for(link);
  options.setup.gain_min_prior_sd_db = 1.0;
  const PanTiltFit with_prior = CeresPanTiltFitter(options).fit(samples, {});
  EXPECT_LT(std::abs(with_prior.parameters.gain_min_dbi + 10.0), 3.0);
  ASSERT_TRUE(with_prior.covariance.has_value());
  EXPECT_LT(std::sqrt((*with_prior.covariance)(1, 1)), 1.0);  // the prior's information alone gives 1 dB
  const PanTiltFit without = CeresPanTiltFitter(options_for(link)).fit(samples, {});
  ASSERT_TRUE(without.covariance.has_value());
  EXPECT_GT(std::sqrt((*without.covariance)(1, 1)), 2.0 * std::sqrt((*with_prior.covariance)(1, 1)));
  std::printf("G_min: %.2f +- %.2f with the prior, %.2f +- %.2f without\n",
              with_prior.parameters.gain_min_dbi, std::sqrt((*with_prior.covariance)(1, 1)),
              without.parameters.gain_min_dbi, std::sqrt((*without.covariance)(1, 1)));
}

TEST(CeresPanTiltFitter, IsRegisteredAndItsOptionsAreChecked) {
  register_ceres_fitters();
  learning::PanTiltFitSetup setup;
  EXPECT_EQ(learning::make_pan_tilt_fitter("ceres-huber", setup)->name(), "ceres-huber");
  EXPECT_EQ(testing_support::rejected_field([&] { learning::make_pan_tilt_fitter("newton", setup); }),
            "fitter");
  CeresPanTiltFitterOptions options;
  options.max_iterations = 0;
  EXPECT_EQ(testing_support::rejected_field([&] { CeresPanTiltFitter fitter(options); }), "max_iterations");
  options = {};
  options.loss_scale_db = 0.0;
  EXPECT_EQ(testing_support::rejected_field([&] { CeresPanTiltFitter fitter(options); }), "loss_scale_db");
  options = {};
  options.setup.rssi_noise_sigma_db = -1.0;
  EXPECT_EQ(testing_support::rejected_field([&] { CeresPanTiltFitter fitter(options); }),
            "setup.rssi_noise_sigma_db");
  options = {};
  options.setup.bounds.elevation_shift_limit_rad = 2.0;
  EXPECT_EQ(testing_support::rejected_field([&] { CeresPanTiltFitter fitter(options); }),
            "setup.bounds.elevation_shift_limit_rad");
}

}  // namespace
}  // namespace acda::solvers::ceres
