// The policy improver: the maximiser within the motor limit, warm-started from the last command (read off
// the value at the start, V(initial rate), which policy iteration reports).
#include <gtest/gtest.h>

#include <memory>

#include "acda/control/golden_section_optimizer.hpp"
#include "acda/control/policy_improver.hpp"
#include "acda/error.hpp"

namespace acda::control {
namespace {

ScalarObjective parabola(double peak_radps) {
  ScalarObjective objective;
  objective.value = [peak_radps](double u) { return -(u - peak_radps) * (u - peak_radps); };
  return objective;
}

TEST(PolicyImprover, FindsThePeakWithinTheMotorLimit) {
  PolicyImprover improver(std::make_unique<GoldenSectionOptimizer>(), 1.5, {});
  EXPECT_NEAR(improver.improve(parabola(0.3)).rate_radps, 0.3, 1e-4);
  EXPECT_NEAR(improver.improve(parabola(3.0)).rate_radps, 1.5, 1e-4);  // beyond the limit: on it
  EXPECT_NEAR(improver.improve(parabola(-3.0)).rate_radps, -1.5, 1e-4);
}

TEST(PolicyImprover, StartsFromTheLastCommandClampedAndFromZeroAfterReset) {
  PolicyImprover improver(std::make_unique<GoldenSectionOptimizer>(), 1.5, {});
  EXPECT_DOUBLE_EQ(improver.improve(parabola(0.3)).initial_value, -0.09);  // V(0)
  improver.commanded(1.0);
  EXPECT_DOUBLE_EQ(improver.improve(parabola(0.3)).initial_value, -0.49);  // V(1)
  improver.commanded(5.0);
  EXPECT_DOUBLE_EQ(improver.improve(parabola(0.3)).initial_value, -1.44);  // V(1.5): clamped
  improver.reset();
  EXPECT_DOUBLE_EQ(improver.improve(parabola(0.3)).initial_value, -0.09);
}

TEST(PolicyImprover, RefusesANullOptimizer) {
  EXPECT_THROW(PolicyImprover(nullptr, 1.5, {}), InvalidArgument);
}

}  // namespace
}  // namespace acda::control
