// The excitation: the probing sweep's offset (its closed form), the opening lobes (how many, in which code,
// only those that went out counted) and the sequential lobing of GPS-denied control steps.
#include <gtest/gtest.h>

#include <cmath>

#include "acda/control/excitation.hpp"
#include "acda/model/angles.hpp"

namespace acda::control {
namespace {

double no_bearing() {
  ADD_FAILURE() << "the bearing's spread is read for a sequential lobe only";
  return 0.0;
}

TEST(Excitation, TheProbingSweepIsASineOfTheTimeTheAntennaGetsThere) {
  ExcitationOptions options;
  options.probe_amplitude_rad = 0.3;
  options.probe_period_s = 8.0;
  const Excitation excitation(options);
  for (double t : {0.0, 1.0, 2.5, 7.0})
    EXPECT_DOUBLE_EQ(excitation.probe_offset_rad(true, t, 1.0),
                     0.3 * std::sin(2.0 * model::kPi * (t + 1.0) / 8.0));
  EXPECT_EQ(excitation.probe_offset_rad(false, 1.0, 1.0), 0.0);  // the control phase does not probe
  EXPECT_EQ(Excitation(ExcitationOptions{}).probe_offset_rad(true, 1.0, 1.0), 0.0);
}

TEST(Excitation, OpeningLobesGoOutInTheLobingsCodeAndCountOnlyWhenCommanded) {
  ExcitationOptions options;
  options.opening_lobe_steps = 4;
  options.opening_lobe_amplitude_rad = 0.25;
  options.lobing.code = LobeCode::kPairs;  // + + - -
  Excitation excitation(options);
  const double expected[] = {0.25, 0.25, -0.25, -0.25};
  for (double offset : expected) {
    const auto lobe = excitation.lobe(true, false, no_bearing);
    ASSERT_TRUE(lobe);
    EXPECT_EQ(lobe->kind, LobeKind::kOpening);
    EXPECT_DOUBLE_EQ(lobe->offset_rad, offset);
    // A lobe whose command did not go out is asked for again.
    EXPECT_DOUBLE_EQ(excitation.lobe(true, false, no_bearing)->offset_rad, offset);
    excitation.commanded(LobeKind::kOpening);
  }
  EXPECT_FALSE(excitation.lobe(true, false, no_bearing));
  EXPECT_FALSE(excitation.lobe(false, false, no_bearing));  // no sequential lobing configured
  excitation.reset();
  EXPECT_TRUE(excitation.lobe(true, false, no_bearing));
}

TEST(Excitation, SequentialLobesAlternateOnGpsDeniedControlStepsAndShrinkWithTheBearingSpread) {
  ExcitationOptions options;
  options.lobing.amplitude_rad = 0.2;
  options.lobing.bearing_sigmas = 2.0;
  Excitation excitation(options);
  EXPECT_FALSE(excitation.lobe(false, false, no_bearing));  // GPS on: the policy's step
  int asked = 0;
  const auto bearing = [&asked] {
    ++asked;
    return 0.05;
  };
  const double expected[] = {0.1, -0.1, 0.1, -0.1};  // min(0.2, 2 * 0.05), code + - + -
  for (double offset : expected) {
    const auto lobe = excitation.lobe(false, true, bearing);
    ASSERT_TRUE(lobe);
    EXPECT_EQ(lobe->kind, LobeKind::kSequential);
    EXPECT_DOUBLE_EQ(lobe->offset_rad, offset);
  }
  EXPECT_EQ(asked, 4);
}

}  // namespace
}  // namespace acda::control
