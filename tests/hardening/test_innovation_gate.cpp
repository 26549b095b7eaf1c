// The innovation gate's options and thresholds (innovation_gate.hpp), and its bound that spares the exact
// squares: the same decisions as theirs over random covariances and innovations.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "../support/rejected_field.hpp"
#include "acda/estimation/innovation_gate.hpp"

namespace acda::estimation {
namespace {

std::string field_rejected(const GateOptions& options) {
  return testing_support::rejected_field([&] { options.validate("ukf.gate."); });
}

TEST(InnovationGate, OptionsOutOfRangeNameTheirField) {
  EXPECT_EQ(field_rejected(GateOptions{}), "");
  EXPECT_EQ(field_rejected(GateOptions{.probability = 0.5}), "ukf.gate.probability");
  EXPECT_EQ(field_rejected(GateOptions{.probability = -1e-3}), "ukf.gate.probability");
  EXPECT_EQ(field_rejected(GateOptions{.recovery_after = 0}), "ukf.gate.recovery_after");
  EXPECT_EQ(field_rejected(GateOptions{.noise_margin = -1.0}), "ukf.gate.noise_margin");
  EXPECT_EQ(field_rejected(GateOptions{.rssi_noise_margin = 101.0}), "ukf.gate.rssi_noise_margin");
}

TEST(InnovationGate, ThresholdsAreChiSquareQuantiles) {
  const InnovationGate gate(GateOptions{.probability = 1e-12});
  // Two degrees of freedom: P(X > x) = exp(-x / 2), so x = -2 ln p; one: P(|N(0,1)| > 7.1305) = 1e-12.
  EXPECT_NEAR(gate.threshold(2), -2.0 * std::log(1e-12), 1e-9);
  EXPECT_NEAR(std::sqrt(gate.threshold(1)), 7.1305068, 1e-6);
  EXPECT_FALSE(InnovationGate(GateOptions{.probability = 0.0}).enabled());
}

TEST(InnovationGate, EachPartIsTestedWithItsOwnMargin) {
  const InnovationGate gate(GateOptions{.noise_margin = 5.0, .rssi_noise_margin = 2.0});
  const GateParts<3> fused{GatePart::kWhole, GatePart::kWhole, GatePart::kRssiBesideFix};
  const Matrix<3> noise = Eigen::Vector3d(1.0, 1.0, 4.0).asDiagonal();  // GPS 1 m, RSSI 2 dB
  const Matrix<3> tested = gate.tested_covariance<3>(Matrix<3>::Identity(), noise, fused);
  // S + D R D: 1 + 25 * 1 for the fix, 1 + 4 * 4 for the RSSI, no cross terms.
  EXPECT_DOUBLE_EQ(tested(0, 0), 26.0);
  EXPECT_DOUBLE_EQ(tested(1, 1), 26.0);
  EXPECT_DOUBLE_EQ(tested(2, 2), 17.0);
  EXPECT_DOUBLE_EQ(tested(0, 2), 0.0);
}

TEST(InnovationGate, AGatedPartLeavesTheOtherAdmittedAndRecoversAfterTheCount) {
  InnovationGate gate(GateOptions{.recovery_after = 2});
  const GateParts<3> fused{GatePart::kWhole, GatePart::kWhole, GatePart::kRssiBesideFix};
  const PartSquares rssi_outlier{1.0, 1e4};  // the fix inside its quantile, the RSSI far outside
  long gated = 0, recoveries = 0;
  for (int update = 0; update < 2; ++update) {
    const GateDecision<3> decision = gate.decide<3>(rssi_outlier, fused, gated, recoveries);
    EXPECT_TRUE(decision.admitted[0] && decision.admitted[1]);
    EXPECT_FALSE(decision.admitted[2]);
    EXPECT_FALSE(decision.recovery);
  }
  const GateDecision<3> third = gate.decide<3>(rssi_outlier, fused, gated, recoveries);
  EXPECT_TRUE(third.recovery);
  EXPECT_TRUE(third.admitted.all());
  EXPECT_NEAR(third.excess, 1e4 / gate.threshold(1), 1e-9);
  EXPECT_EQ(gated, 2);
  EXPECT_EQ(recoveries, 1);
}

TEST(InnovationGate, ThePartSquaresDecideAsTheExactOnes) {
  // Random fused measurements: S = A A^T at scales 1e-3 to 1e6 (condition numbers up to about 1e9), R
  // diagonal or with a cross term, the innovation scaled about the gate. Each part: admitted by part_squares
  // exactly when by the exact d^2; a gated part's value the exact one; a bound never below d^2.
  const InnovationGate gate(GateOptions{});
  const GateParts<3> fused{GatePart::kWhole, GatePart::kWhole, GatePart::kRssiBesideFix};
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  int bounded = 0, exact = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    Matrix<3> a;
    for (int i = 0; i < 9; ++i)
      a(i) = normal(rng) * std::pow(10.0, 4.5 * uniform(rng) - 1.5);
    const Matrix<3> noise_diagonal =
        Eigen::Vector3d(1.0 + uniform(rng), 1.0, 4.0 * uniform(rng) + 0.1).asDiagonal();
    Matrix<3> noise = noise_diagonal;
    if (trial % 4 == 3)
      noise(0, 1) = noise(1, 0) = 0.3;  // a cross term: no bound, the exact squares
    const Matrix<3> s = a * a.transpose() + noise;
    Vector<3> innovation;
    for (int i = 0; i < 3; ++i)
      innovation[i] = normal(rng) * std::pow(10.0, 3.0 * uniform(rng) - 0.5);
    const PartSquares screened = gate.part_squares<3>(innovation, s, noise, fused);
    const PartSquares squares =
        part_innovation_squares<3>(innovation, gate.tested_covariance<3>(s, noise, fused), fused);
    const bool by_bound = screened != squares;
    (by_bound ? bounded : exact) += 1;
    for (std::size_t part = 0; part < 2; ++part) {
      const double threshold = gate.threshold(part == 0 ? 2 : 1);
      ASSERT_EQ(screened[part] <= threshold, squares[part] <= threshold) << trial << " part " << part;
      if (squares[part] > threshold) {
        EXPECT_EQ(screened[part], squares[part]) << trial;
      }
      if (by_bound) {
        EXPECT_GE(screened[part], squares[part] * (1.0 - 1e-12)) << trial;
      }
    }
  }
  EXPECT_GT(bounded, 1000);  // both paths taken
  EXPECT_GT(exact, 1000);
  // A non-finite innovation is gated: +inf from the exact squares.
  const Vector<3> nan_innovation(NAN, 0.0, 0.0);
  const Matrix<3> identity = Matrix<3>::Identity();
  EXPECT_TRUE(std::isinf(gate.part_squares<3>(nan_innovation, identity, identity, fused)[0]));
}

}  // namespace
}  // namespace acda::estimation
