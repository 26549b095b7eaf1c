#pragma once
// Small validation helpers: each throws acda::InvalidArgument naming the field, its value and the range.
#include <cmath>
#include <sstream>
#include <string>

#include "acda/error.hpp"

namespace acda {

/// Full-precision text of a number, for messages.
inline std::string to_text(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

/// Throws acda::InvalidArgument "field = value: must be a finite number" when `value` is inf or NaN.
inline void require_finite(const std::string& field, double value) {
  if (!std::isfinite(value))
    throw InvalidArgument(field, to_text(value), "must be a finite number");
}

/// Throws acda::InvalidArgument "field = value: must be > 0" unless `value` is finite and > 0.
inline void require_positive(const std::string& field, double value) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw InvalidArgument(field, to_text(value), "must be > 0");
}

/// Throws acda::InvalidArgument "field = value: must be >= 0" unless `value` is finite and >= 0.
inline void require_non_negative(const std::string& field, double value) {
  if (!(value >= 0.0) || !std::isfinite(value))
    throw InvalidArgument(field, to_text(value), "must be >= 0");
}

/// A result's quantity is finite: throws acda::NonFiniteResult naming `where` and `quantity` otherwise.
inline void require_finite_result(const std::string& where, const std::string& quantity, double value) {
  if (!std::isfinite(value))
    throw NonFiniteResult(where, quantity, to_text(value));
}

/// Throws acda::InvalidArgument "field = value: must be in [lo, hi]" unless lo <= value <= hi (NaN never is).
inline void require_in_range(const std::string& field, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi))
    throw InvalidArgument(field, to_text(value), "must be in [" + to_text(lo) + ", " + to_text(hi) + "]");
}

}  // namespace acda
