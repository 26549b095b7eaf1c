#pragma once
// Online mean and unbiased variance of a stream of samples (paper eqs. 28-29, 32-33).
//
// Welford's update is used: it equals the two-pass sample mean and the unbiased sample variance
// 1/(k-1) sum (v_j - mean_k)^2 to rounding. (Eq. 29 as printed, sigma^2[k] = (k-2)/(k-1) sigma^2[k-1] +
// (v_k - mu_k)^2/(k-1), is not that: its last term is (k-1)/k times too small, though it converges to the
// same value; Remark 4 claims the equivalence, so the exact form is the paper's intent.)
#include <cstdint>

namespace acda::estimation {

/// Online mean and unbiased variance of a stream of samples (Welford's update; eqs. 28-29, 32-33).
class RunningMoments {
 public:
  /// Adds one sample; non-finite samples are ignored and counted.
  void add(double sample);
  /// Finite samples added.
  std::int64_t count() const { return count_; }
  /// Non-finite samples ignored.
  std::int64_t rejected() const { return rejected_; }
  /// Sample mean (eq. 28); 0 before the first sample.
  double mean() const { return mean_; }
  /// Unbiased sample variance (eq. 29); 0 with fewer than two samples.
  double variance() const {
    return count_ > 1 ? sum_squared_deviations_ / static_cast<double>(count_ - 1) : 0.0;
  }

 private:
  std::int64_t count_ = 0;
  std::int64_t rejected_ = 0;
  double mean_ = 0.0;
  double sum_squared_deviations_ = 0.0;
};

}  // namespace acda::estimation
