#pragma once
// The sigma points of the UKF (paper Step 3(a), (c) as corrected by papers/liu2020/README.md): mean, mean +-
// sqrt(n + lambda) L_i, with L_i the i-th column of the lower Cholesky factor of the covariance. The scheme
// (Julier's kappa, the paper's default kappa = 3 - n; Merwe's scaled alpha, beta) and its weights come from
// uq's unscented transform (acda/uq/unscented.hpp), evaluated once on N(0, I): points are then mean + L *
// unit points.
//
// A sigma-point rule is any class with the members of UnscentedSigmaPoints (kCount, Points, Weights,
// mean_weights(), covariance_weights(), place(); scale() optional); the UKF takes it as a template parameter.
#include <Eigen/Core>

#include "acda/estimation/state_space.hpp"
#include "acda/uq/unscented.hpp"

namespace acda::estimation {

/// The unscented sigma points of an N-state (Step 3 of the paper): mean +- sqrt(n + lambda) L_i, with the
/// scheme and weights of uq::UnscentedOptions.
template <int N>
class UnscentedSigmaPoints {
 public:
  static constexpr int kCount = 2 * N + 1;  ///< 2N + 1 points.
  /// The points, one per column.
  using Points = Eigen::Matrix<double, N, kCount>;
  /// One weight per point.
  using Weights = Eigen::Matrix<double, kCount, 1>;

  /// Throws acda::InvalidArgument (naming the field) when `options` do not fit an N-state.
  explicit UnscentedSigmaPoints(const uq::UnscentedOptions& options = {}) {
    options.validate(N);
    const uq::WeightedPoints unit =
        uq::unscented_points(Eigen::VectorXd::Zero(N), Eigen::MatrixXd::Identity(N, N), options);
    scale_ = unit.points(0, 1);
    mean_weights_ = unit.weights;
    covariance_weights_ = unit.weights_of_covariance();
  }

  /// The weights of the mean (sum 1; the centre's may be negative).
  const Weights& mean_weights() const { return mean_weights_; }
  /// The weights of the covariance (the mean weights unless the scheme gives its own, as Merwe's does).
  const Weights& covariance_weights() const { return covariance_weights_; }

  /// sqrt(n + lambda): the points are mean +- scale() L_i.
  double scale() const { return scale_; }

  /// The points of N(mean, L L^T), angle components wrapped.
  Points place(const Vector<N>& mean, const Matrix<N>& lower_factor, const AngleComponents<N>& angles) const {
    // The unit points are 0 and +-scale e_i, so L times them is +-scale L_i: the product's numbers, without
    // its multiplications by zero.
    Points points;
    points.col(0) = mean;
    for (int i = 0; i < N; ++i) {
      const Vector<N> offset = scale_ * lower_factor.col(i);
      points.col(1 + i) = mean + offset;
      points.col(1 + N + i) = mean - offset;
    }
    for (int i = 0; i < N; ++i)
      if (angles.is_angle[static_cast<std::size_t>(i)])
        for (int j = 0; j < kCount; ++j)
          points(i, j) = wrapped(points(i, j));
    return points;
  }

 private:
  double scale_ = 0.0;  // uq's points of N(0, I) are 0 and +-scale e_i
  Weights mean_weights_;
  Weights covariance_weights_;
};

}  // namespace acda::estimation
