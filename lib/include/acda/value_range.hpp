#pragma once
// An interval of allowed values of one parameter: what validation checks and what the documentation prints,
// from the same numbers (acda/parameter_ranges.hpp names them). Either end may be open; an angle's ends are
// given in multiples of pi and printed so ("[-4 pi, 4 pi]", "[0, pi/2)").
#include <cmath>
#include <concepts>
#include <numbers>
#include <string>

#include "acda/error.hpp"
#include "acda/require.hpp"

namespace acda {

/// An interval of allowed values of one parameter, either end open or closed; an angle's ends in multiples
/// of pi (`in_pi`).
struct ValueRange {
  double lo = 0.0;       ///< the lower end (in multiples of pi when in_pi).
  double hi = 0.0;       ///< the upper end (in multiples of pi when in_pi).
  bool lo_open = false;  ///< (lo, ...: lo itself is not allowed.
  bool hi_open = false;  ///< ..., hi): hi itself is not allowed.
  bool in_pi = false;    ///< lo and hi are multiples of pi (an angle in rad).

  /// The lower end in the parameter's unit (lo * pi when in_pi).
  constexpr double lower() const { return in_pi ? lo * std::numbers::pi : lo; }
  /// The upper end in the parameter's unit (hi * pi when in_pi).
  constexpr double upper() const { return in_pi ? hi * std::numbers::pi : hi; }
  /// Whether `value` lies in the interval (NaN never does).
  constexpr bool contains(double value) const {
    return (lo_open ? value > lower() : value >= lower()) && (hi_open ? value < upper() : value <= upper());
  }
  /// "[-50, 60]", "(0, 300]", "[-4 pi, 4 pi]", "[0, pi/2)".
  std::string text() const {
    std::string out(lo_open ? "(" : "[");  // appended, not a chain of + (GCC 12's false -Wrestrict)
    out.append(end_text(lo)).append(", ").append(end_text(hi)).append(hi_open ? ")" : "]");
    return out;
  }

 private:
  std::string end_text(double end) const {
    if (!in_pi || end == 0.0)
      return to_text(end);
    std::string out(end < 0.0 ? "-" : "");
    const double m = std::abs(end);
    if (m == 1.0)
      return out.append("pi");
    if (m < 1.0 && std::round(1.0 / m) * m == 1.0)
      return out.append("pi/").append(to_text(std::round(1.0 / m)));
    return out.append(to_text(m)).append(" pi");
  }
};

/// Throws acda::InvalidArgument "field = value: must be in <range>" unless `range` contains `value`.
inline void require_in(const std::string& field, double value, const ValueRange& range) {
  if (!range.contains(value))
    throw InvalidArgument(field, to_text(value), "must be in " + range.text());
}

/// The same for a whole number (a count), its value printed as one.
template <std::integral Whole>
void require_in(const std::string& field, Whole value, const ValueRange& range) {
  if (!range.contains(static_cast<double>(value)))
    throw InvalidArgument(field, std::to_string(value), "must be in " + range.text());
}

}  // namespace acda
