#pragma once
// Verdicts on claims about paired samples: "arm a's metric is smaller (larger) than arm b's", judged on the
// differences a_r - b_r of the same realisations r (same seeds) by the Student-t confidence interval of their
// mean. Three outcomes: the claim holds (the interval lies on its side of 0), is reversed (on the other
// side), or is not resolved at this many realisations (the interval covers 0), with the number of
// realisations that would resolve it at the sample's spread.
#include <span>

namespace acda::sim {

/// Which way a claim about paired samples (first, second) points.
enum class ClaimDirection {
  kFirstSmaller,  ///< first < second (an error, an angle error)
  kFirstLarger,   ///< first > second (an RSSI)
};

/// The outcome of a claim on paired samples.
enum class Verdict {
  kHolds,        ///< the interval of the mean difference lies on the claim's side of 0
  kReversed,     ///< it lies on the other side
  kNotResolved,  ///< it covers 0 (or there are fewer than 2 realisations)
};

/// "holds", "reversed", "not resolved".
const char* to_string(Verdict verdict);

/// A claim judged on paired samples.
struct PairedVerdict {
  int realizations = 0;             ///< R: the pairs
  double mean_difference = 0.0;     ///< mean of first_r - second_r
  double standard_deviation = 0.0;  ///< of the differences (divisor R - 1; 0 for R = 1)
  ///@{
  /// The confidence interval of the mean difference (Student t with R - 1 degrees of freedom);
  /// -inf, +inf for R = 1.
  double interval_low = 0.0, interval_high = 0.0;
  ///@}
  Verdict verdict = Verdict::kNotResolved;  ///< what the interval says of the claim
  /// The fewest realisations n >= 2 whose interval t_{n-1} s / sqrt(n) around this mean difference excludes
  /// 0 at this spread s (the planning count; R itself or fewer when already resolved). 0 when no count can
  /// be said: a zero mean difference, or R < 2 (no spread in the sample).
  long long realizations_to_resolve = 0;
};

/// Judges the claim `direction` on the pairs (first[r], second[r]) with a two-sided interval of level
/// `confidence`, in (0, 1). Throws acda::InvalidArgument for samples of different sizes, an empty sample, a
/// value that is not finite, or a confidence outside (0, 1).
PairedVerdict judge_paired(std::span<const double> first, std::span<const double> second,
                           ClaimDirection direction, double confidence = 0.95);

}  // namespace acda::sim
