// Sequential lobing's codes: the properties the two UAVs rely on (each code without a constant part, the two
// orthogonal over four steps, so that neither UAV reads the other's lobing), and the range check.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/rejected_field.hpp"
#include "acda/control/lobing.hpp"

namespace acda::control {
namespace {

TEST(SequentialLobing, CodesAreTheDocumentedSignPatterns) {
  const SequentialLobing alternate{0.2, LobeCode::kAlternate}, pairs{0.2, LobeCode::kPairs};
  const double expected_alternate[] = {0.2, -0.2, 0.2, -0.2, 0.2, -0.2, 0.2, -0.2};
  const double expected_pairs[] = {0.2, 0.2, -0.2, -0.2, 0.2, 0.2, -0.2, -0.2};
  for (long i = 0; i < 8; ++i) {
    EXPECT_EQ(alternate.offset_rad(i), expected_alternate[i]) << i;
    EXPECT_EQ(pairs.offset_rad(i), expected_pairs[i]) << i;
  }
}

TEST(SequentialLobing, CodesHaveNoConstantPartAndAreOrthogonalOverFourSteps) {
  const SequentialLobing alternate{1.0, LobeCode::kAlternate}, pairs{1.0, LobeCode::kPairs};
  for (long start = 0; start < 8; start += 4) {
    double sum_alternate = 0.0, sum_pairs = 0.0, cross = 0.0;
    for (long i = start; i < start + 4; ++i) {
      sum_alternate += alternate.offset_rad(i);
      sum_pairs += pairs.offset_rad(i);
      cross += alternate.offset_rad(i) * pairs.offset_rad(i);
    }
    EXPECT_EQ(sum_alternate, 0.0);
    EXPECT_EQ(sum_pairs, 0.0);
    EXPECT_EQ(cross, 0.0);
  }
}

TEST(SequentialLobing, AmplitudeOutsideZeroToHalfPiIsRejected) {
  const auto field = [](double amplitude) {
    return testing_support::rejected_field([&] {
      SequentialLobing{amplitude, LobeCode::kAlternate}.validate("lobing.");
    });
  };
  EXPECT_EQ(field(0.0), "");
  EXPECT_EQ(field(0.3), "");
  EXPECT_EQ(field(-0.1), "lobing.amplitude_rad");
  EXPECT_EQ(field(0.5 * M_PI), "lobing.amplitude_rad");
  EXPECT_EQ(field(std::nan("")), "lobing.amplitude_rad");
}

}  // namespace
}  // namespace acda::control
