#pragma once
// Three-term recurrence of the monic orthogonal polynomials of a probability measure:
//   pi_{k+1}(x) = (x - alpha_k) pi_k(x) - beta_k pi_{k-1}(x),  pi_0 = 1, pi_{-1} = 0,
// with beta_0 = 1 (the measure's total mass: every measure here is a probability measure).
// Closed forms for the classical families; any other pdf goes through stieltjes.hpp.
#include <Eigen/Core>

namespace acda::uq {

/// The three-term recurrence of a measure's orthonormal polynomials.
struct RecurrenceCoefficients {
  Eigen::VectorXd alpha;  ///< alpha_0 .. alpha_{n-1}
  Eigen::VectorXd beta;   ///< beta_0 .. beta_{n-1}; beta_0 = 1, beta_k > 0
  /// n: the coefficients held.
  Eigen::Index size() const { return alpha.size(); }
};

/// Uniform on [-1, 1] (Legendre): alpha_k = 0, beta_k = k^2 / (4k^2 - 1).
RecurrenceCoefficients legendre_recurrence(int count);
/// Standard normal (probabilists' Hermite): alpha_k = 0, beta_k = k.
RecurrenceCoefficients hermite_recurrence(int count);
/// Exponential of rate 1 (Laguerre, weight e^-x on [0, inf)): alpha_k = 2k + 1, beta_k = k^2.
RecurrenceCoefficients laguerre_recurrence(int count);
/// Jacobi weight (1 - x)^a (1 + x)^b on [-1, 1], normalised; a, b > -1.
RecurrenceCoefficients jacobi_recurrence(int count, double a, double b);

/// The recurrence of the pushed-forward measure of y = shift + scale * x (scale > 0).
RecurrenceCoefficients affine_image(RecurrenceCoefficients recurrence, double shift, double scale);

/// The orthonormal polynomials p_0 .. p_{count-1} at x (p_0 = 1): sqrt(beta_{k+1}) p_{k+1} =
/// (x - alpha_k) p_k - sqrt(beta_k) p_{k-1}. Needs recurrence.size() >= count.
Eigen::VectorXd orthonormal_polynomials(const RecurrenceCoefficients& recurrence, double x, int count);

/// Throws acda::InvalidArgument unless 1 <= count <= kMaxRulePoints.
void require_point_count(const char* field, int count);
/// The most points of one Gauss rule.
inline constexpr int kMaxRulePoints = 4096;

}  // namespace acda::uq
