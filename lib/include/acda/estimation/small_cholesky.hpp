#pragma once
// The Cholesky factorisation of the small fixed-size matrices of the filters (covariances, innovation
// covariances, the gate's tested covariances).
#include <cmath>

#include <Eigen/Core>

#include "acda/estimation/state_space.hpp"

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
  double log_determinant() const { return log_determinant_of(pivots_); }
  /// The pivots D_k of A = U D U^T.
  const Vector<N>& pivots() const { return pivots_; }
  /// log det of a matrix whose pivots are `pivots` (as log_determinant()).
  static double log_determinant_of(const Vector<N>& pivots) {
    const double product = pivots.prod();
    return std::isnormal(product) ? std::log(product) : pivots.array().log().sum();
  }

 private:
  Matrix<N> unit_ = Matrix<N>::Identity();
  Vector<N> pivots_ = Vector<N>::Ones();
  Vector<N> inverse_pivots_ = Vector<N>::Ones();
};

}  // namespace acda::estimation
