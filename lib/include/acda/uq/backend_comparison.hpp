#pragma once
// One backend on one function against a reference mean: the row of a benchmark of uncertainty backends
// (evaluations, largest absolute error over the outputs, wall time of generate + evaluate).
#include <chrono>
#include <string>
#include <type_traits>

#include <Eigen/Core>

#include "acda/uq/expectation.hpp"
#include "acda/uq/point_set.hpp"

namespace acda::uq {

struct ComparisonRow {
  std::string backend;
  Eigen::Index evaluations = 0;
  double absolute_error = 0.0;      ///< max over outputs of |mean - reference| (over replicates: their mean)
  double seconds = 0.0;             ///< generate + evaluate, averaged over repetitions
  int replicates = 1;               ///< independent runs of a random backend (different seeds)
  double absolute_error_std = 0.0;  ///< the sample deviation of the replicates' errors (0 for one)
};

/// Generates the backend's set for `joint`, takes the mean of `g` over it, and times both, repeating
/// until `min_seconds` have passed (so that sub-microsecond sizes are timed meaningfully).
template <class Function>
ComparisonRow compare_backend(const Function& g, const JointDistribution& joint,
                              const PointSetBackend& backend, const Eigen::VectorXd& reference,
                              double min_seconds = 1e-2) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  int repetitions = 0;
  MeanEstimate<detail::ValueOf<Function>> estimate;
  do {
    estimate = expectation(g, backend.generate(joint));
    ++repetitions;
  } while (std::chrono::duration<double>(Clock::now() - start).count() < min_seconds);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count() / repetitions;
  double error = 0.0;
  if constexpr (std::is_arithmetic_v<detail::ValueOf<Function>>)
    error = std::abs(estimate.mean - reference[0]);
  else
    error = (estimate.mean - reference).cwiseAbs().maxCoeff();
  return {backend.name(), estimate.evaluations, error, seconds};
}

}  // namespace acda::uq
