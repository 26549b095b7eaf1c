#include "acda/uq/point_set.hpp"

#include <sstream>

#include "acda/error.hpp"
#include "acda/uq/expectation.hpp"

namespace acda::uq {

std::string GenerationSummary::report() const {
  std::ostringstream out;
  out << backend << ": " << points << " points in " << seconds * 1e6 << " us";
  if (!details.empty())
    out << "; " << details;
  return out.str();
}

WeightedPoints PointSetBackend::generate(const JointDistribution& joint, GenerationSummary* summary) const {
  const auto start = std::chrono::steady_clock::now();
  std::string details;
  WeightedPoints set = build(joint, details);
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
