#pragma once
// Mean (and covariance) of a function over a weighted point set, with the number of evaluations.
// The function is a template parameter so that it inlines: no type erasure in the hot loop. It is called
// with one column of the point matrix (read it as x[0], x[1], ...) and returns a double or an Eigen
// vector (fixed-size vectors avoid allocations).
#include <cmath>
#include <optional>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "acda/uq/point_set.hpp"

namespace acda::uq {

namespace detail {
template <class Result, bool = std::is_arithmetic_v<Result>>
struct PlainValue {
  using type = double;
};
template <class Result>
struct PlainValue<Result, false> {
  using type = typename Result::PlainObject;  // an Eigen expression becomes its vector type
};
template <class Function>
using ValueOf = typename PlainValue<std::decay_t<
    std::invoke_result_t<const Function&, decltype(std::declval<const Eigen::MatrixXd&>().col(0))>>>::type;

template <class Value>
struct CovarianceOf {
  using type = Eigen::Matrix<double, Value::RowsAtCompileTime, Value::RowsAtCompileTime>;
};
template <>
struct CovarianceOf<double> {
  using type = double;
};

/// Throws acda::InvalidArgument for an empty set.
void require_points(const WeightedPoints& set);

inline double outer(double a) {
  return a * a;
}
template <class Vector>
auto outer(const Vector& a) {
  return a * a.transpose();
}
inline double square_root(double a) {
  return std::sqrt(a);
}
template <class Vector>
Vector square_root(const Vector& a) {
  return a.cwiseSqrt();
}
}  // namespace detail

template <class Value>
struct MeanEstimate {
  Value mean;
  Eigen::Index evaluations = 0;
};

template <class Value>
struct MomentsEstimate {
  Value mean;
  typename detail::CovarianceOf<Value>::type covariance;  ///< variance for a scalar function
  /// Standard error of the mean per component, for independent draws only (Monte Carlo):
  /// sqrt(sum w_j^2 (y_j - mean)^2 / (1 - sum w_j^2)), which is s / sqrt(M) for equal weights.
  std::optional<Value> standard_error;
  Eigen::Index evaluations = 0;
};

/// sum_j w_j g(x_j): one evaluation per point.
template <class Function>
MeanEstimate<detail::ValueOf<Function>> expectation(const Function& g, const WeightedPoints& set) {
  using Value = detail::ValueOf<Function>;
  detail::require_points(set);
  const Eigen::Index count = set.size();
  Value sum = set.weights[0] * Value(g(set.points.col(0)));
  for (Eigen::Index j = 1; j < count; ++j)
    sum += set.weights[j] * Value(g(set.points.col(j)));
  return {sum, count};
}

/// Mean, covariance sum_j c_j (y_j - mean)(y_j - mean)^T (c: the covariance weights) and, for
/// independent draws, the standard error; one evaluation per point (values are kept, two passes).
template <class Function>
MomentsEstimate<detail::ValueOf<Function>> moments(const Function& g, const WeightedPoints& set) {
  using Value = detail::ValueOf<Function>;
  detail::require_points(set);
  const Eigen::Index count = set.size();
  std::vector<Value, Eigen::aligned_allocator<Value>> values;
  values.reserve(static_cast<size_t>(count));
  for (Eigen::Index j = 0; j < count; ++j)
    values.push_back(Value(g(set.points.col(j))));

  Value mean = set.weights[0] * values[0];
  for (Eigen::Index j = 1; j < count; ++j)
    mean += set.weights[j] * values[static_cast<size_t>(j)];
  const Eigen::VectorXd& c = set.weights_of_covariance();
  auto deviation = [&](Eigen::Index j) -> Value { return values[static_cast<size_t>(j)] - mean; };
  typename detail::CovarianceOf<Value>::type covariance = c[0] * detail::outer(deviation(0));
  for (Eigen::Index j = 1; j < count; ++j)
    covariance += c[j] * detail::outer(deviation(j));

  MomentsEstimate<Value> result{mean, covariance, std::nullopt, count};
  if (set.independent_draws && count > 1) {
    auto weighted_square = [&](Eigen::Index j) -> Value {
      const double w2 = set.weights[j] * set.weights[j];
      if constexpr (std::is_arithmetic_v<Value>)
        return w2 * deviation(j) * deviation(j);
      else
        return w2 * deviation(j).cwiseAbs2();
    };
    Value spread = weighted_square(0);
    for (Eigen::Index j = 1; j < count; ++j)
      spread += weighted_square(j);
    result.standard_error = detail::square_root(Value(spread / (1.0 - set.weights.squaredNorm())));
  }
  return result;
}

}  // namespace acda::uq
