#pragma once
// The scales a distribution of acda::uq may have. Its Gauss rule is computed in double precision: the
// recurrence holds the scale squared, which must neither overflow nor underflow, and the nodes lie about a
// scale apart at the distribution's distance from 0, which must leave them distinct doubles.
#include <cmath>
#include <string>

#include "acda/error.hpp"
#include "acda/require.hpp"

namespace acda::uq::detail {

/// Below about 1e-16 the rules go wrong (the 5-, 20- and 100-point rules of U[0, 1e-18]: mean or variance
/// off by up to 1.3e-11 relative): Eigen's tridiagonal eigen-solver deflates on a test that is not invariant
/// to the matrix's scale.
inline constexpr double kMinScale = 1e-12;
inline constexpr double kMaxScale = 1e100;
/// A spread at least this fraction of the distance from 0: 100 Gauss nodes still distinct (at 1e-14 some
/// coincide).
inline constexpr double kMinRelativeScale = 1e-12;

/// "[lower, upper]", for messages.
inline std::string interval_text(double lower, double upper) {
  std::string text = "[";  // appended, not "[" + ...: GCC 12 warns falsely on that (-Wrestrict)
  text += to_text(lower);
  text += ", ";
  text += to_text(upper);
  text += "]";
  return text;
}

/// Throws acda::InvalidArgument naming `field` when the location `value` (a mean, a bound) is farther than
/// kMaxScale from 0.
inline void require_representable_location(const std::string& field, double value) {
  if (!(std::abs(value) <= kMaxScale))
    throw InvalidArgument(field, to_text(value),
                          "must be in [-1e100, 1e100] (its Gauss rule is computed in double precision)");
}

/// Throws acda::InvalidArgument(field, value, ...) when `scale` (a standard deviation, a width, 1 / rate;
/// called `what` in the message) is outside [kMinScale, kMaxScale] or below kMinRelativeScale times
/// `distance_from_zero` (the largest |x| that names the distribution's place: a mean, a bound).
inline void require_representable_scale(const std::string& field, const std::string& value,
                                        const std::string& what, double scale, double distance_from_zero) {
  if (!(scale >= kMinScale && scale <= kMaxScale))
    throw InvalidArgument(field, value,
                          what + " = " + to_text(scale) +
                              " must be in [1e-12, 1e100] (its Gauss rule is computed in double precision)");
  if (scale < kMinRelativeScale * distance_from_zero)
    throw InvalidArgument(field, value,
                          what + " = " + to_text(scale) + " must be at least 1e-12 of the distance from 0, " +
                              to_text(distance_from_zero) +
                              ": narrower, its Gauss nodes are not distinct doubles");
}

}  // namespace acda::uq::detail
