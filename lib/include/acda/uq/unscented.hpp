#pragma once
// The unscented transform on the inputs' mean and covariance: 2n + 1 sigma points
// mean, mean +- sqrt(n + lambda) L_i (L_i: i-th column of the Cholesky factor of the covariance).
//   Julier (the paper's UKF): lambda = kappa, weights kappa / (n + kappa) and 1 / (2 (n + kappa));
//   Merwe (scaled): lambda = alpha^2 (n + kappa) - n; the centre's covariance weight adds 1 - alpha^2 + beta.
// The mean is exact for any quadratic of the inputs; with Gaussian inputs and Julier's kappa = 3 - n, the
// variance of a quadratic of one input is exact too.
#include <optional>
#include <string>

#include <Eigen/Core>

#include "acda/uq/point_set.hpp"

namespace acda::uq {

/// The unscented transform's scheme: Julier's kappa, or Merwe's scaled (alpha, beta, kappa).
enum class SigmaPointScheme { kJulier, kMerwe };

/// The options of the unscented transform.
struct UnscentedOptions {
  SigmaPointScheme scheme = SigmaPointScheme::kJulier;  ///< Julier's (the paper) or Merwe's
  std::optional<double> kappa;  ///< default: 3 - n for Julier (the paper), 0 for Merwe
  double alpha = 1e-3;          ///< Merwe only, (0, 1]
  double beta = 2.0;            ///< Merwe only, >= 0 (2 is optimal for Gaussian inputs)
  /// Throws acda::InvalidArgument naming the field; needs n + lambda > 0 for `dimension` n.
  void validate(Eigen::Index dimension) const;
};

/// The sigma points of N(mean, covariance). Throws acda::InvalidArgument when the covariance is not
/// square of the mean's size, not finite, or not symmetric positive definite.
WeightedPoints unscented_points(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance,
                                const UnscentedOptions& options = {});

/// The unscented transform of a joint distribution's mean and covariance: 2n + 1 sigma points.
class UnscentedBackend final : public PointSetBackend {
 public:
  /// `options` are checked against the joint's dimension when the set is generated.
  explicit UnscentedBackend(UnscentedOptions options = {});
  std::string name() const override;

 protected:
  WeightedPoints build(const JointDistribution& joint, std::string& details) const override;

 private:
  UnscentedOptions options_;
};

}  // namespace acda::uq
