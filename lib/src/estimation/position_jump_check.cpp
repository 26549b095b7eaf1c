#include "acda/estimation/position_jump_check.hpp"

#include <cmath>

#include "acda/require.hpp"

namespace acda::estimation {

PositionJumpCheck::PositionJumpCheck(const PositionJumpOptions& options, const std::string& prefix)
    : options_(options) {
  if (!(options.max_speed_mps > 0.0))
    throw InvalidArgument(prefix + "max_speed_mps", to_text(options.max_speed_mps),
                          "must be > 0 (+inf: no check)");
  require_positive(prefix + "step_s", options.step_s);
  require_non_negative(prefix + "noise_allowance_m", options.noise_allowance_m);
  if (options.recovery_after < 1)
    throw InvalidArgument(prefix + "recovery_after", std::to_string(options.recovery_after), "must be >= 1");
}

bool PositionJumpCheck::accept(const Eigen::Vector2d& position_m) {
  ++steps_since_accepted_;
  if (last_accepted_m_ && std::isfinite(options_.max_speed_mps) &&
      refused_in_a_row_ < options_.recovery_after) {
    const double reach_m =
        options_.max_speed_mps * options_.step_s * static_cast<double>(steps_since_accepted_) +
        options_.noise_allowance_m;
    if ((position_m - *last_accepted_m_).norm() > reach_m) {
      ++refused_;
      ++refused_in_a_row_;
      return false;
    }
  }
  last_accepted_m_ = position_m;
  steps_since_accepted_ = refused_in_a_row_ = 0;
  return true;
}

void PositionJumpCheck::reset() {
  last_accepted_m_.reset();
  steps_since_accepted_ = refused_in_a_row_ = 0;
}

}  // namespace acda::estimation
