#include "acda/uq/unscented.hpp"

#include <cmath>
#include <string>

#include <Eigen/Cholesky>

#include "acda/error.hpp"
#include "acda/require.hpp"

namespace acda::uq {

namespace {
struct Scaling {
  double lambda;  // n + lambda is the squared spread of the sigma points
  double centre_covariance_extra;
};

Scaling scaling(const UnscentedOptions& o, Eigen::Index n) {
  if (o.scheme == SigmaPointScheme::kJulier)
    return {o.kappa.value_or(3.0 - double(n)), 0.0};
  const double kappa = o.kappa.value_or(0.0);
  return {o.alpha * o.alpha * (double(n) + kappa) - double(n), 1.0 - o.alpha * o.alpha + o.beta};
}
}  // namespace

void UnscentedOptions::validate(Eigen::Index dimension) const {
  if (kappa)
    require_finite("unscented.kappa", *kappa);
  if (!(alpha > 0.0 && alpha <= 1.0))
    throw InvalidArgument("unscented.alpha", to_text(alpha), "must be in (0, 1]");
  require_non_negative("unscented.beta", beta);
  const double spread = double(dimension) + scaling(*this, dimension).lambda;
  if (!(spread > 0.0))
    throw InvalidArgument("unscented.kappa", kappa ? to_text(*kappa) : "default",
                          "must make n + lambda > 0 (n = " + std::to_string(dimension) +
                              ", n + lambda = " + to_text(spread) + ")");
}

WeightedPoints unscented_points(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance,
                                const UnscentedOptions& options) {
  const Eigen::Index n = mean.size();
  if (n < 1)
    throw InvalidArgument("unscented.mean.size", "0", "must be >= 1");
  if (covariance.rows() != n || covariance.cols() != n)
    throw InvalidArgument("unscented.covariance",
                          std::to_string(covariance.rows()) + "x" + std::to_string(covariance.cols()),
                          "must be " + std::to_string(n) + "x" + std::to_string(n));
  if (!mean.allFinite() || !covariance.allFinite())
    throw InvalidArgument("unscented.mean/covariance", "non-finite entries", "must be finite");
  options.validate(n);
  const Eigen::LLT<Eigen::MatrixXd> cholesky(covariance);
  if (cholesky.info() != Eigen::Success || !covariance.isApprox(covariance.transpose()))
    throw InvalidArgument("unscented.covariance", "not positive definite",
                          "must be symmetric positive definite");
  const Scaling s = scaling(options, n);
  const Eigen::MatrixXd offsets = std::sqrt(double(n) + s.lambda) * Eigen::MatrixXd(cholesky.matrixL());

  WeightedPoints set{Eigen::MatrixXd(n, 2 * n + 1),
                     Eigen::VectorXd::Constant(2 * n + 1, 0.5 / (double(n) + s.lambda)),
                     {},
                     false};
  set.points.col(0) = mean;
  set.points.middleCols(1, n) = offsets.colwise() + mean;
  set.points.rightCols(n) = (-offsets).colwise() + mean;
  set.weights[0] = s.lambda / (double(n) + s.lambda);
  if (s.centre_covariance_extra != 0.0) {
    set.covariance_weights = set.weights;
    set.covariance_weights[0] += s.centre_covariance_extra;
  }
  return set;
}

UnscentedBackend::UnscentedBackend(UnscentedOptions options) : options_(options) {}

std::string UnscentedBackend::name() const {
  return options_.scheme == SigmaPointScheme::kJulier ? "unscented-julier" : "unscented-merwe";
}

WeightedPoints UnscentedBackend::build(const JointDistribution& joint, std::string& details) const {
  const Eigen::Index n = joint.dimension();
  const Scaling s = scaling(options_, n);
  details = "2n+1 = " + std::to_string(2 * n + 1) + " sigma points, lambda = " + to_text(s.lambda);
  return unscented_points(joint.mean(), joint.covariance(), options_);
}

}  // namespace acda::uq
