#pragma once
// Performance profiles (Dolan and More, Math. Programming 91, 2002): for each solver s, the fraction of
// problems p it solves within a factor tau of the best solver's cost on p,
//   rho_s(tau) = |{p : t_{p,s} <= tau min_s' t_{p,s'}}| / |P|,
// where t_{p,s} is s's cost on p (evaluations, time), +inf when s did not solve p. rho_s(1) is the fraction
// of problems on which s is the cheapest; rho_s(tau) for large tau the fraction it solves at all.
// Data profiles (More and Wild, SIAM J. Optim. 20, 2009): the fraction of problems s solves within a budget
// of kappa simplex gradients, d_s(kappa) = |{p : t_{p,s} <= kappa (n_p + 1)}| / |P|, n_p the problem's
// number of variables. Here t_{p,s} is s's whole cost on p when it solved p (the evaluations of a call that
// ended within the tolerance of the reference), an upper bound of the cost at which it first did.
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

/// A data profile as a step function: d_s at each budget.
struct DataProfile {
  std::vector<double> budget;                 ///< ascending: every t_{p,s} / (n_p + 1) some solver reaches
  std::vector<std::vector<double>> fraction;  ///< [solver][budget index], in [0, 1], non-decreasing
};

/// The data profile of `costs` (as performance_profile's) for problems of `variables` [problem] (each >= 1)
/// variables. Throws as performance_profile, and acda::InvalidArgument for `variables` of another size or a
/// count below 1. No solver solving any problem gives an empty budget.
DataProfile data_profile(const std::vector<std::vector<double>>& costs, const std::vector<int>& variables);

}  // namespace acda::studies
