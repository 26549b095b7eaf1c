#pragma once
// The exception types of acda: InvalidArgument for bad input from a user (a parameter out of range, a
// malformed distribution, a wrong size); NonFiniteResult for a study's result that is not a finite number,
// which no output file may hold. Numeric trouble inside a filter or solver is never thrown: it is recovered
// where it happens and counted in that component's summary.
#include <stdexcept>
#include <string>
#include <utility>

namespace acda {

/// Bad input from a user: a parameter out of range, a malformed distribution, a wrong size. The message is
/// "field = value: allowed".
class InvalidArgument : public std::invalid_argument {
 public:
  /// `field`: the parameter's name as the user sees it (e.g. "uav2.mobility.speed_min_mps");
  /// `value`: its offending value as text; `allowed`: what would have been accepted.
  InvalidArgument(std::string field, std::string value, std::string allowed)
      : std::invalid_argument(field + " = " + value + ": " + allowed),
        field_(std::move(field)),
        value_(std::move(value)),
        allowed_(std::move(allowed)) {}

  /// The parameter's name as the user sees it.
  const std::string& field() const { return field_; }
  /// Its offending value, as text.
  const std::string& value() const { return value_; }
  /// What would have been accepted.
  const std::string& allowed() const { return allowed_; }

 private:
  std::string field_, value_, allowed_;
};

/// A quantity of a study's result (the simulated truth, an estimate scored in a table) that is inf or NaN:
/// thrown where it appears, naming the step and the quantity, instead of writing it to a file.
class NonFiniteResult : public std::runtime_error {
 public:
  /// `where`: "step 12" (with the realisation's seed or the estimator where they matter); `quantity`: its
  /// name as in the output files ("rssi_true_dbm", "uav2 x_m"); `value`: its text ("inf", "nan").
  NonFiniteResult(std::string where, std::string quantity, std::string value)
      : std::runtime_error(where + ": " + quantity + " = " + value + ": not a finite number"),
        where_(std::move(where)),
        quantity_(std::move(quantity)) {}

  /// Where the value appeared ("step 12", with the seed or the estimator where they matter).
  const std::string& where() const { return where_; }
  /// The quantity's name as in the output files.
  const std::string& quantity() const { return quantity_; }

 private:
  std::string where_, quantity_;
};

}  // namespace acda
