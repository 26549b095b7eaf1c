#include "acda/uq/recurrence.hpp"

#include <cmath>
#include <string>

#include "acda/error.hpp"
#include "acda/require.hpp"

namespace acda::uq {

void require_point_count(const char* field, int count) {
  if (count < 1 || count > kMaxRulePoints)
    throw InvalidArgument(field, std::to_string(count),
                          "must be in [1, " + std::to_string(kMaxRulePoints) + "]");
}

namespace {
RecurrenceCoefficients sized(int count) {
  require_point_count("points", count);
  RecurrenceCoefficients r{Eigen::VectorXd::Zero(count), Eigen::VectorXd::Zero(count)};
  r.beta[0] = 1.0;
  return r;
}
}  // namespace

RecurrenceCoefficients legendre_recurrence(int count) {
  RecurrenceCoefficients r = sized(count);
  for (int k = 1; k < count; ++k)
    r.beta[k] = double(k) * k / (4.0 * k * k - 1.0);
  return r;
}

RecurrenceCoefficients hermite_recurrence(int count) {
  RecurrenceCoefficients r = sized(count);
  for (int k = 1; k < count; ++k)
    r.beta[k] = k;
  return r;
}

RecurrenceCoefficients laguerre_recurrence(int count) {
  RecurrenceCoefficients r = sized(count);
  for (int k = 0; k < count; ++k)
    r.alpha[k] = 2.0 * k + 1.0;
  for (int k = 1; k < count; ++k)
    r.beta[k] = double(k) * k;
  return r;
}

RecurrenceCoefficients jacobi_recurrence(int count, double a, double b) {
  if (!(a > -1.0) || !std::isfinite(a))
    throw InvalidArgument("jacobi.a", to_text(a), "must be > -1");
  if (!(b > -1.0) || !std::isfinite(b))
    throw InvalidArgument("jacobi.b", to_text(b), "must be > -1");
  RecurrenceCoefficients r = sized(count);
  // Monic Jacobi recurrence (Gautschi, "Orthogonal Polynomials", Table 1.1); k = 0 and k = 1 in the
  // forms without the removable 0/0 at a + b = 0 and a + b = -1.
  r.alpha[0] = (b - a) / (a + b + 2.0);
  for (int k = 1; k < count; ++k) {
    const double s = 2.0 * k + a + b;
    r.alpha[k] = (b * b - a * a) / (s * (s + 2.0));
  }
  if (count > 1)
    r.beta[1] = 4.0 * (1.0 + a) * (1.0 + b) / ((2.0 + a + b) * (2.0 + a + b) * (3.0 + a + b));
  for (int k = 2; k < count; ++k) {
    const double s = 2.0 * k + a + b;
    r.beta[k] = 4.0 * k * (k + a) * (k + b) * (k + a + b) / (s * s * (s + 1.0) * (s - 1.0));
  }
  return r;
}

RecurrenceCoefficients affine_image(RecurrenceCoefficients recurrence, double shift, double scale) {
  recurrence.alpha = (shift + scale * recurrence.alpha.array()).matrix();
  recurrence.beta.tail(recurrence.size() - 1) *= scale * scale;
  return recurrence;
}

Eigen::VectorXd orthonormal_polynomials(const RecurrenceCoefficients& recurrence, double x, int count) {
  Eigen::VectorXd p(count);
  p[0] = 1.0;
  if (count > 1)
    p[1] = (x - recurrence.alpha[0]) / std::sqrt(recurrence.beta[1]);
  for (int k = 1; k + 1 < count; ++k)
    p[k + 1] = ((x - recurrence.alpha[k]) * p[k] - std::sqrt(recurrence.beta[k]) * p[k - 1]) /
               std::sqrt(recurrence.beta[k + 1]);
  return p;
}

}  // namespace acda::uq
