#pragma once
// Performance profiles (Dolan and More, Math. Programming 91, 2002): for each solver s, the fraction of
// problems p it solves within a factor tau of the best solver's cost on p,
//   rho_s(tau) = |{p : t_{p,s} <= tau min_s' t_{p,s'}}| / |P|,
// where t_{p,s} is s's cost on p (evaluations, time), +inf when s did not solve p. rho_s(1) is the fraction
// of problems on which s is the cheapest; rho_s(tau) for large tau the fraction it solves at all.
#include <vector>

namespace acda::studies {

/// A profile as a step function: rho_s at each breakpoint tau.
struct PerformanceProfile {
  std::vector<double> tau;                    ///< ascending, from 1: every ratio some solver reaches
  std::vector<std::vector<double>> fraction;  ///< [solver][tau index], in [0, 1], non-decreasing in tau
};

/// The profile of `costs` [solver][problem] (each > 0, or +inf for not solved; every solver the same
/// problems). A problem no solver solves counts against every solver. Throws acda::InvalidArgument for no
/// solver, no problem, ragged rows, or a cost that is NaN or not > 0.
PerformanceProfile performance_profile(const std::vector<std::vector<double>>& costs);

}  // namespace acda::studies
