// The plausibility check of a position stream (position_jump_check.hpp).
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "../support/rejected_field.hpp"
#include "acda/estimation/position_jump_check.hpp"

namespace acda::estimation {
namespace {

// Reach after s steps: 10 m/s x 1 s x s + 2 m.
const PositionJumpOptions kTenMetresAStep{
    .max_speed_mps = 10.0, .step_s = 1.0, .noise_allowance_m = 2.0, .recovery_after = 3};

TEST(PositionJumpCheck, RefusesWhatTheSpeedCannotReachAndCountsIt) {
  PositionJumpCheck check(kTenMetresAStep, "");
  EXPECT_TRUE(check.accept({0.0, 0.0}));    // the first position is the reference
  EXPECT_TRUE(check.accept({12.0, 0.0}));   // 12 m: exactly the reach of one step
  EXPECT_FALSE(check.accept({24.5, 0.0}));  // 12.5 m from the reference
  EXPECT_TRUE(check.accept({12.0, 21.9}));  // two steps since the reference: reach 22 m
  EXPECT_EQ(check.refused(), 1);
}

TEST(PositionJumpCheck, AStepWithoutAPositionWidensTheReach) {
  PositionJumpCheck check(kTenMetresAStep, "");
  check.accept({0.0, 0.0});
  check.skip();
  EXPECT_TRUE(check.accept({22.0, 0.0}));
}

TEST(PositionJumpCheck, AcceptsAfterTheRecoveryCountAndForgetsOnReset) {
  PositionJumpCheck check(kTenMetresAStep, "");
  check.accept({0.0, 0.0});
  for (int i = 0; i < 3; ++i)
    EXPECT_FALSE(check.accept({5000.0, 0.0}));
  EXPECT_TRUE(check.accept({5000.0, 0.0}));  // a lasting offset is followed
  EXPECT_EQ(check.refused(), 3);
  check.reset();
  EXPECT_TRUE(check.accept({-9000.0, 0.0}));  // no reference after a reset
  EXPECT_EQ(check.refused(), 3);
}

TEST(PositionJumpCheck, InfiniteSpeedRefusesNothing) {
  PositionJumpCheck check(PositionJumpOptions{}, "");
  check.accept({0.0, 0.0});
  EXPECT_TRUE(check.accept({1e9, -1e9}));
}

std::string field_rejected(const PositionJumpOptions& options) {
  return testing_support::rejected_field([&] { PositionJumpCheck check(options, "jump."); });
}

TEST(PositionJumpCheck, OptionsOutOfRangeNameTheirField) {
  EXPECT_EQ(field_rejected(kTenMetresAStep), "");
  EXPECT_EQ(field_rejected({.max_speed_mps = 0.0}), "jump.max_speed_mps");
  EXPECT_EQ(field_rejected({.max_speed_mps = std::numeric_limits<double>::quiet_NaN()}),
            "jump.max_speed_mps");
  EXPECT_EQ(field_rejected({.step_s = 0.0}), "jump.step_s");
  EXPECT_EQ(field_rejected({.noise_allowance_m = -1.0}), "jump.noise_allowance_m");
  EXPECT_EQ(field_rejected({.recovery_after = 0}), "jump.recovery_after");
}

}  // namespace
}  // namespace acda::estimation
