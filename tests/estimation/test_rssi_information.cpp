// The Fisher information of one RSSI reading about the remote position against a finite-difference check of
// the model's log-likelihood, its closed form at the optimal aims, and the geometry's edge cases.
#include "acda/estimation/rssi_information.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/LU>

#include "acda/model/angles.hpp"

namespace acda::estimation {
namespace {

RssiModel paper_rssi() {
  RssiModel rssi;
  rssi.local_antenna.environment_shift_rad = 0.3;
  rssi.remote_antenna.environment_shift_rad = -0.2;
  rssi.noise_std_db = 2.0;
  return rssi;
}

/// Central differences of predicted_rssi_dbm in x and y.
Eigen::RowVector2d difference_gradient(const RssiModel& rssi, const LinkGeometry& g, const Eigen::Vector2d& p,
                                       double h) {
  Eigen::RowVector2d d;
  for (int i = 0; i < 2; ++i) {
    Eigen::Vector2d step = Eigen::Vector2d::Zero();
    step[i] = h;
    d[i] = (predicted_rssi_dbm(rssi, g, p + step) - predicted_rssi_dbm(rssi, g, p - step)) / (2.0 * h);
  }
  return d;
}

TEST(RssiInformation, GradientMatchesCentralDifferencesOverRandomGeometries) {
  const RssiModel rssi = paper_rssi();
  std::mt19937_64 engine(19);
  std::uniform_real_distribution<double> coordinate(-300.0, 300.0), angle(-model::kPi, model::kPi);
  for (int trial = 0; trial < 200; ++trial) {
    LinkGeometry g;
    g.local_position_m = Eigen::Vector2d(coordinate(engine), coordinate(engine));
    g.local_antenna_heading_rad = angle(engine);
    g.remote_antenna_heading_rad = angle(engine);
    const Eigen::Vector2d p(coordinate(engine), coordinate(engine));
    if ((p - g.local_position_m).norm() < 5.0)
      continue;
    const Eigen::RowVector2d analytic = rssi_position_gradient(rssi, g, p);
    const Eigen::RowVector2d numeric = difference_gradient(rssi, g, p, 1e-4);
    EXPECT_LT((analytic - numeric).norm(), 1e-6 * (1.0 + numeric.norm())) << "trial " << trial;
  }
}

TEST(RssiInformation, GradientIsContinuousWhereTheBearingCrossesPi) {
  // The remote straight behind the local UAV: the bearing jumps from +pi to -pi between y = +-1e-3, the
  // RSSI does not (the gain is periodic in the offset), and neither does the gradient.
  const RssiModel rssi = paper_rssi();
  LinkGeometry g;
  g.local_antenna_heading_rad = 3.0;
  g.remote_antenna_heading_rad = 0.1;
  for (const double y : {1e-3, -1e-3, 0.0}) {
    const Eigen::Vector2d p(-40.0, y);
    EXPECT_LT((rssi_position_gradient(rssi, g, p) - difference_gradient(rssi, g, p, 1e-4)).norm(), 1e-6) << y;
  }
  // Across the cut the gradient changes by its smooth variation only (a jump would not shrink with the gap).
  EXPECT_LT((rssi_position_gradient(rssi, g, {-40.0, 1e-7}) - rssi_position_gradient(rssi, g, {-40.0, -1e-7}))
                .norm(),
            1e-7);  // the gradient itself is about 0.1 dB/m
}

TEST(RssiInformation, FisherInformationIsTheHessianOfTheNegativeLogLikelihoodAtTheTruth) {
  // -log p(z | p) = (z - h(p))^2 / (2 sigma^2) + const; at z = h(p0) its Hessian at p0 is g^T g / sigma^2
  // (the term with the second derivative of h is multiplied by z - h(p0) = 0).
  const RssiModel rssi = paper_rssi();
  LinkGeometry g;
  g.local_position_m = Eigen::Vector2d(3.0, -2.0);
  g.local_antenna_heading_rad = 0.5;
  g.remote_antenna_heading_rad = -2.4;
  const Eigen::Vector2d p0(35.0, 20.0);
  const double z = predicted_rssi_dbm(rssi, g, p0), s2 = rssi.noise_std_db * rssi.noise_std_db;
  const auto negative_log_likelihood = [&](const Eigen::Vector2d& p) {
    const double r = z - predicted_rssi_dbm(rssi, g, p);
    return r * r / (2.0 * s2);
  };
  const double h = 1e-3;
  Eigen::Matrix2d hessian;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      Eigen::Vector2d ei = Eigen::Vector2d::Zero(), ej = Eigen::Vector2d::Zero();
      ei[i] = h;
      ej[j] = h;
      hessian(i, j) = (negative_log_likelihood(p0 + ei + ej) - negative_log_likelihood(p0 + ei - ej) -
                       negative_log_likelihood(p0 - ei + ej) + negative_log_likelihood(p0 - ei - ej)) /
                      (4.0 * h * h);
    }
  const Eigen::Matrix2d information = rssi_position_information(rssi, g, p0);
  EXPECT_LT((information - hessian).norm(), 1e-5 * information.norm()) << information << "\n" << hessian;
  EXPECT_NEAR(information.determinant(), 0.0, 1e-12 * information.squaredNorm());  // rank 1
}

TEST(RssiInformation, AtTheOptimalAimsOnlyThePathLossInformsAlongTheLineOfSight) {
  // Both antennas on their optimum: dAF/da = 0 there, so only -20 log10(d) varies: g = -20 / (d ln 10) along
  // the line of sight.
  const RssiModel rssi = paper_rssi();
  LinkGeometry g;
  const Eigen::Vector2d p(40.0 * std::cos(0.7), 40.0 * std::sin(0.7));
  g.local_antenna_heading_rad = model::optimal_antenna_heading(g.local_position_m, p, 0.3);
  g.remote_antenna_heading_rad = model::optimal_antenna_heading(p, g.local_position_m, -0.2);
  const double slope = 20.0 / (40.0 * std::log(10.0));
  const Eigen::RowVector2d expected = -slope * Eigen::RowVector2d(std::cos(0.7), std::sin(0.7));
  EXPECT_LT((rssi_position_gradient(rssi, g, p) - expected).norm(), 1e-12);
  const Eigen::Matrix2d information = rssi_position_information(rssi, g, p);
  EXPECT_NEAR(information.trace(), slope * slope / 4.0, 1e-15);
}

TEST(RssiInformation, InsideTheDistanceClampOnlyTheBearingInformsAndCoincidentUavsTellNothing) {
  RssiModel rssi = paper_rssi();
  rssi.link.min_distance_m = 10.0;
  LinkGeometry g;
  g.local_antenna_heading_rad = 1.0;
  const Eigen::Vector2d p(5.0, 0.0);  // inside the clamp: only the gains vary, across the line of sight
  const Eigen::RowVector2d gradient = rssi_position_gradient(rssi, g, p);
  EXPECT_EQ(gradient[0], 0.0);
  EXPECT_NE(gradient[1], 0.0);
  EXPECT_LT((gradient - difference_gradient(rssi, g, p, 1e-5)).norm(), 1e-6);
  EXPECT_EQ(rssi_position_gradient(rssi, g, Eigen::Vector2d::Zero()), Eigen::RowVector2d::Zero());
  EXPECT_EQ(rssi_position_information(rssi, g, Eigen::Vector2d::Zero()), Eigen::Matrix2d::Zero());
}

}  // namespace
}  // namespace acda::estimation
