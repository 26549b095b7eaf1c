#include "acda/uq/gauss_rule.hpp"

#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>

#include "acda/error.hpp"
#include "acda/require.hpp"
#include "acda/uq/distribution.hpp"

namespace acda::uq {

namespace {
void require_valid(const RecurrenceCoefficients& r) {
  if (r.size() < 1 || r.beta.size() != r.size())
    throw InvalidArgument("recurrence.size", std::to_string(r.size()),
                          "must be >= 1 with as many betas as alphas");
  for (Eigen::Index k = 0; k < r.size(); ++k) {
    if (!std::isfinite(r.alpha[k]))
      throw InvalidArgument("recurrence.alpha[" + std::to_string(k) + "]", to_text(r.alpha[k]),
                            "must be finite");
    if (k > 0 && (!(r.beta[k] > 0.0) || !std::isfinite(r.beta[k])))
      throw InvalidArgument("recurrence.beta[" + std::to_string(k) + "]", to_text(r.beta[k]), "must be > 0");
  }
}

/// The Christoffel weight 1 / sum_{k<n} p_k(x)^2 (p_k orthonormal): full relative accuracy, unlike the
/// squared eigenvector components. The sum is rescaled as it grows, so that tails underflow to 0 instead
/// of overflowing.
double christoffel_weight(const RecurrenceCoefficients& r, double x) {
  double previous = 0.0, current = 1.0, sum = 1.0, log_rescaled = 0.0;
  for (Eigen::Index k = 0; k + 1 < r.size(); ++k) {
    const double next =
        ((x - r.alpha[k]) * current - std::sqrt(r.beta[k]) * previous) / std::sqrt(r.beta[k + 1]);
    previous = current;
    current = next;
    sum += current * current;
    if (std::abs(current) > 1e100) {
      previous *= 1e-100;
      current *= 1e-100;
      sum *= 1e-200;
      log_rescaled += 200.0 * std::log(10.0);
    }
  }
  return std::exp(-std::log(sum) - log_rescaled);
}
}  // namespace

GaussRule golub_welsch(const RecurrenceCoefficients& recurrence) {
  require_valid(recurrence);
  const Eigen::Index n = recurrence.size();
  if (n == 1)
    return {recurrence.alpha, Eigen::VectorXd::Ones(1)};
  const Eigen::VectorXd off_diagonal = recurrence.beta.tail(n - 1).cwiseSqrt();
  // Solved for J - alpha_0 I: the solver's error scales with the matrix norm, which the shift to the
  // measure's mean makes the spread of the nodes instead of their distance from zero (U[10, 15]: 12.5).
  const double shift = recurrence.alpha[0];
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver;
  solver.computeFromTridiagonal((recurrence.alpha.array() - shift).matrix(), off_diagonal,
                                Eigen::EigenvaluesOnly);
  if (solver.info() != Eigen::Success)
    throw NumericalFailure("golub_welsch: the tridiagonal eigen-solver did not converge (" +
                           std::to_string(n) + " points)");
  GaussRule rule{(solver.eigenvalues().array() + shift).matrix(), Eigen::VectorXd(n)};
  for (Eigen::Index j = 0; j < n; ++j)
    rule.weights[j] = christoffel_weight(recurrence, rule.nodes[j]);
  const double total = rule.weights.sum();
  if (!rule.nodes.allFinite() || !rule.weights.allFinite() || !(total > 0.0))
    throw NumericalFailure("golub_welsch: non-finite nodes or weights (" + std::to_string(n) + " points)");
  rule.weights /= total;  // a probability measure: exactly one, whatever the rounding
  return rule;
}

GaussRule gauss_rule(const Distribution& distribution, int points) {
  require_point_count("points", points);
  try {
    return golub_welsch(distribution.recurrence(points));
  } catch (const InvalidArgument& error) {  // a recurrence double precision cannot hold
    throw NumericalFailure(distribution.describe() + ": its " + std::to_string(points) +
                           "-point Gauss rule is out of double precision's reach (" + error.what() + ")");
  }
}

}  // namespace acda::uq
