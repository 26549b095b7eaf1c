#pragma once
// Vectors with angle components (headings, rad): the residual a - b and the weighted mean that every filter
// of acda::estimation uses in place of plain arithmetic, so that a heading near +-pi is handled on the circle
// (FilterPy's residual_x / x_mean_fn hooks, fixed here by a mask known to each state or measurement model).
#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Core>

#include "acda/model/angles.hpp"
#include "acda/uq/batch_math.hpp"

namespace acda::estimation {

/// A column vector of N doubles.
template <int N>
using Vector = Eigen::Matrix<double, N, 1>;
/// An N x N matrix of doubles.
template <int N>
using Matrix = Eigen::Matrix<double, N, N>;

/// Which components of an N-vector are angles, wrapped to (-pi, pi].
template <int N>
struct AngleComponents {
  std::array<bool, N> is_angle{};  ///< true for each angle component.
  /// Only component `index` (in [0, N)) an angle.
  static AngleComponents only(int index) {
    AngleComponents angles;
    angles.is_angle[static_cast<std::size_t>(index)] = true;
    return angles;
  }
};

/// A Gaussian estimate of an N-vector.
template <int N>
struct Gaussian {
  Vector<N> mean = Vector<N>::Zero();            ///< with angle components in (-pi, pi].
  Matrix<N> covariance = Matrix<N>::Identity();  ///< symmetric positive semi-definite.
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

/// atan2(sin_sum, cos_sum) wrapped, or `first_angle` wrapped when the resultant vanishes
/// (model::circular_mean).
inline double circular_mean_of_sums(double sin_sum, double cos_sum, double first_angle) {
  if (sin_sum == 0.0 && cos_sum == 0.0)
    return model::wrap_angle(first_angle);
  return model::wrap_angle(std::atan2(sin_sum, cos_sum));
}

/// The weighted circular mean of `count` >= 1 angles as model::circular_mean, with the sines and cosines of
/// all angles from one vectorised call (uq::batch_sincos) per 32 angles and a single atan2. `stride`: the
/// distance between consecutive angles.
inline double circular_mean(const double* angles, Eigen::Index stride, const double* weights,
                            Eigen::Index count) {
  constexpr Eigen::Index kChunk = 32;
  double chunk[kChunk], sines[kChunk], cosines[kChunk];
  double sin_sum = 0.0, cos_sum = 0.0;
  for (Eigen::Index start = 0; start < count; start += kChunk) {
    const Eigen::Index n = std::min(kChunk, count - start);
    for (Eigen::Index j = 0; j < n; ++j)
      chunk[j] = angles[(start + j) * stride];
    uq::batch_sincos(chunk, sines, cosines, n);
    for (Eigen::Index j = 0; j < n; ++j) {
      sin_sum += weights[start + j] * sines[j];
      cos_sum += weights[start + j] * cosines[j];
    }
  }
  return circular_mean_of_sums(sin_sum, cos_sum, angles[0]);
}

/// The sines and cosines of angle components of a set of points, when whoever made the points had them (a
/// process, from the trig it took of its inputs): rows `known` of `sin` and `cos` are filled, column j for
/// point j. A circular mean of a known component then takes no trig of its own.
template <int N, int Count>
struct AngleTrig {
  Eigen::Matrix<double, N, Count> sin;  ///< sines, in the rows `known`.
  Eigen::Matrix<double, N, Count> cos;  ///< cosines, in the rows `known`.
  AngleComponents<N> known;             ///< the rows filled.
};

/// sum_j w_j x_j over the columns: linear for plain components, `angle_mean` for angles. Weights sum to 1 and
/// may be negative (unscented weights).
/// `trig`, when given, holds the sines and cosines of some angle components (AngleTrig).
template <int N, int Count>
Vector<N> weighted_mean(const Eigen::Matrix<double, N, Count>& points,
                        const Eigen::Matrix<double, Count, 1>& weights, const AngleComponents<N>& angles,
                        AngleMean angle_mean = AngleMean::kCircular,
                        const AngleTrig<N, Count>* trig = nullptr) {
  Vector<N> mean = points * weights;
  for (int i = 0; i < N; ++i) {
    if (!angles.is_angle[static_cast<std::size_t>(i)])
      continue;
    if (angle_mean == AngleMean::kCircular && trig && trig->known.is_angle[static_cast<std::size_t>(i)]) {
      mean[i] = circular_mean_of_sums(trig->sin.row(i).dot(weights.transpose()),
                                      trig->cos.row(i).dot(weights.transpose()), points(i, 0));
    } else if (angle_mean == AngleMean::kCircular) {
      mean[i] = circular_mean(points.data() + i, points.rows(), weights.data(), points.cols());
    } else {
      double offset = 0.0;
      for (Eigen::Index j = 0; j < points.cols(); ++j)
        offset += weights[j] * wrapped(points(i, j) - points(i, 0));
      mean[i] = wrapped(points(i, 0) + offset);
    }
  }
  return mean;
}

/// The residuals residual(x_j, mean) of every column.
template <int N, int Count>
Eigen::Matrix<double, N, Count> residuals(const Eigen::Matrix<double, N, Count>& points,
                                          const Vector<N>& mean, const AngleComponents<N>& angles) {
  Eigen::Matrix<double, N, Count> d = points.colwise() - mean;
  for (int i = 0; i < N; ++i)
    if (angles.is_angle[static_cast<std::size_t>(i)])
      for (Eigen::Index j = 0; j < points.cols(); ++j)
        d(i, j) = wrapped(d(i, j));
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
