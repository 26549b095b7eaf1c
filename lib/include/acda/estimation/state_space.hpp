#pragma once
// Vectors with angle components (headings, rad): the residual a - b and the weighted mean that every filter
// of acda::estimation uses in place of plain arithmetic, so that a heading near +-pi is handled on the circle
// (FilterPy's residual_x / x_mean_fn hooks, fixed here by a mask known to each state or measurement model).
#include <array>

#include <Eigen/Core>

#include "acda/model/angles.hpp"

namespace acda::estimation {

template <int N>
using Vector = Eigen::Matrix<double, N, 1>;
template <int N>
using Matrix = Eigen::Matrix<double, N, N>;

/// Which components of an N-vector are angles, wrapped to (-pi, pi].
template <int N>
struct AngleComponents {
  std::array<bool, N> is_angle{};
  static AngleComponents only(int index) {
    AngleComponents angles;
    angles.is_angle[static_cast<std::size_t>(index)] = true;
    return angles;
  }
};

/// A Gaussian estimate of an N-vector.
template <int N>
struct Gaussian {
  Vector<N> mean = Vector<N>::Zero();
  Matrix<N> covariance = Matrix<N>::Identity();
};

/// `angle_rad` wrapped to (-pi, pi], inline for the common case of an angle already in range.
inline double wrapped(double angle_rad) {
  return (angle_rad > -model::kPi && angle_rad <= model::kPi) ? angle_rad : model::wrap_angle(angle_rad);
}

/// How the mean of an angle component over a weighted point set is taken.
enum class AngleMean {
  kCircular,  ///< atan2(sum w sin a, sum w cos a): exact on the circle, 2 trig calls per point
  kTangent    ///< a_0 + sum w wrap(a_j - a_0) about the first point: no trig; equal to the circular mean to
              ///< third order in the spread, for the small spreads of sigma points
};

/// a - b with angle components wrapped: the signed smallest rotation from b to a.
template <int N>
Vector<N> residual(const Vector<N>& a, const Vector<N>& b, const AngleComponents<N>& angles) {
  Vector<N> r = a - b;
  for (int i = 0; i < N; ++i)
    if (angles.is_angle[static_cast<std::size_t>(i)])
      r[i] = wrapped(r[i]);
  return r;
}

/// x + step with angle components wrapped.
template <int N>
Vector<N> add(const Vector<N>& x, const Vector<N>& step, const AngleComponents<N>& angles) {
  Vector<N> sum = x + step;
  for (int i = 0; i < N; ++i)
    if (angles.is_angle[static_cast<std::size_t>(i)])
      sum[i] = wrapped(sum[i]);
  return sum;
}

/// sum_j w_j x_j over the columns: linear for plain components, `angle_mean` for angles. Weights sum to 1 and
/// may be negative (unscented weights).
template <int N, int Count>
Vector<N> weighted_mean(const Eigen::Matrix<double, N, Count>& points,
                        const Eigen::Matrix<double, Count, 1>& weights, const AngleComponents<N>& angles,
                        AngleMean angle_mean = AngleMean::kCircular) {
  Vector<N> mean = points * weights;
  for (int i = 0; i < N; ++i) {
    if (!angles.is_angle[static_cast<std::size_t>(i)])
      continue;
    const Eigen::Matrix<double, Count, 1> row = points.row(i).transpose();
    if (angle_mean == AngleMean::kCircular) {
      mean[i] = model::circular_mean(row, weights);
    } else {
      double offset = 0.0;
      for (Eigen::Index j = 0; j < row.size(); ++j)
        offset += weights[j] * wrapped(row[j] - row[0]);
      mean[i] = wrapped(row[0] + offset);
    }
  }
  return mean;
}

/// The residuals residual(x_j, mean) of every column.
template <int N, int Count>
Eigen::Matrix<double, N, Count> residuals(const Eigen::Matrix<double, N, Count>& points,
                                          const Vector<N>& mean, const AngleComponents<N>& angles) {
  Eigen::Matrix<double, N, Count> d(points.rows(), points.cols());
  for (Eigen::Index j = 0; j < points.cols(); ++j)
    d.col(j) = residual<N>(points.col(j), mean, angles);
  return d;
}

/// The covariance sum_j w_j r_j r_j^T of residuals r_j (columns of `residuals`).
template <int N, int Count>
Matrix<N> weighted_covariance(const Eigen::Matrix<double, N, Count>& residuals,
                              const Eigen::Matrix<double, Count, 1>& weights) {
  return residuals * weights.asDiagonal() * residuals.transpose();
}

/// The covariance sum_j w_j r_j r_j^T, r_j = residual(x_j, mean).
template <int N, int Count>
Matrix<N> weighted_covariance(const Eigen::Matrix<double, N, Count>& points, const Vector<N>& mean,
                              const AngleComponents<N>& angles,
                              const Eigen::Matrix<double, Count, 1>& weights) {
  return weighted_covariance<N, Count>(residuals<N, Count>(points, mean, angles), weights);
}

}  // namespace acda::estimation
