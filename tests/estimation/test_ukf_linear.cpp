// The UKF on a linear-Gaussian model equals the Kalman filter (written here, independently) to 1e-10: the
// unscented transform is exact for linear maps, whatever its scheme. The closed-form update of a model that
// declares its linear map gives the sigma points' numbers up to rounding, and the Kalman update's.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "acda/estimation/measurement_models.hpp"
#include "acda/estimation/smooth_turn_process.hpp"
#include "acda/estimation/ukf.hpp"

namespace acda::estimation {
namespace {

struct LinearMeasurement {
  static constexpr int kSize = 2;
  Eigen::Matrix<double, 2, 4> h;
  Matrix<2> r;
  Vector<2> predict(const Vector<4>& x) const { return h * x; }
  Matrix<2> noise_covariance() const { return r; }
  AngleComponents<2> angles() const { return {}; }
};

void run_against_kalman(const uq::UnscentedOptions& scheme) {
  Matrix<4> f;
  f << 1, 0, 1, 0, 0, 1, 0, 1, 0, 0, 1, 0.1, 0, 0, -0.1, 1;
  Matrix<4> q = Matrix<4>::Identity() * 0.01;
  q(0, 1) = q(1, 0) = 0.002;
  LinearMeasurement model{Eigen::Matrix<double, 2, 4>::Zero(), Matrix<2>::Identity() * 0.5};
  model.h << 1, 0, 0, 0, 0.3, 1, 0, 0;
  model.r(0, 1) = model.r(1, 0) = 0.1;

  UkfOptions options;
  options.sigma_points = scheme;
  UnscentedKalmanFilter<4> ukf(options);
  Vector<4> x(1, 2, 0.5, -0.3);
  Matrix<4> p = Matrix<4>::Identity() * 2.0;
  p(0, 2) = p(2, 0) = 0.5;
  ukf.initialize(x, p);
  for (int k = 0; k < 50; ++k) {
    const Vector<2> z(std::sin(0.3 * k) * 5.0, 0.1 * k);
    // Kalman filter.
    x = f * x;
    p = f * p * f.transpose() + q;
    const Matrix<2> s = model.h * p * model.h.transpose() + model.r;
    const Eigen::Matrix<double, 4, 2> k_gain = p * model.h.transpose() * s.inverse();
    x = x + k_gain * (z - model.h * x);
    p = (Matrix<4>::Identity() - k_gain * model.h) * p;
    // UKF.
    ukf.predict([&](const Vector<4>& state) { return Vector<4>(f * state); }, q);
    ASSERT_TRUE(ukf.update(model, z).accepted);
    EXPECT_LT((ukf.mean() - x).cwiseAbs().maxCoeff(), 1e-10) << "step " << k;
    EXPECT_LT((ukf.covariance() - p).cwiseAbs().maxCoeff(), 1e-10) << "step " << k;
  }
}

TEST(UkfLinear, JulierEqualsKalmanFilter) {
  run_against_kalman({});
}

TEST(UkfLinear, JulierWithKappaOneEqualsKalmanFilter) {
  uq::UnscentedOptions scheme;
  scheme.kappa = 1.0;
  run_against_kalman(scheme);
}

TEST(UkfLinear, MerweEqualsKalmanFilter) {
  uq::UnscentedOptions scheme;
  scheme.scheme = uq::SigmaPointScheme::kMerwe;
  scheme.alpha = 0.5;
  run_against_kalman(scheme);
}

/// The GPS model without its linear map: updated through the sigma points.
struct GpsThroughSigmaPoints {
  static constexpr int kSize = 2;
  GpsMeasurement<3> gps;
  Vector<2> predict(const Vector<3>& state) const { return gps.predict(state); }
  Matrix<2> noise_covariance() const { return gps.noise_covariance(); }
  AngleComponents<2> angles() const { return {}; }
};

/// A random covariance of [x, y, heading]: A A^T + a floor, with heading standard deviation about
/// `heading_std_rad`.
Matrix<3> random_covariance(std::mt19937& rng, double heading_std_rad) {
  std::uniform_real_distribution<double> entry(-1.0, 1.0);
  Matrix<3> a;
  for (int i = 0; i < 9; ++i)
    a(i) = entry(rng);
  a.row(0) *= 3.0;
  a.row(2) *= heading_std_rad;
  return a * a.transpose() + Vector<3>(0.1, 0.1, 1e-6).asDiagonal().toDenseMatrix();
}

TEST(UkfLinear, ClosedFormGpsUpdateEqualsTheSigmaPointsAndTheKalmanUpdate) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const GpsMeasurement<3> gps{1.5};
  for (int trial = 0; trial < 200; ++trial) {
    // Headings anywhere, near +-pi included; spreads up to the closed form's limit (sqrt(3) sigma < pi / 2).
    const Vector<3> mean(100.0 * uniform(rng), 100.0 * uniform(rng),
                         trial % 4 == 0 ? model::kPi - 0.01 * uniform(rng) : model::kPi * uniform(rng));
    const Matrix<3> covariance = random_covariance(rng, 0.5 * std::abs(uniform(rng)));
    const Vector<2> z = mean.head<2>() + Vector<2>(3.0 * uniform(rng), 3.0 * uniform(rng));
    UnscentedKalmanFilter<3> closed_form({}, uav_state_angles()), sigma_points({}, uav_state_angles());
    closed_form.initialize(mean, covariance);
    sigma_points.initialize(mean, covariance);
    const UpdateOutcome<2> a = closed_form.update(gps, z);
    const UpdateOutcome<2> b = sigma_points.update(GpsThroughSigmaPoints{gps}, z);
    ASSERT_TRUE(a.accepted && b.accepted) << "trial " << trial;
    const double scale = covariance.cwiseAbs().maxCoeff();
    EXPECT_LT((a.innovation - b.innovation).cwiseAbs().maxCoeff(), 1e-12 * mean.cwiseAbs().maxCoeff());
    EXPECT_LT((a.innovation_covariance - b.innovation_covariance).cwiseAbs().maxCoeff(), 1e-12 * scale);
    EXPECT_NEAR(a.log_likelihood(), b.log_likelihood(), 1e-12 * std::abs(b.log_likelihood()) + 1e-12);
    EXPECT_LT(residual<3>(closed_form.mean(), sigma_points.mean(), uav_state_angles()).cwiseAbs().maxCoeff(),
              1e-11);
    EXPECT_LT((closed_form.covariance() - sigma_points.covariance()).cwiseAbs().maxCoeff(), 1e-12 * scale);
    // The Kalman update, written here.
    Eigen::Matrix<double, 2, 3> h = Eigen::Matrix<double, 2, 3>::Zero();
    h(0, 0) = h(1, 1) = 1.0;
    const Matrix<2> s = h * covariance * h.transpose() + gps.noise_covariance();
    const Eigen::Matrix<double, 3, 2> gain = covariance * h.transpose() * s.inverse();
    Vector<3> kalman_mean = mean + gain * (z - h * mean);
    kalman_mean[2] = model::wrap_angle(kalman_mean[2]);
    const Matrix<3> kalman_covariance = covariance - gain * s * gain.transpose();
    EXPECT_LT(residual<3>(closed_form.mean(), kalman_mean, uav_state_angles()).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT((closed_form.covariance() - kalman_covariance).cwiseAbs().maxCoeff(), 1e-10 * scale);
  }
}

TEST(UkfLinear, WideHeadingSpreadOrRepairTakesTheSigmaPoints) {
  // A heading spread whose sigma points wrap, and a covariance that needs repair: the GPS model's update is
  // then the sigma points' one, to the bit, with the same counts.
  std::mt19937 rng(11);
  const GpsMeasurement<3> gps{1.0};
  Matrix<3> indefinite = Vector<3>(4.0, -1.0, 0.01).asDiagonal();
  for (const Matrix<3>& covariance : {random_covariance(rng, 2.0), indefinite}) {
    UnscentedKalmanFilter<3> a({}, uav_state_angles()), b({}, uav_state_angles());
    a.initialize(Vector<3>(1.0, 2.0, 3.0), covariance);
    b.initialize(Vector<3>(1.0, 2.0, 3.0), covariance);
    const UpdateOutcome<2> first = a.update(gps, Vector<2>(2.0, 1.0));
    const UpdateOutcome<2> second = b.update(GpsThroughSigmaPoints{gps}, Vector<2>(2.0, 1.0));
    EXPECT_EQ(first.accepted, second.accepted);
    EXPECT_EQ(first.log_likelihood(), second.log_likelihood());
    EXPECT_EQ(a.mean(), b.mean());
    EXPECT_EQ(a.covariance(), b.covariance());
    EXPECT_EQ(a.summary().report(), b.summary().report());
  }
}

}  // namespace
}  // namespace acda::estimation
