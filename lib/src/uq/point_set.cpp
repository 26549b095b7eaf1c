#include "acda/uq/point_set.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <new>
#include <sstream>

#include "acda/error.hpp"
#include "acda/require.hpp"
#include "acda/uq/expectation.hpp"

namespace acda::uq {

std::string GenerationSummary::report() const {
  std::ostringstream out;
  out << backend << ": " << points << " points in " << seconds * 1e6 << " us";
  if (!details.empty())
    out << "; " << details;
  return out.str();
}

void validate_points(const WeightedPoints& set, Eigen::Index dimension, const std::string& source) {
  const auto refuse = [&source](const std::string& value, const std::string& allowed) {
    throw InvalidArgument(source, value, allowed);
  };
  if (set.dimension() != dimension)
    refuse(std::to_string(set.dimension()) + " rows",
           "must have one row per input of the distribution (" + std::to_string(dimension) + ")");
  if (set.size() < 1 || set.weights.size() != set.size())
    refuse(std::to_string(set.size()) + " points, " + std::to_string(set.weights.size()) + " weights",
           "must have at least one point and one weight per point");
  if (set.covariance_weights.size() != 0 && set.covariance_weights.size() != set.size())
    refuse(std::to_string(set.covariance_weights.size()) + " covariance weights",
           "must have none or one per point (" + std::to_string(set.size()) + ")");
  // One pass over each array: a sum is finite when every term is (a NaN or an infinity carries through);
  // only a sum that is not is looked at term by term (finite terms can overflow it).
  if (!std::isfinite(set.points.sum()) && !set.points.allFinite())
    refuse("a non-finite point", "must have finite points");
  const double sum = set.weights.sum();
  if ((!std::isfinite(sum) && !set.weights.allFinite()) || !set.covariance_weights.allFinite())
    refuse("a non-finite weight", "must have finite weights");
  // Rounding in a sum of n weights of either sign is at most about n eps sum |w| (and sum |w| >= 1).
  const double count = static_cast<double>(set.size());
  const double deviation = std::abs(sum - 1.0);
  if (!(deviation <= 1e-12 * count) && !(deviation <= 1e-12 * count * set.weights.cwiseAbs().sum()))
    refuse("weights summing to " + to_text(sum), "must have weights that sum to 1");
}

WeightedPoints PointSetBackend::generate(const JointDistribution& joint, GenerationSummary* summary) const {
  const auto start = std::chrono::steady_clock::now();
  std::string details;
  WeightedPoints set;
  try {
    set = build(joint, details);
  } catch (const std::bad_alloc&) {
    throw InvalidArgument("backend \"" + name() + "\"",
                          "its point set of " + std::to_string(joint.dimension()) + " inputs",
                          "does not fit in this machine's memory: choose a smaller size");
  }
  validate_points(set, joint.dimension(), "backend \"" + name() + "\"");
  if (summary) {
    summary->backend = name();
    summary->points = set.size();
    summary->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    summary->details = std::move(details);
  }
  return set;
}

void detail::require_points(const WeightedPoints& set) {
  if (set.size() < 1 || set.weights.size() != set.size())
    throw InvalidArgument(
        "point_set.size", std::to_string(set.size()),
        "must be >= 1, with one weight per point (" + std::to_string(set.weights.size()) + " weights)");
}

}  // namespace acda::uq
