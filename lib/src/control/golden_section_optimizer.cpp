#include "acda/control/golden_section_optimizer.hpp"

#include <cmath>

namespace acda::control {

GoldenSectionResult golden_section_maximize(CountedObjective& objective, double lower, double upper,
                                            double tolerance, int max_evaluations) {
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;  // 0.618...
  GoldenSectionResult result;
  if (objective.evaluations() + 2 > max_evaluations)
    return result;
  double a = lower, b = upper;
  double c = b - ratio * (b - a), d = a + ratio * (b - a);
  double fc = objective.value(c), fd = objective.value(d);
  while (b - a > tolerance) {
    if (objective.evaluations() >= max_evaluations)
      return result;
    ++result.iterations;
    if (fc >= fd) {  // the maximiser lies in [a, d]
      b = d;
      d = c;
      fd = fc;
      c = b - ratio * (b - a);
      fc = objective.value(c);
    } else {  // in [c, b]
      a = c;
      c = d;
      fc = fd;
      d = a + ratio * (b - a);
      fd = objective.value(d);
    }
  }
  result.converged = true;
  return result;
}

void GoldenSectionOptimizer::search(CountedObjective& objective, double rate_limit_radps, double,
                                    PolicyOptimizationSummary& summary) {
  objective.value(-rate_limit_radps);
  objective.value(rate_limit_radps);
  const GoldenSectionResult result =
      golden_section_maximize(objective, -rate_limit_radps, rate_limit_radps, options().rate_tolerance_radps,
                              options().max_evaluations);
  summary.iterations = result.iterations;
  summary.termination = result.converged ? PolicyTermination::converged : PolicyTermination::max_evaluations;
}

}  // namespace acda::control
