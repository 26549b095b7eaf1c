#pragma once
// One Gaussian from a weighted set of Gaussian estimates (Step 4(c) and Step 5 of the paper, the IMM's
// mixing): the mean is the weighted mean (circular for angle components); the covariance is either the
// paper's eq. (24), sum_s p_s P_s, or the moment-matched mixture sum_s p_s (P_s + d_s d_s^T) with
// d_s = residual(x_s, x) (papers/liu2020/README.md), which accounts for the spread of the means.
#include <span>
#include <string>

#include <Eigen/Core>

#include "acda/choice.hpp"
#include "acda/estimation/state_space.hpp"

namespace acda::estimation {

/// The covariance of a mixture of Gaussian estimates.
enum class CovarianceMixing {
  kPaper,         ///< eq. (24): the weighted covariances only (reproduction default)
  kMomentMatched  ///< plus the spread of the means: the covariance of the mixture
};

/// "paper" or "moment-matched" (the names of its ChoiceNames below).
std::string to_string(CovarianceMixing mixing);

}  // namespace acda::estimation

template <>
/// The names of CovarianceMixing's forms, as a config writes them.
struct acda::ChoiceNames<acda::estimation::CovarianceMixing> {
  /// The enum.
  using CovarianceMixing = acda::estimation::CovarianceMixing;
  /// Each form with its name.
  static constexpr std::pair<CovarianceMixing, std::string_view> entries[] = {
      {CovarianceMixing::kPaper, "paper"}, {CovarianceMixing::kMomentMatched, "moment-matched"}};
};

namespace acda::estimation {

/// The mixture of `components` with `weights` (same size, summing to 1).
template <int N>
Gaussian<N> mix_gaussians(std::span<const Gaussian<N>> components, const Eigen::VectorXd& weights,
                          const AngleComponents<N>& angles, CovarianceMixing mixing) {
  const Eigen::Index count = weights.size();
  Eigen::Matrix<double, N, Eigen::Dynamic> means(N, count);
  for (Eigen::Index s = 0; s < count; ++s)
    means.col(s) = components[static_cast<std::size_t>(s)].mean;
  Gaussian<N> mixture;
  mixture.mean = weighted_mean<N, Eigen::Dynamic>(means, weights, angles);
  mixture.covariance = Matrix<N>::Zero();
  for (Eigen::Index s = 0; s < count; ++s)
    mixture.covariance += weights[s] * components[static_cast<std::size_t>(s)].covariance;
  if (mixing == CovarianceMixing::kMomentMatched)
    mixture.covariance += weighted_covariance<N, Eigen::Dynamic>(means, mixture.mean, angles, weights);
  return mixture;
}

}  // namespace acda::estimation
