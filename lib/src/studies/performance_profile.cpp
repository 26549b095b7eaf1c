#include "acda/studies/performance_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "acda/error.hpp"

namespace acda::studies {

namespace {

/// `what`: the profile, for the messages ("performance profile", "data profile").
void check_costs(const std::vector<std::vector<double>>& costs, const std::string& what) {
  if (costs.empty() || costs.front().empty())
    throw InvalidArgument(what + " costs", "empty", "must hold at least one solver and problem");
  const std::size_t problems = costs.front().size();
  for (std::size_t s = 0; s < costs.size(); ++s) {
    if (costs[s].size() != problems)
      throw InvalidArgument(what + " costs[" + std::to_string(s) + "]",
                            std::to_string(costs[s].size()) + " problems",
                            "must hold " + std::to_string(problems) + " (every solver the same problems)");
    for (double c : costs[s])
      if (!(c > 0.0))
        throw InvalidArgument(what + " costs[" + std::to_string(s) + "]", std::to_string(c),
                              "must be > 0 (+inf: not solved)");
  }
}

/// For each solver, the fraction of problems whose `needed[s][p]` (+inf: never) is at most each breakpoint:
/// `first` (if any) and every finite value of `needed`, ascending.
std::pair<std::vector<double>, std::vector<std::vector<double>>> cumulative_fractions(
    const std::vector<std::vector<double>>& needed, std::vector<double> breakpoints) {
  for (const std::vector<double>& solver : needed)
    for (double x : solver)
      if (std::isfinite(x))
        breakpoints.push_back(x);
  std::sort(breakpoints.begin(), breakpoints.end());
  breakpoints.erase(std::unique(breakpoints.begin(), breakpoints.end()), breakpoints.end());
  std::vector<std::vector<double>> fractions;
  for (const std::vector<double>& solver : needed) {
    std::vector<double> sorted = solver;
    std::sort(sorted.begin(), sorted.end());
    std::vector<double>& fraction = fractions.emplace_back();
    for (double x : breakpoints)
      fraction.push_back(
          static_cast<double>(std::upper_bound(sorted.begin(), sorted.end(), x) - sorted.begin()) /
          static_cast<double>(solver.size()));
  }
  return {breakpoints, fractions};
}

}  // namespace

PerformanceProfile performance_profile(const std::vector<std::vector<double>>& costs) {
  check_costs(costs, "performance profile");
  const std::size_t problems = costs.front().size();
  // ratios[s][p] = t_{p,s} / min_s' t_{p,s'}: +inf where s did not solve p or nobody did.
  std::vector<std::vector<double>> ratios(costs.size(), std::vector<double>(problems));
  for (std::size_t p = 0; p < problems; ++p) {
    double best = std::numeric_limits<double>::infinity();
    for (const std::vector<double>& solver : costs)
      best = std::min(best, solver[p]);
    for (std::size_t s = 0; s < costs.size(); ++s)
      ratios[s][p] = std::isfinite(best) ? costs[s][p] / best : std::numeric_limits<double>::infinity();
  }
  auto [tau, fraction] = cumulative_fractions(ratios, {1.0});
  return {std::move(tau), std::move(fraction)};
}

DataProfile data_profile(const std::vector<std::vector<double>>& costs, const std::vector<int>& variables) {
  check_costs(costs, "data profile");
  if (variables.size() != costs.front().size())
    throw InvalidArgument("data profile variables", std::to_string(variables.size()) + " problems",
                          "must hold " + std::to_string(costs.front().size()));
  for (int n : variables)
    if (n < 1)
      throw InvalidArgument("data profile variables", std::to_string(n), "must be >= 1");
  std::vector<std::vector<double>> gradients = costs;  // t_{p,s} / (n_p + 1)
  for (std::vector<double>& solver : gradients)
    for (std::size_t p = 0; p < solver.size(); ++p)
      solver[p] /= static_cast<double>(variables[p] + 1);
  auto [budget, fraction] = cumulative_fractions(gradients, {});
  return {std::move(budget), std::move(fraction)};
}

}  // namespace acda::studies
