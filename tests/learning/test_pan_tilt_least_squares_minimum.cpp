// The 3-D fit's global reference: the truth from noise-free samples of model::rssi_dbm's link, a cost no
// higher than the truth's or any other point's with noise, and its bad input refused.
#include <gtest/gtest.h>

#include <boost/random/uniform_real_distribution.hpp>

#include "../support/pan_tilt_samples.hpp"
#include "../support/rejected_field.hpp"
#include "acda/learning/pan_tilt_least_squares_minimum.hpp"

namespace acda::learning {
namespace {

using testing_support::PanTiltLink;

double cost_at(const PanTiltRssiModel& model, const PanTiltEnvironment& p,
               const std::vector<PanTiltRssiSample>& samples) {
  double sum = 0.0;
  for (const PanTiltRssiSample& s : samples) {
    const double r = s.rssi_dbm - model.predict_rssi_dbm(p, model.prepare(s));
    sum += r * r;
  }
  return sum;
}

TEST(PanTiltLeastSquaresMinimum, FindsTheTruthFromNoiseFreeSamples) {
  const PanTiltLink link;
  Rng rng = make_stream(11, 0);
  const auto samples = testing_support::pan_tilt_samples(link, 30, rng);
  const PanTiltLeastSquaresMinimum minimum =
      pan_tilt_least_squares_minimum(testing_support::model_of(link), samples, PanTiltBounds{});
  EXPECT_LT(minimum.rms_residual_db, 1e-6);
  EXPECT_LT((minimum.parameters.as_vector() - link.truth.as_vector()).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(PanTiltLeastSquaresMinimum, WithNoiseNoPointOfTheBoxCostsLess) {
  PanTiltLink link;
  link.rssi_noise_db = 2.0;
  Rng rng = make_stream(12, 0);
  const auto samples = testing_support::pan_tilt_samples(link, 40, rng);
  const PanTiltRssiModel model = testing_support::model_of(link);
  const PanTiltBounds bounds;
  const PanTiltLeastSquaresMinimum minimum = pan_tilt_least_squares_minimum(model, samples, bounds);
  EXPECT_NEAR(minimum.cost_db2, cost_at(model, minimum.parameters, samples), 1e-9 * minimum.cost_db2);
  EXPECT_LE(minimum.cost_db2, cost_at(model, link.truth, samples));
  boost::random::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Vector4d lower = bounds.lower(), upper = bounds.upper();
  for (int trial = 0; trial < 2000; ++trial) {
    Eigen::Vector4d p;
    for (int i = 0; i < 4; ++i)
      p[i] = lower[i] + (upper[i] - lower[i]) * unit(rng);
    ASSERT_LE(minimum.cost_db2, cost_at(model, PanTiltEnvironment::from_vector(p), samples)) << p.transpose();
  }
}

TEST(PanTiltLeastSquaresMinimum, TheProfileFitterIsRegisteredAndReturnsIt) {
  const PanTiltLink link;
  Rng rng = make_stream(13, 0);
  auto samples = testing_support::pan_tilt_samples(link, 20, rng);
  samples[3].rssi_dbm = NAN;
  PanTiltFitSetup setup;
  setup.model = testing_support::model_of(link);
  const std::unique_ptr<PanTiltFitter> fitter = make_pan_tilt_fitter(kProfileFitterName, setup);
  const PanTiltFit fit = fitter->fit(samples, {});
  EXPECT_EQ(fit.termination, FitTermination::converged);
  EXPECT_EQ(fit.rejected_samples, 1);
  EXPECT_LT((fit.parameters.as_vector() - link.truth.as_vector()).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_EQ(testing_support::rejected_field([&] { make_profile_fitter(setup, 2); }), "grid_points");
}

TEST(PanTiltLeastSquaresMinimum, RefusesBadInput) {
  const PanTiltRssiModel model;
  std::vector<PanTiltRssiSample> samples;
  EXPECT_EQ(testing_support::rejected_field([&] { pan_tilt_least_squares_minimum(model, samples, {}); }),
            "samples");
  samples.push_back({});
  samples.back().rssi_dbm = NAN;
  EXPECT_EQ(testing_support::rejected_field([&] { pan_tilt_least_squares_minimum(model, samples, {}); }),
            "samples");
  samples.back().rssi_dbm = -60.0;
  EXPECT_EQ(testing_support::rejected_field([&] { pan_tilt_least_squares_minimum(model, samples, {}, 2); }),
            "grid_points");
}

}  // namespace
}  // namespace acda::learning
