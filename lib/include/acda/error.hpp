#pragma once
// The one exception type of acda for bad input from a user (a parameter out of range, a malformed
// distribution, a wrong size). Numeric trouble inside a filter or solver is never thrown: it is
// recovered where it happens and counted in that component's summary.
#include <stdexcept>
#include <string>

namespace acda {

class InvalidArgument : public std::invalid_argument {
 public:
  /// `field`: the parameter's name as the user sees it (e.g. "uav2.mobility.speed_min_mps");
  /// `value`: its offending value as text; `allowed`: what would have been accepted.
  InvalidArgument(std::string field, std::string value, std::string allowed)
      : std::invalid_argument(field + " = " + value + ": " + allowed),
        field_(std::move(field)),
        value_(std::move(value)),
        allowed_(std::move(allowed)) {}

  const std::string& field() const { return field_; }
  const std::string& value() const { return value_; }
  const std::string& allowed() const { return allowed_; }

 private:
  std::string field_, value_, allowed_;
};

}  // namespace acda
