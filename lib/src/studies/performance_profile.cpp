#include "acda/studies/performance_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "acda/error.hpp"

namespace acda::studies {

PerformanceProfile performance_profile(const std::vector<std::vector<double>>& costs) {
  if (costs.empty() || costs.front().empty())
    throw InvalidArgument("performance profile costs", "empty", "must hold at least one solver and problem");
  const std::size_t problems = costs.front().size();
  for (std::size_t s = 0; s < costs.size(); ++s) {
    if (costs[s].size() != problems)
      throw InvalidArgument("performance profile costs[" + std::to_string(s) + "]",
                            std::to_string(costs[s].size()) + " problems",
                            "must hold " + std::to_string(problems) + " (every solver the same problems)");
    for (double c : costs[s])
      if (!(c > 0.0))
        throw InvalidArgument("performance profile costs[" + std::to_string(s) + "]", std::to_string(c),
                              "must be > 0 (+inf: not solved)");
  }
  // ratios[s][p] = t_{p,s} / min_s' t_{p,s'}: +inf where s did not solve p or nobody did.
  std::vector<std::vector<double>> ratios(costs.size(), std::vector<double>(problems));
  std::vector<double> breakpoints = {1.0};
  for (std::size_t p = 0; p < problems; ++p) {
    double best = std::numeric_limits<double>::infinity();
    for (const std::vector<double>& solver : costs)
      best = std::min(best, solver[p]);
    for (std::size_t s = 0; s < costs.size(); ++s) {
      ratios[s][p] = std::isfinite(best) ? costs[s][p] / best : std::numeric_limits<double>::infinity();
      if (std::isfinite(ratios[s][p]))
        breakpoints.push_back(ratios[s][p]);
    }
  }
  std::sort(breakpoints.begin(), breakpoints.end());
  breakpoints.erase(std::unique(breakpoints.begin(), breakpoints.end()), breakpoints.end());
  PerformanceProfile profile;
  profile.tau = breakpoints;
  for (const std::vector<double>& solver : ratios) {
    std::vector<double> fraction;
    for (double tau : breakpoints)
      fraction.push_back(static_cast<double>(std::count_if(solver.begin(), solver.end(),
                                                           [tau](double r) { return r <= tau; })) /
                         static_cast<double>(problems));
    profile.fraction.push_back(fraction);
  }
  return profile;
}

}  // namespace acda::studies
