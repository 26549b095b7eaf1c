// Newton's method on three samples (the paper's learning step): truth from model::rssi_dbm.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include "../support/rejected_field.hpp"
#include "acda/error.hpp"
#include "acda/learning/synthetic_samples.hpp"
#include "acda/solvers/newton/newton_fitter.hpp"

namespace acda::solvers::newton {
namespace {

using learning::EnvironmentParameters;
using learning::FitTermination;
using learning::RssiSample;

const EnvironmentParameters kTruth{11.0, -8.0, 0.25};

NewtonFitterOptions options_for(const learning::SyntheticLinkOptions& link) {
  NewtonFitterOptions options;
  options.setup.model = learning::rssi_model_of(link, learning::RemoteAntennaModel::same_type);
  return options;
}

std::vector<RssiSample> samples(const learning::SyntheticLinkOptions& link, int count, std::uint64_t seed) {
  Rng rng = make_stream(seed, 0);
  return learning::synthetic_samples(link, count, rng);
}

TEST(NewtonFitter, RecoversTheTruthFromThreeNoiseFreeSamples) {
  const auto link = learning::same_type_link(kTruth);
  NewtonFitter fitter(options_for(link));  // cold start: datasheet gains, no shift
  learning::FitSummary summary;
  for (const RssiSample& sample : samples(link, 3, 1))
    summary = fitter.update(sample);
  ASSERT_EQ(summary.termination, FitTermination::converged) << summary;
  EXPECT_TRUE((fitter.parameters().as_vector() - kTruth.as_vector()).cwiseAbs().maxCoeff() < 1e-6) << summary;
  EXPECT_LT(summary.final_rms_residual_db, 1e-9);
  EXPECT_EQ(summary.samples_used, 3);
  EXPECT_GT(summary.reciprocal_condition, 0.0);
  ASSERT_TRUE(summary.covariance.has_value());
}

TEST(NewtonFitter, TracksTheTruthOverAStream) {
  const auto link = learning::same_type_link(kTruth);
  NewtonFitter fitter(options_for(link));
  int updates = 0;
  for (const RssiSample& sample : samples(link, 40, 2)) {
    const learning::FitSummary summary = fitter.update(sample);
    if (!summary.updated())
      continue;
    ++updates;
    EXPECT_TRUE((summary.parameters.as_vector() - kTruth.as_vector()).cwiseAbs().maxCoeff() < 1e-6)
        << summary;
  }
  EXPECT_EQ(updates, 38);
  EXPECT_EQ(fitter.totals().fits, 38);
  EXPECT_EQ(fitter.totals().failures, 0);
}

TEST(NewtonFitter, NoisyEstimatesSpreadAsTheLinearisedCovarianceSays) {
  // With small noise the three-sample solution is p + J^-1 e, so (p_hat - p)^T C^-1 (p_hat - p) with
  // C = sigma^2 (J^T J)^-1 is chi-square with 3 degrees of freedom: mean 3, sd of the mean sqrt(6/n).
  constexpr double kNoiseDb = 0.05;
  constexpr int kSeeds = 600;
  auto link = learning::same_type_link(kTruth);
  link.rssi_noise_sigma_db = kNoiseDb;
  NewtonFitterOptions options = options_for(link);
  options.setup.initial_guess = kTruth;
  options.setup.rssi_noise_sigma_db = kNoiseDb;
  double sum = 0.0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    NewtonFitter fitter(options);
    learning::FitSummary summary;
    for (const RssiSample& sample : samples(link, 3, 100 + seed))
      summary = fitter.update(sample);
    ASSERT_TRUE(summary.covariance.has_value());
    const Eigen::Vector3d error = summary.parameters.as_vector() - kTruth.as_vector();
    sum += error.dot(summary.covariance->ldlt().solve(error));
  }
  std::printf("normalised squared error over %d seeds: %.3f (chi-square(3) mean 3)\n", kSeeds, sum / kSeeds);
  EXPECT_NEAR(sum / kSeeds, 3.0, 4.0 * std::sqrt(6.0 / kSeeds));
}

TEST(NewtonFitter, ThreeIdenticalSamplesAreDetectedAndCounted) {
  const auto link = learning::same_type_link(kTruth);
  const RssiSample sample = samples(link, 1, 3).front();
  for (const auto handling : {IllConditionedStep::damp, IllConditionedStep::skip}) {
    NewtonFitterOptions options = options_for(link);
    options.ill_conditioned_step = handling;
    NewtonFitter fitter(options);
    learning::FitSummary summary;
    for (int i = 0; i < 3; ++i)
      summary = fitter.update(sample);
    EXPECT_GE(summary.ill_conditioned_steps, 1) << summary;
    EXPECT_EQ(fitter.totals().ill_conditioned_steps, summary.ill_conditioned_steps);
    EXPECT_TRUE(summary.parameters.as_vector().allFinite());
    EXPECT_FALSE(summary.covariance.has_value());
    if (handling == IllConditionedStep::skip) {
      EXPECT_EQ(summary.termination, FitTermination::ill_conditioned);
      EXPECT_EQ(summary.parameters.as_vector(), EnvironmentParameters{}.as_vector());
      EXPECT_EQ(fitter.totals().failures, 1);
    } else {  // the damped steps fit the one equation: the prediction meets the measurement
      EXPECT_NEAR(fitter.predict_rssi_dbm(sample), sample.rssi_dbm, 1e-6) << summary;
    }
  }
}

TEST(NewtonFitter, SteadyPointingAtTheOptimumIsIllConditioned) {
  auto link = learning::same_type_link(kTruth);
  link.aim_offset_rad = kTruth.environment_shift_rad;
  link.sweep_amplitude_rad = 0.0;
  // Every sample has the same offset gamma - theta, at any estimate: the three rows of J are equal.
  NewtonFitter fitter(options_for(link));
  for (const RssiSample& sample : samples(link, 10, 4))
    fitter.update(sample);
  EXPECT_GE(fitter.totals().ill_conditioned_steps, 1);
  // The one equation is met by a wrong shift (here of the wrong sign) with G_max traded against it.
  std::printf("steady at the optimum, Newton learned %s\n",
              fitter.update(samples(link, 11, 4).back()).brief_report().c_str());
  EXPECT_GT(std::abs(fitter.parameters().environment_shift_rad - kTruth.environment_shift_rad), 0.1);
  EXPECT_TRUE(fitter.parameters().as_vector().allFinite());
  EXPECT_EQ(fitter.totals().failures, 0);  // damped steps: the RSSI is fitted, the parameters are not learned
  const auto probe = samples(link, 12, 4).back();
  EXPECT_NEAR(fitter.predict_rssi_dbm(probe), probe.rssi_dbm, 1e-3);
}

TEST(NewtonFitter, BoundsHoldWhenTheTruthIsOutside) {
  const EnvironmentParameters outside{15.0, -8.0, 0.5};  // above the datasheet, beyond 20 degrees
  const auto link = learning::same_type_link(outside);
  NewtonFitter fitter(options_for(link));
  const learning::ParameterBounds& bounds = fitter.setup().bounds;
  for (const RssiSample& sample : samples(link, 20, 5)) {
    const learning::FitSummary summary = fitter.update(sample);
    const Eigen::Vector3d p = summary.parameters.as_vector();
    EXPECT_TRUE((p.array() >= bounds.lower().array()).all() && (p.array() <= bounds.upper().array()).all())
        << summary;
  }
  EXPECT_TRUE(fitter.setup().bounds.on_bound(fitter.parameters().as_vector()));
}

TEST(NewtonFitter, NonFiniteSamplesAreRejected) {
  const auto link = learning::same_type_link(kTruth);
  auto stream = samples(link, 4, 6);
  stream[1].rssi_dbm = std::nan("");
  NewtonFitter fitter(options_for(link));
  std::vector<FitTermination> terminations;
  for (const RssiSample& sample : stream)
    terminations.push_back(fitter.update(sample).termination);
  EXPECT_EQ(terminations[1], FitTermination::rejected_sample);
  EXPECT_EQ(terminations[2], FitTermination::waiting_for_samples);  // the NaN did not enter the window
  EXPECT_EQ(terminations[3], FitTermination::converged);
  EXPECT_EQ(fitter.totals().rejected_samples, 1);
  EXPECT_TRUE((fitter.parameters().as_vector() - kTruth.as_vector()).cwiseAbs().maxCoeff() < 1e-6);
}

TEST(NewtonFitter, OptionsAreValidatedNamingTheField) {
  NewtonFitterOptions options;
  options.min_reciprocal_condition = 2.0;
  EXPECT_EQ(testing_support::rejected_field([&] { NewtonFitter fitter(options); }),
            "min_reciprocal_condition");
  options = {};
  options.setup.bounds.environment_shift_limit_rad = -1.0;
  EXPECT_THROW(NewtonFitter{options}, InvalidArgument);
  EXPECT_EQ(ill_conditioned_step_from_name("newton.ill_conditioned_step", "skip"), IllConditionedStep::skip);
  EXPECT_THROW(ill_conditioned_step_from_name("newton.ill_conditioned_step", "ignore"), InvalidArgument);
}

TEST(NewtonFitter, SummaryPrintsItself) {
  NewtonFitter fitter;
  const learning::FitSummary summary = fitter.update(RssiSample{});
  EXPECT_NE(summary.full_report().find("waiting_for_samples"), std::string::npos);
  EXPECT_NE(summary.brief_report().find("G_max"), std::string::npos);
}

}  // namespace
}  // namespace acda::solvers::newton
