// `acda list` end to end: every registered component by kind, the solver back-ends of this build among them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "acda_process.hpp"

namespace acda::test {
namespace {

using ::testing::HasSubstr;

TEST(ListCommand, PrintsEveryKindWithTheLibrarysAndTheBackEndsComponents) {
  AcdaSandbox sandbox;
  const AcdaResult result = sandbox.run("list");
  ASSERT_EQ(result.exit_status, 0) << result.err;
  for (const char* text :
       {"uncertainty backends (", "environment fitters (", "policy optimizers (", "remote estimators (",
        "antenna controllers (", "\n  mpcm ", "\n  monte-carlo ", "\n  newton ", "\n  ceres-huber ",
        "\n  LN_BOBYQA ", "\n  golden_section ", "\n  mpcm-ukf paper ", "\n  particle filter ",
        "\n  gps-alignment ", "\n  hold ", "maneuver processes (", "\n  smooth-turn ", "\n  gauss-markov "})
    EXPECT_THAT(result.out, HasSubstr(text));
  EXPECT_THAT(result.out, ::testing::Not(HasSubstr("not available")));  // this build has every back-end
}

TEST(ListCommand, OneKindOnlyAndAnUnknownKindIsRefused) {
  AcdaSandbox sandbox;
  const AcdaResult fitters = sandbox.run("list fitters");
  ASSERT_EQ(fitters.exit_status, 0) << fitters.err;
  EXPECT_THAT(fitters.out, HasSubstr("environment fitters"));
  EXPECT_THAT(fitters.out, ::testing::Not(HasSubstr("uncertainty backends")));
  const AcdaResult unknown = sandbox.run("list solvers");
  EXPECT_EQ(unknown.exit_status, 2);
  EXPECT_THAT(unknown.err, HasSubstr("backends"));
}

}  // namespace
}  // namespace acda::test
