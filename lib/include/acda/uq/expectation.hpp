#pragma once
// Mean (and covariance) of a function over a weighted point set, with the number of evaluations.
// The function is a template parameter so that it inlines: no type erasure in the hot loop. It is either
//  - a per-point function, called with one column of the point matrix (read it as x[0], x[1], ...), returning
//    a double or an Eigen vector (fixed-size vectors avoid allocations); or
//  - a batch mapping (BatchMapping below), called with many points at once, so that it can use vectorised
//    math (batch_math.hpp). The helpers here, fit_reduced_mapping (mpcm.hpp) and compare_backends take both,
//    over the point set of any backend.
#include <algorithm>
#include <cmath>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "acda/uq/point_set.hpp"

namespace acda::uq {

namespace detail {
/// The number of outputs of a value type: 1 for a double, the rows of an Eigen vector.
template <class Value>
constexpr int outputs_of() {
  if constexpr (std::is_arithmetic_v<Value>)
    return 1;
  else
    return Value::RowsAtCompileTime;
}
template <class Value>
using BatchValuesMatrix = Eigen::Matrix<double, outputs_of<Value>(), Eigen::Dynamic,
                                        outputs_of<Value>() == 1 ? Eigen::RowMajor : Eigen::ColMajor>;
}  // namespace detail

/// Where a batch mapping writes its values: outputs x n, column j = the value at point j (1 x n for a
/// double).
template <class Value>
using BatchValues = Eigen::Ref<detail::BatchValuesMatrix<Value>>;

/// A batch mapping: a class with
///   using Value = double;  // or a fixed-size Eigen column vector, e.g. Eigen::Vector3d
///   void operator()(const Eigen::Ref<const Eigen::MatrixXd>& points, BatchValues<Value> values) const;
/// `points` is dimension x n (column j = point j, as in WeightedPoints); the call fills values.col(j) with
/// g(points.col(j)) for every j. n >= 1 may be all of a set or any part of it. batch<Value>(f) makes one of
/// a lambda taking (points, values).
template <class Function>
concept BatchMapping = requires {
  typename Function::Value;
}
&&std::is_invocable_v<const Function&, const Eigen::Ref<const Eigen::MatrixXd>&,
                      BatchValues<typename Function::Value>>;

/// A batch mapping of `Value` from a callable (points, values), e.g. a lambda.
template <class V, class Callable>
struct BatchFunction {
  using Value = V;    ///< the value type
  Callable callable;  ///< (points, values) -> void
  /// Calls `callable`.
  void operator()(const Eigen::Ref<const Eigen::MatrixXd>& points, BatchValues<Value> values) const {
    callable(points, values);
  }
};
/// A BatchFunction of `Value` from `callable`.
template <class Value, class Callable>
BatchFunction<Value, std::decay_t<Callable>> batch(Callable&& callable) {
  return {std::forward<Callable>(callable)};
}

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
struct ValueOfFunction {
  using type = typename PlainValue<std::decay_t<
      std::invoke_result_t<const Function&, decltype(std::declval<const Eigen::MatrixXd&>().col(0))>>>::type;
};
template <BatchMapping Function>
struct ValueOfFunction<Function> {
  using type = typename Function::Value;
  static_assert(outputs_of<type>() > 0, "a batch mapping's Value is a double or a fixed-size Eigen vector");
};
/// What g returns at one point: double or an Eigen vector type.
template <class Function>
using ValueOf = typename ValueOfFunction<Function>::type;

/// The columns a batch mapping gets per call inside expectation(): the values of one call live on the stack.
inline constexpr Eigen::Index kBatchChunk = 128;

/// Fills `values` (outputs x set size) with batch mapping g at every point of `points`, kBatchChunk at a
/// time.
template <class Function>
void evaluate_batch(const Function& g, const Eigen::MatrixXd& points,
                    BatchValuesMatrix<typename Function::Value>& values) {
  values.resize(Eigen::NoChange, points.cols());
  for (Eigen::Index start = 0; start < points.cols(); start += kBatchChunk) {
    const Eigen::Index n = std::min(kBatchChunk, points.cols() - start);
    g(points.middleCols(start, n), values.middleCols(start, n));
  }
}

/// Column j of batch values as a Value.
template <class Value, class Values>
Value value_at(const Values& values, Eigen::Index j) {
  if constexpr (std::is_arithmetic_v<Value>)
    return values(0, j);
  else
    return values.col(j);
}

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
/// The mean of a function over a point set (mean()).
struct MeanEstimate {
  Value mean;                    ///< sum_j w_j g(x_j)
  Eigen::Index evaluations = 0;  ///< of the function
};

template <class Value>
/// Mean, covariance and (for independent draws) the standard error of a function over a point set.
struct MomentsEstimate {
  Value mean;                                             ///< sum_j w_j g(x_j)
  typename detail::CovarianceOf<Value>::type covariance;  ///< variance for a scalar function
  /// Standard error of the mean per component, for independent draws only (Monte Carlo):
  /// sqrt(sum w_j^2 (y_j - mean)^2 / (1 - sum w_j^2)), which is s / sqrt(M) for equal weights.
  std::optional<Value> standard_error;
  Eigen::Index evaluations = 0;  ///< of the function
};

/// sum_j w_j g(x_j): one evaluation per point.
template <class Function>
MeanEstimate<detail::ValueOf<Function>> expectation(const Function& g, const WeightedPoints& set) {
  using Value = detail::ValueOf<Function>;
  detail::require_points(set);
  const Eigen::Index count = set.size();
  if constexpr (BatchMapping<Function>) {
    constexpr int kOutputs = detail::outputs_of<Value>();
    Eigen::Matrix<double, kOutputs, Eigen::Dynamic, kOutputs == 1 ? Eigen::RowMajor : Eigen::ColMajor,
                  kOutputs, detail::kBatchChunk>
        values;
    Eigen::Matrix<double, kOutputs, 1> sum = Eigen::Matrix<double, kOutputs, 1>::Zero();
    for (Eigen::Index start = 0; start < count; start += detail::kBatchChunk) {
      const Eigen::Index n = std::min(detail::kBatchChunk, count - start);
      values.resize(Eigen::NoChange, n);
      g(set.points.middleCols(start, n), values);
      sum.noalias() += values * set.weights.segment(start, n);
    }
    return {detail::value_at<Value>(sum, 0), count};
  } else {
    Value sum = set.weights[0] * Value(g(set.points.col(0)));
    for (Eigen::Index j = 1; j < count; ++j)
      sum += set.weights[j] * Value(g(set.points.col(j)));
    return {sum, count};
  }
}

namespace detail {
/// moments() from the value at every point, `value(j)`.
template <class Value, class ValueAt>
MomentsEstimate<Value> moments_of_values(const WeightedPoints& set, const ValueAt& value) {
  const Eigen::Index count = set.size();
  Value mean = set.weights[0] * value(0);
  for (Eigen::Index j = 1; j < count; ++j)
    mean += set.weights[j] * value(j);
  const Eigen::VectorXd& c = set.weights_of_covariance();
  auto deviation = [&](Eigen::Index j) -> Value { return value(j) - mean; };
  typename CovarianceOf<Value>::type covariance = c[0] * outer(deviation(0));
  for (Eigen::Index j = 1; j < count; ++j)
    covariance += c[j] * outer(deviation(j));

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
    result.standard_error = square_root(Value(spread / (1.0 - set.weights.squaredNorm())));
  }
  return result;
}
}  // namespace detail

/// Mean, covariance sum_j c_j (y_j - mean)(y_j - mean)^T (c: the covariance weights) and, for
/// independent draws, the standard error; one evaluation per point (values are kept, two passes).
template <class Function>
MomentsEstimate<detail::ValueOf<Function>> moments(const Function& g, const WeightedPoints& set) {
  using Value = detail::ValueOf<Function>;
  detail::require_points(set);
  if constexpr (BatchMapping<Function>) {
    detail::BatchValuesMatrix<Value> values;
    detail::evaluate_batch(g, set.points, values);
    return detail::moments_of_values<Value>(
        set, [&values](Eigen::Index j) { return detail::value_at<Value>(values, j); });
  } else {
    const Eigen::Index count = set.size();
    std::vector<Value, Eigen::aligned_allocator<Value>> values;
    values.reserve(static_cast<size_t>(count));
    for (Eigen::Index j = 0; j < count; ++j)
      values.push_back(Value(g(set.points.col(j))));
    return detail::moments_of_values<Value>(
        set, [&values](Eigen::Index j) -> const Value& { return values[static_cast<size_t>(j)]; });
  }
}

}  // namespace acda::uq
