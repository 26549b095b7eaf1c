#pragma once
// One backend on one function against a reference mean: the row of a benchmark of uncertainty backends
// (evaluations, largest absolute error over the outputs, wall time of generate + evaluate).
#include <chrono>
#include <string>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "acda/uq/expectation.hpp"
#include "acda/uq/point_set.hpp"

namespace acda::uq {

/// One backend's row of a comparison of uncertainty backends.
struct ComparisonRow {
  std::string backend;              ///< its name
  Eigen::Index evaluations = 0;     ///< of the function (the set's size)
  double absolute_error = 0.0;      ///< max over outputs of |mean - reference| (over replicates: their mean)
  double seconds = 0.0;             ///< generate + evaluate, averaged over repetitions
  int replicates = 1;               ///< independent runs of a random backend (different seeds)
  double absolute_error_std = 0.0;  ///< the sample deviation of the replicates' errors (0 for one)
};

/// Generates the backend's set for `joint`, takes `mean_of(set)` over it, and times both, repeating until
/// `min_seconds` have passed (so that sub-microsecond sizes are timed meaningfully). `mean_of` returns the
/// mean of every output as an Eigen vector and the evaluations it took: a pair (VectorXd, Index).
template <class SetMean>
ComparisonRow compare_backend_on_sets(const SetMean& mean_of, const JointDistribution& joint,
                                      const PointSetBackend& backend, const Eigen::VectorXd& reference,
                                      double min_seconds = 1e-2) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  int repetitions = 0;
  std::pair<Eigen::VectorXd, Eigen::Index> estimate;
  do {
    estimate = mean_of(backend.generate(joint));
    ++repetitions;
  } while (std::chrono::duration<double>(Clock::now() - start).count() < min_seconds);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count() / repetitions;
  const double error = (estimate.first - reference).cwiseAbs().maxCoeff();
  return {backend.name(), estimate.second, error, seconds};
}

/// compare_backend_on_sets with the mean of `g` (a per-point function or a batch mapping, expectation.hpp).
template <class Function>
ComparisonRow compare_backend(const Function& g, const JointDistribution& joint,
                              const PointSetBackend& backend, const Eigen::VectorXd& reference,
                              double min_seconds = 1e-2) {
  const auto mean_of = [&g](const WeightedPoints& set) {
    const auto estimate = expectation(g, set);
    if constexpr (std::is_arithmetic_v<detail::ValueOf<Function>>)
      return std::pair<Eigen::VectorXd, Eigen::Index>(Eigen::VectorXd::Constant(1, estimate.mean),
                                                      estimate.evaluations);
    else
      return std::pair<Eigen::VectorXd, Eigen::Index>(estimate.mean, estimate.evaluations);
  };
  return compare_backend_on_sets(mean_of, joint, backend, reference, min_seconds);
}

}  // namespace acda::uq
