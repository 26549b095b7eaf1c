#pragma once
// Keeping a covariance symmetric positive definite: the Cholesky factorisation every sigma-point step needs,
// with the recovery of UkfOptions when it fails. Never throws, never returns a non-finite factor.
#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "acda/estimation/small_cholesky.hpp"
#include "acda/estimation/state_space.hpp"
#include "acda/estimation/ukf_options.hpp"

namespace acda::estimation {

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
