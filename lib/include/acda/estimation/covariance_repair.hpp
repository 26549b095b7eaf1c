#pragma once
// Keeping a covariance symmetric positive definite: the Cholesky factorisation every sigma-point step needs,
// with the recovery of UkfOptions when it fails. Never throws, never returns a non-finite factor.
#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "acda/estimation/state_space.hpp"
#include "acda/estimation/ukf_options.hpp"

namespace acda::estimation {

/// The Cholesky factorisation of a small symmetric positive definite matrix, unrolled for a fixed size
/// (Eigen's LLT, made for any size, costs several times more on a 3x3), in its square-root-free form A = U D
/// U^T (U unit lower triangular, D the pivots): one division per column on the critical path, the square
/// roots of the pivots off it, and solves without divisions. lower() is the usual L = U D^(1/2), L L^T = A.
template <int N>
class SmallCholesky {
 public:
  /// False when a pivot is not > 0 (not positive definite, or NaN); the factors are then unspecified. Reads
  /// the lower triangle of `a`.
  bool compute(const Matrix<N>& a) {
    Matrix<N> scaled;  // scaled(i, k) = U(i, k) D_k, for i > k
    for (int k = 0; k < N; ++k) {
      double pivot = a(k, k);
      for (int j = 0; j < k; ++j)
        pivot -= unit_(k, j) * scaled(k, j);
      if (!(pivot > 0.0))
        return false;
      pivots_[k] = pivot;
      inverse_pivots_[k] = 1.0 / pivot;
      unit_(k, k) = 1.0;
      for (int i = k + 1; i < N; ++i) {
        double value = a(i, k);
        for (int j = 0; j < k; ++j)
          value -= unit_(i, j) * scaled(k, j);
        scaled(i, k) = value;
        unit_(i, k) = value * inverse_pivots_[k];
      }
      for (int i = 0; i < k; ++i)
        unit_(i, k) = 0.0;
    }
    return true;
  }
  /// L = U D^(1/2): lower triangular, L L^T = A.
  Matrix<N> lower() const { return unit_ * pivots_.cwiseSqrt().asDiagonal(); }
  /// A^-1 B (B: N x C).
  template <int C>
  Eigen::Matrix<double, N, C> solve(Eigen::Matrix<double, N, C> b) const {
    for (int i = 1; i < N; ++i)  // U Y = B
      for (int j = 0; j < i; ++j)
        b.row(i) -= unit_(i, j) * b.row(j);
    for (int i = 0; i < N; ++i)  // D Z = Y
      b.row(i) *= inverse_pivots_[i];
    for (int i = N - 2; i >= 0; --i)  // U^T X = Z
      for (int j = i + 1; j < N; ++j)
        b.row(i) -= unit_(j, i) * b.row(j);
    return b;
  }
  /// v^T A^-1 v.
  double inverse_quadratic_form(Vector<N> v) const {
    for (int i = 1; i < N; ++i)
      for (int j = 0; j < i; ++j)
        v[i] -= unit_(i, j) * v[j];
    return v.cwiseAbs2().dot(inverse_pivots_);
  }
  /// log det A = sum_k log D_k (one log unless the product of the pivots under- or overflows).
  double log_determinant() const {
    const double product = pivots_.prod();
    return std::isnormal(product) ? std::log(product) : pivots_.array().log().sum();
  }

 private:
  Matrix<N> unit_ = Matrix<N>::Identity();
  Vector<N> pivots_ = Vector<N>::Ones();
  Vector<N> inverse_pivots_ = Vector<N>::Ones();
};

namespace detail {
/// cholesky_with_repair for a `covariance` that failed its factorisation or is not finite: out of line, so
/// that the common case stays small enough to inline.
template <int N>
[[gnu::noinline]] Matrix<N> repaired_cholesky(Matrix<N>& covariance, const UkfOptions& options,
                                              UkfSummary& summary) {
  Eigen::LLT<Matrix<N>> llt;
  if (!covariance.allFinite()) {
    covariance = options.covariance_floor * Matrix<N>::Identity();
    ++summary.covariance_resets;
    return std::sqrt(options.covariance_floor) * Matrix<N>::Identity();
  }
  covariance = 0.5 * (covariance + covariance.transpose()).eval();
  double jitter =
      options.repair_jitter * std::max(covariance.diagonal().cwiseAbs().maxCoeff(), options.covariance_floor);
  for (int attempt = 0; attempt < options.repair_attempts; ++attempt, jitter *= 100.0) {
    const Matrix<N> candidate = covariance + jitter * Matrix<N>::Identity();
    llt.compute(candidate);
    if (llt.info() == Eigen::Success) {
      covariance = candidate;
      ++summary.covariance_repairs;
      return llt.matrixL();
    }
  }
  const Eigen::SelfAdjointEigenSolver<Matrix<N>> eigen(covariance);
  const Vector<N> values = eigen.eigenvalues().cwiseMax(options.covariance_floor);
  covariance = eigen.eigenvectors() * values.asDiagonal() * eigen.eigenvectors().transpose();
  covariance = 0.5 * (covariance + covariance.transpose()).eval();
  ++summary.covariance_resets;
  llt.compute(covariance);
  if (llt.info() == Eigen::Success)
    return llt.matrixL();
  covariance = options.covariance_floor * Matrix<N>::Identity();  // only for pathological rounding
  return std::sqrt(options.covariance_floor) * Matrix<N>::Identity();
}
}  // namespace detail

/// The lower Cholesky factor of `covariance`, which is repaired in place when needed (counted in `summary`).
template <int N>
Matrix<N> cholesky_with_repair(Matrix<N>& covariance, const UkfOptions& options, UkfSummary& summary) {
  SmallCholesky<N> factor;
  if (factor.compute(covariance) && covariance.allFinite()) [[likely]]
    return factor.lower();
  return detail::repaired_cholesky<N>(covariance, options, summary);
}

}  // namespace acda::estimation
