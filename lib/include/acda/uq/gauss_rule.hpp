#pragma once
// Gauss rules from recurrence coefficients by Golub-Welsch: the nodes are the eigenvalues of the
// symmetric tridiagonal Jacobi matrix (alpha on the diagonal, sqrt(beta_k) off it); the weights, equal
// to the squared first components of its eigenvectors, are computed as Christoffel numbers
// 1 / sum_k p_k(x_j)^2 for full relative accuracy. A rule of n points integrates polynomials of degree
// <= 2n - 1 exactly against its measure. Weights sum to one.
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "acda/uq/recurrence.hpp"

namespace acda::uq {

class Distribution;

/// A Gauss quadrature rule of a probability measure.
struct GaussRule {
  Eigen::VectorXd nodes;    ///< increasing
  Eigen::VectorXd weights;  ///< positive, sum to 1
  /// The number of nodes.
  Eigen::Index size() const { return nodes.size(); }
};

/// Numeric failure of a routine that cannot return a result (not bad user input): names the routine.
class NumericalFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The rule of the first recurrence.size() coefficients. Throws acda::InvalidArgument when a
/// coefficient is not finite or a beta_k (k >= 1) is not positive, NumericalFailure when the
/// eigen-solver does not converge or returns non-finite values.
GaussRule golub_welsch(const RecurrenceCoefficients& recurrence);

/// The `points`-point Gauss rule of a distribution (its recurrence, then Golub-Welsch). Throws
/// acda::InvalidArgument for a bad `points`, NumericalFailure naming the distribution (describe()) when its
/// recurrence or rule is not finite in double precision.
GaussRule gauss_rule(const Distribution& distribution, int points);

}  // namespace acda::uq
