// The 3-D RSSI model of a fit: model::rssi_dbm's 3-D link with the remote at its optimum (a direct
// evaluation), its Jacobian against central differences, the 2-D RssiModel on the horizontal cut, continuity
// across +-pi, the known remote pattern, and the bounds.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/pan_tilt_samples.hpp"
#include "../support/rejected_field.hpp"
#include "acda/learning/pan_tilt_rssi_model.hpp"
#include "acda/model/angles.hpp"

namespace acda::learning {
namespace {

using testing_support::PanTiltLink;

TEST(PanTiltRssiModel, IsTheThreeDimensionalLinkWithTheRemoteAtItsOptimum) {
  const PanTiltLink link;
  Rng rng = make_stream(3, 0);
  const PanTiltRssiModel model = testing_support::model_of(link);
  // The samples' RSSI is model::rssi_dbm with the remote on its own best axis (gain G_max): the model's.
  for (const PanTiltRssiSample& sample : testing_support::pan_tilt_samples(link, 40, rng))
    ASSERT_NEAR(model.predict_rssi_dbm(link.truth, model.prepare(sample)), sample.rssi_dbm, 1e-9);
}

TEST(PanTiltRssiModel, ItsJacobianIsTheCentralDifference) {
  PanTiltLink link;
  Rng rng = make_stream(4, 0);
  const PanTiltRssiModel model = testing_support::model_of(link);
  for (const learning::RemoteAntennaModel remote :
       {RemoteAntennaModel::same_type, RemoteAntennaModel::known_pattern}) {
    PanTiltRssiModel fitted = model;
    fitted.remote_model = remote;
    for (const PanTiltRssiSample& sample : testing_support::pan_tilt_samples(link, 30, rng)) {
      const PreparedPanTiltSample prepared = fitted.prepare(sample);
      Eigen::RowVector4d jacobian;
      fitted.predict_rssi_dbm(link.truth, prepared, &jacobian);
      for (int p = 0; p < 4; ++p) {
        const double h = p < 2 ? 1e-4 : 1e-6;
        Eigen::Vector4d up = link.truth.as_vector(), down = up;
        up[p] += h;
        down[p] -= h;
        const double difference = (fitted.predict_rssi_dbm(PanTiltEnvironment::from_vector(up), prepared) -
                                   fitted.predict_rssi_dbm(PanTiltEnvironment::from_vector(down), prepared)) /
                                  (2.0 * h);
        ASSERT_NEAR(jacobian[p], difference, 1e-5 * std::max(1.0, std::abs(difference))) << "column " << p;
      }
    }
  }
}

TEST(PanTiltRssiModel, OnTheHorizontalCutItIsTheTwoDimensionalModel) {
  // Both UAVs at one altitude, the axis level, no elevation shift: the 2-D RssiModel (eqs. 10-13) with the
  // remote at its optimum, its value and its three columns.
  const PanTiltLink link;
  RssiModel flat;
  flat.link = link.link;
  const PanTiltRssiModel model = testing_support::model_of(link);
  const EnvironmentParameters flat_truth{link.truth.gain_max_dbi, link.truth.gain_min_dbi,
                                         link.truth.azimuth_shift_rad};
  const PanTiltEnvironment level{link.truth.gain_max_dbi, link.truth.gain_min_dbi,
                                 link.truth.azimuth_shift_rad, 0.0};
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector2d here(3.0 * k, -2.0 * k),
        there(200.0 * std::cos(0.4 * k), 150.0 * std::sin(0.4 * k));
    const double heading = model::wrap_angle(0.7 * k);
    RssiSample flat_sample;
    flat_sample.own_position_m = here;
    flat_sample.remote_position_m = there;
    flat_sample.own_antenna_heading_rad = heading;
    flat_sample.rssi_dbm = -60.0;
    const PanTiltRssiSample sample{
        {here.x(), here.y(), 100.0}, {there.x(), there.y(), 100.0}, {heading, 0.0}, -60.0};
    Eigen::RowVector3d flat_jacobian;
    Eigen::RowVector4d jacobian;
    const double expected = flat.predict_rssi_dbm(flat_truth, flat_sample, flat_jacobian);
    ASSERT_NEAR(model.predict_rssi_dbm(level, model.prepare(sample), &jacobian), expected, 1e-9) << k;
    for (int p = 0; p < 3; ++p)
      ASSERT_NEAR(jacobian[p], flat_jacobian[p], 1e-9) << "column " << p << ", sample " << k;
  }
}

TEST(PanTiltRssiModel, IsContinuousAcrossPlusMinusPi) {
  // The line of sight at azimuth pi - 0.01, the axis at -pi + 0.02 (0.03 rad round the back): the same
  // value as with the axis unwrapped to pi + 0.02.
  const PanTiltRssiModel model;
  const Eigen::Vector3d here(0.0, 0.0, 50.0);
  const Eigen::Vector3d there(300.0 * std::cos(model::kPi - 0.01), 300.0 * std::sin(model::kPi - 0.01), 80.0);
  const PanTiltEnvironment parameters{12.0, -9.0, 0.02, 0.05};
  const PanTiltRssiSample wrapped{here, there, {-model::kPi + 0.02, 0.1}, -50.0};
  const PanTiltRssiSample unwrapped{here, there, {model::kPi + 0.02, 0.1}, -50.0};
  Eigen::RowVector4d a, b;
  EXPECT_NEAR(model.predict_rssi_dbm(parameters, model.prepare(wrapped), &a),
              model.predict_rssi_dbm(parameters, model.prepare(unwrapped), &b), 1e-12);
  EXPECT_TRUE(a.isApprox(b, 1e-12));
  EXPECT_GT(model.predict_rssi_dbm(parameters, model.prepare(wrapped)),
            model.predict_rssi_dbm(parameters, model.prepare({here, there, {0.0, 0.1}, -50.0})) + 10.0);
}

TEST(PanTiltRssiModel, AKnownRemoteAddsItsPatternsMaximum) {
  PanTiltRssiModel same;
  PanTiltRssiModel known = same;
  known.remote_model = RemoteAntennaModel::known_pattern;
  known.remote_pattern.gain_max_dbi = 7.5;
  const PanTiltRssiSample sample{{0, 0, 40}, {100, 50, 90}, {0.4, 0.3}, -55.0};
  const PanTiltEnvironment parameters{11.0, -8.0, 0.0, 0.0};
  Eigen::RowVector4d same_jacobian, known_jacobian;
  const double with_learned = same.predict_rssi_dbm(parameters, same.prepare(sample), &same_jacobian);
  const double with_known = known.predict_rssi_dbm(parameters, known.prepare(sample), &known_jacobian);
  EXPECT_NEAR(with_known - with_learned, 7.5 - 11.0, 1e-12);
  EXPECT_NEAR(same_jacobian[0] - known_jacobian[0], 1.0, 1e-15);
}

TEST(PanTiltRssiModel, TheBoundsClampAndRefuseBadLimits) {
  PanTiltBounds bounds;
  const Eigen::Vector4d clamped = bounds.clamp({20.0, -50.0, 1.0, -1.0});
  EXPECT_EQ(clamped, Eigen::Vector4d(13.0, -40.0, bounds.horizontal.environment_shift_limit_rad,
                                     -bounds.elevation_shift_limit_rad));
  EXPECT_TRUE(bounds.on_bound(clamped));
  EXPECT_FALSE(bounds.on_bound({10.0, -10.0, 0.0, 0.0}));
  bounds.elevation_shift_limit_rad = model::kPi / 2.0;
  EXPECT_EQ(testing_support::rejected_field([&] { bounds.validate("b."); }), "b.elevation_shift_limit_rad");
  bounds.elevation_shift_limit_rad = NAN;
  EXPECT_EQ(testing_support::rejected_field([&] { bounds.validate("b."); }), "b.elevation_shift_limit_rad");
  PanTiltRssiSample sample;
  EXPECT_TRUE(sample.is_finite());
  sample.own_axis.elevation_rad = NAN;
  EXPECT_FALSE(sample.is_finite());
}

}  // namespace
}  // namespace acda::learning
