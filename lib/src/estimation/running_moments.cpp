#include "acda/estimation/running_moments.hpp"

#include <cmath>

namespace acda::estimation {

void RunningMoments::add(double sample) {
  if (!std::isfinite(sample)) {
    ++rejected_;
    return;
  }
  ++count_;
  const double delta = sample - mean_;
  mean_ += delta / static_cast<double>(count_);
  sum_squared_deviations_ += delta * (sample - mean_);
}

}  // namespace acda::estimation
