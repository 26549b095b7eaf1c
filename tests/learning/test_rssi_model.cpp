// The fitters' RSSI model against the simulator's (model::rssi_dbm) and its Jacobian against differences.
#include <cmath>

#include <gtest/gtest.h>

#include "../support/rejected_field.hpp"
#include "acda/error.hpp"
#include "acda/learning/rssi_model.hpp"
#include "acda/learning/synthetic_samples.hpp"
#include "acda/model/angles.hpp"

namespace acda::learning {
namespace {

const EnvironmentParameters kTruth{11.0, -8.0, 0.25};

TEST(RssiModel, SameTypeMatchesTheSimulatorModel) {
  for (const bool record_remote : {false, true}) {
    SyntheticLinkOptions link = same_type_link(kTruth);
    link.record_remote_heading = record_remote;
    Rng rng = make_stream(1, 0);
    const RssiModel model = rssi_model_of(link, RemoteAntennaModel::same_type);
    for (const RssiSample& sample : synthetic_samples(link, 30, rng))
      EXPECT_NEAR(model.predict_rssi_dbm(kTruth, sample), sample.rssi_dbm, 1e-9);
  }
}

TEST(RssiModel, KnownRemotePatternMatchesTheSimulatorModel) {
  SyntheticLinkOptions link = same_type_link(kTruth);
  link.remote_antenna.pattern.gain_max_dbi = 16.0;  // another type of antenna at the remote end
  link.remote_antenna.pattern.gain_min_dbi = -4.0;
  Rng rng = make_stream(2, 0);
  const RssiModel model = rssi_model_of(link, RemoteAntennaModel::known_pattern);
  for (const RssiSample& sample : synthetic_samples(link, 30, rng))
    EXPECT_NEAR(model.predict_rssi_dbm(kTruth, sample), sample.rssi_dbm, 1e-9);
}

TEST(RssiModel, OwnAntennaFeedsTheSimulatorModel) {
  const RssiModel model;
  const model::AntennaInEnvironment antenna = model.own_antenna(kTruth);
  EXPECT_EQ(antenna.pattern.gain_max_dbi, kTruth.gain_max_dbi);
  EXPECT_EQ(antenna.pattern.gain_min_dbi, kTruth.gain_min_dbi);
  EXPECT_EQ(antenna.environment_shift_rad, kTruth.environment_shift_rad);
}

TEST(RssiModel, JacobianMatchesCentralDifferences) {
  for (const auto remote : {RemoteAntennaModel::same_type, RemoteAntennaModel::known_pattern}) {
    SyntheticLinkOptions link = same_type_link(kTruth);
    link.record_remote_heading = true;
    link.remote_antenna.environment_shift_rad = 0.1;  // the model's remote shift differs from the pointing
    Rng rng = make_stream(3, 0);
    RssiModel model = rssi_model_of(link, remote);
    model.remote_antenna.environment_shift_rad = -0.3;
    for (const RssiSample& sample : synthetic_samples(link, 20, rng)) {
      Eigen::RowVector3d jacobian;
      model.predict_rssi_dbm(kTruth, sample, jacobian);
      for (int i = 0; i < 3; ++i) {
        const double h = 1e-6;
        Eigen::Vector3d up = kTruth.as_vector(), down = up;
        up[i] += h;
        down[i] -= h;
        const double difference = (model.predict_rssi_dbm(EnvironmentParameters::from_vector(up), sample) -
                                   model.predict_rssi_dbm(EnvironmentParameters::from_vector(down), sample)) /
                                  (2 * h);
        EXPECT_NEAR(jacobian[i], difference, 1e-6) << to_string(remote) << ", parameter " << i;
      }
    }
  }
}

TEST(RssiModel, RemoteModelNames) {
  EXPECT_EQ(remote_antenna_model_from_name("remote", "known_pattern"), RemoteAntennaModel::known_pattern);
  try {
    remote_antenna_model_from_name("learning.remote_model", "mirror");
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "learning.remote_model");
    EXPECT_NE(std::string(error.what()).find("same_type, known_pattern"), std::string::npos);
  }
}

TEST(ParameterBounds, ClampAndValidate) {
  const ParameterBounds bounds;
  const Eigen::Vector3d clamped = bounds.clamp({20.0, -50.0, -1.0});
  EXPECT_EQ(clamped, Eigen::Vector3d(13.0, -40.0, -bounds.environment_shift_limit_rad));
  EXPECT_TRUE(bounds.on_bound(clamped));
  EXPECT_FALSE(bounds.on_bound({10.0, -10.0, 0.1}));
  EXPECT_NEAR(bounds.environment_shift_limit_rad, 20.0 * model::kPi / 180.0, 1e-15);
  ParameterBounds bad;
  bad.gain_min_upper_dbi = 5.0;  // would allow G_min > G_max
  EXPECT_EQ(testing_support::rejected_field([&] { bad.validate("bounds."); }), "bounds.gain_min_upper_dbi");
}

TEST(RssiSample, NonFiniteNumbersAreFound) {
  RssiSample sample;
  EXPECT_TRUE(sample.is_finite());
  sample.remote_antenna_heading_rad = std::nan("");
  EXPECT_FALSE(sample.is_finite());
  sample.remote_antenna_heading_rad.reset();
  sample.own_position_m.x() = INFINITY;
  EXPECT_FALSE(sample.is_finite());
}

}  // namespace
}  // namespace acda::learning
