#pragma once
// The Kalman update of a linear-Gaussian state by one scalar measurement, for the small linear filters
// (climb_filter.hpp, pointing_shift_filter.hpp).
#include <Eigen/Core>

namespace acda::estimation {

/// h P h^T + r: the variance of the innovation of a measurement z = h x + noise of variance r (r > 0 keeps
/// it positive for a positive semi-definite P).
template <int N>
double innovation_variance(const Eigen::Matrix<double, N, N>& covariance,
                           const Eigen::Matrix<double, 1, N>& h, double noise_variance) {
  return (h * covariance * h.transpose())(0, 0) + noise_variance;
}

/// x += K nu, P = (I - K h) P (I - K h)^T + r K K^T with K = P h^T / s (the Joseph form: symmetric and
/// positive semi-definite in floating point). `s` is innovation_variance(P, h, r), > 0.
template <int N>
void scalar_kalman_update(Eigen::Matrix<double, N, 1>& mean, Eigen::Matrix<double, N, N>& covariance,
                          const Eigen::Matrix<double, 1, N>& h, double innovation, double s,
                          double noise_variance) {
  const Eigen::Matrix<double, N, 1> gain = covariance * h.transpose() / s;
  mean += gain * innovation;
  const Eigen::Matrix<double, N, N> keep = Eigen::Matrix<double, N, N>::Identity() - gain * h;
  covariance = keep * covariance * keep.transpose() + noise_variance * gain * gain.transpose();
}

}  // namespace acda::estimation
