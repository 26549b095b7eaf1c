// The UKF on a linear-Gaussian model equals the Kalman filter (written here, independently) to 1e-10: the
// unscented transform is exact for linear maps, whatever its scheme.
#include <gtest/gtest.h>

#include <Eigen/Dense>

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

}  // namespace
}  // namespace acda::estimation
