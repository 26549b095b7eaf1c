#include "acda/sim/paired_verdict.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <boost/math/distributions/students_t.hpp>

#include "acda/error.hpp"

namespace acda::sim {

namespace {

/// The two-sided quantile t_{(1 + confidence) / 2} with `degrees` degrees of freedom.
double t_quantile(double confidence, long long degrees) {
  const boost::math::students_t distribution(static_cast<double>(degrees));
  return boost::math::quantile(distribution, 0.5 * (1.0 + confidence));
}

/// Whether n pairs at mean difference `mean` and spread `deviation` give an interval that excludes 0.
bool resolves(long long n, double mean, double deviation, double confidence) {
  return t_quantile(confidence, n - 1) * deviation / std::sqrt(static_cast<double>(n)) < std::abs(mean);
}

/// The fewest n >= 2 that resolve (doubling, then bisection: the half-width falls with n).
long long realizations_to_resolve(double mean, double deviation, double confidence) {
  constexpr long long kLargest = 1LL << 50;
  long long high = 2;
  while (!resolves(high, mean, deviation, confidence)) {
    if (high >= kLargest)
      return kLargest;
    high *= 2;
  }
  long long low = high / 2;  // does not resolve, unless high == 2
  if (high == 2)
    return 2;
  while (high - low > 1) {
    const long long middle = low + (high - low) / 2;
    (resolves(middle, mean, deviation, confidence) ? high : low) = middle;
  }
  return high;
}

}  // namespace

const char* to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::kHolds:
      return "holds";
    case Verdict::kReversed:
      return "reversed";
    case Verdict::kNotResolved:
      return "not resolved";
  }
  return "";
}

PairedVerdict judge_paired(std::span<const double> first, std::span<const double> second,
                           ClaimDirection direction, double confidence) {
  if (first.size() != second.size())
    throw InvalidArgument("paired samples",
                          std::to_string(first.size()) + " and " + std::to_string(second.size()),
                          "must be of one size (a value per realisation in each)");
  if (first.empty())
    throw InvalidArgument("paired samples", "empty", "must hold at least one realisation");
  if (!(confidence > 0.0 && confidence < 1.0))
    throw InvalidArgument("confidence", std::to_string(confidence), "must be in (0, 1)");
  std::vector<double> differences(first.size());
  for (std::size_t r = 0; r < first.size(); ++r) {
    if (!std::isfinite(first[r]) || !std::isfinite(second[r]))
      throw InvalidArgument("paired samples [" + std::to_string(r) + "]",
                            std::to_string(first[r]) + ", " + std::to_string(second[r]), "must be finite");
    differences[r] = first[r] - second[r];
  }
  PairedVerdict v;
  v.realizations = static_cast<int>(differences.size());
  const double n = static_cast<double>(differences.size());
  for (double d : differences)
    v.mean_difference += d / n;
  if (differences.size() < 2) {
    v.interval_low = -std::numeric_limits<double>::infinity();
    v.interval_high = std::numeric_limits<double>::infinity();
    return v;
  }
  double squares = 0.0;
  for (double d : differences)
    squares += (d - v.mean_difference) * (d - v.mean_difference);
  v.standard_deviation = std::sqrt(squares / (n - 1.0));
  const double half_width = t_quantile(confidence, v.realizations - 1) * v.standard_deviation / std::sqrt(n);
  v.interval_low = v.mean_difference - half_width;
  v.interval_high = v.mean_difference + half_width;
  const bool below = v.interval_high<0.0, above = v.interval_low> 0.0;
  const bool claim_below = direction == ClaimDirection::kFirstSmaller;
  if (below || above)
    v.verdict = (below == claim_below) ? Verdict::kHolds : Verdict::kReversed;
  if (v.mean_difference != 0.0)
    v.realizations_to_resolve = realizations_to_resolve(v.mean_difference, v.standard_deviation, confidence);
  return v;
}

}  // namespace acda::sim
