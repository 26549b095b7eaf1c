#pragma once
// The one shape of every uncertainty backend (as OpenTURNS' WeightedExperiment): a joint distribution in,
// a weighted point set out. E[g(X)] ~ sum_j w_j g(x_j) whatever made the points; expectation.hpp holds
// the helpers that evaluate a function over a set.
#include <chrono>
#include <string>

#include <Eigen/Core>

#include "acda/uq/joint_distribution.hpp"

namespace acda::uq {

/// A weighted point set of a distribution: the points and weights an expectation sums over.
struct WeightedPoints {
  Eigen::MatrixXd points;   ///< dimension x size; column j is point j
  Eigen::VectorXd weights;  ///< size; sum to 1 (unscented and Smolyak weights may be negative)
  /// Weights of the covariance when they differ from `weights` (scaled unscented transform); else empty.
  Eigen::VectorXd covariance_weights;
  /// True when the points are independent draws (Monte Carlo): then a standard error is meaningful.
  bool independent_draws = false;

  /// The number of points.
  Eigen::Index size() const { return points.cols(); }
  /// The number of inputs.
  Eigen::Index dimension() const { return points.rows(); }
  /// covariance_weights when given, else weights.
  const Eigen::VectorXd& weights_of_covariance() const {
    return covariance_weights.size() > 0 ? covariance_weights : weights;
  }
};

/// Refuses, as acda::InvalidArgument naming `source`, a set that is not a valid point set of a distribution
/// of `dimension` inputs: a row count other than `dimension`, no point, a weight count other than the
/// points', a covariance-weight count other than none or the points', a non-finite point or weight, or
/// weights whose sum is not 1 (to rounding: n eps of the sum of their magnitudes).
void validate_points(const WeightedPoints& set, Eigen::Index dimension, const std::string& source);

/// What a backend did to build its point set.
struct GenerationSummary {
  std::string backend;      ///< e.g. "mpcm 5x5"
  Eigen::Index points = 0;  ///< size of the set
  double seconds = 0.0;     ///< wall time of generate()
  std::string details;      ///< backend-specific: rules, design, seed, ...
  /// Every field, on one line.
  std::string report() const;
};

/// The backend interface. generate() is deterministic: random backends draw from their options' seed.
class PointSetBackend {
 public:
  virtual ~PointSetBackend() = default;
  /// A short name with its size, e.g. "mpcm 5x5", "monte-carlo 1000".
  virtual std::string name() const = 0;
  /// The weighted point set of `joint`; fills `summary` when given. Throws acda::InvalidArgument when the
  /// backend's options do not fit the joint (e.g. a size per input for a different number of inputs), and,
  /// naming the backend, when what build() made is not a valid set of the joint (validate_points).
  WeightedPoints generate(const JointDistribution& joint, GenerationSummary* summary = nullptr) const;

 protected:
  /// The work of generate(); `details` receives the backend-specific part of the summary.
  virtual WeightedPoints build(const JointDistribution& joint, std::string& details) const = 0;
};

}  // namespace acda::uq
