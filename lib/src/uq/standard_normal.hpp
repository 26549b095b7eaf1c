#pragma once
// The standard normal's cdf, upper tail and quantile (private to lib/src/uq).
#include <cmath>

#include <boost/math/special_functions/erf.hpp>

namespace acda::uq::detail {

inline constexpr double kSqrt2 = 1.41421356237309504880;
inline constexpr double kInvSqrt2Pi = 0.39894228040143267794;

inline double standard_normal_pdf(double z) {
  return kInvSqrt2Pi * std::exp(-0.5 * z * z);
}
inline double standard_normal_cdf(double z) {
  return 0.5 * std::erfc(-z / kSqrt2);
}
inline double standard_normal_upper_tail(double z) {
  return 0.5 * std::erfc(z / kSqrt2);
}
/// Phi^-1(p) for p in (0, 1), accurate in both tails.
inline double standard_normal_quantile(double p) {
  return -kSqrt2 * boost::math::erfc_inv(2.0 * p);
}
/// Q^-1(p): the z with upper tail p.
inline double standard_normal_upper_quantile(double p) {
  return kSqrt2 * boost::math::erfc_inv(2.0 * p);
}

}  // namespace acda::uq::detail
