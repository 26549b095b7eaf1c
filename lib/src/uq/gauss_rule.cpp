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
}  // namespace

GaussRule golub_welsch(const RecurrenceCoefficients& recurrence) {
  require_valid(recurrence);
  const Eigen::Index n = recurrence.size();
  if (n == 1)
    return {recurrence.alpha, Eigen::VectorXd::Ones(1)};
  const Eigen::VectorXd off_diagonal = recurrence.beta.tail(n - 1).cwiseSqrt();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver;
  solver.computeFromTridiagonal(recurrence.alpha, off_diagonal, Eigen::ComputeEigenvectors);
  if (solver.info() != Eigen::Success)
    throw NumericalFailure("golub_welsch: the tridiagonal eigen-solver did not converge (" +
                           std::to_string(n) + " points)");
  GaussRule rule{solver.eigenvalues(), solver.eigenvectors().row(0).transpose().cwiseAbs2()};
  const double total = rule.weights.sum();
  if (!rule.nodes.allFinite() || !rule.weights.allFinite() || !(total > 0.0))
    throw NumericalFailure("golub_welsch: non-finite nodes or weights (" + std::to_string(n) + " points)");
  rule.weights /= total;  // a probability measure: exactly one, whatever the rounding of the eigenvectors
  return rule;
}

GaussRule gauss_rule(const Distribution& distribution, int points) {
  require_point_count("points", points);
  return golub_welsch(distribution.recurrence(points));
}

}  // namespace acda::uq
