#pragma once
// The plausibility check of a stream of positions (a GPS track): a position farther from the last accepted
// one than the UAV can fly in the steps since (max speed x step x steps, plus a noise allowance) is a jump,
// not a flight, and is refused, counted. After `recovery_after` refusals in a row the next position is
// accepted whatever its distance: the reference was the wrong one. Used by the raw GPS reference and the
// intention estimator, whose positions are their own estimates and so cannot be down-weighted, only refused.
#include <limits>
#include <optional>
#include <string>

#include <Eigen/Core>

namespace acda::estimation {

/// The options of PositionJumpCheck.
struct PositionJumpOptions {
  double max_speed_mps = std::numeric_limits<double>::infinity();  ///< > 0; +inf: nothing refused
  double step_s = 1.0;                                             ///< > 0
  double noise_allowance_m = 0.0;                                  ///< >= 0, added to the reach
  int recovery_after = 5;                                          ///< >= 1
};

/// The plausibility check of a stream of positions: a jump further than the UAV can fly since the last
/// accepted position is refused; after `recovery_after` refusals in a row the next position is accepted.
class PositionJumpCheck {
 public:
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  PositionJumpCheck(const PositionJumpOptions& options, const std::string& prefix);
  /// One step with the finite `position_m`: whether it is accepted (it then becomes the reference).
  bool accept(const Eigen::Vector2d& position_m);
  /// One step without a position.
  void skip() { ++steps_since_accepted_; }
  /// Forgets the reference (a new flight); the count runs on.
  void reset();
  /// Positions refused so far.
  long refused() const { return refused_; }

 private:
  PositionJumpOptions options_;
  std::optional<Eigen::Vector2d> last_accepted_m_;
  long steps_since_accepted_ = 0, refused_in_a_row_ = 0, refused_ = 0;
};

}  // namespace acda::estimation
