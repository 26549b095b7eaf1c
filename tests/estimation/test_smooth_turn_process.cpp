// The smooth-turn process of the filters: its batch step (fixed-size, any-size, and with the trig given by
// the caller, as the switching estimator's branches take it) gives the same numbers, and those of the model's
// step_smooth_turn (std::cos, std::sin) up to rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "acda/estimation/smooth_turn_process.hpp"
#include "acda/uq/batch_math.hpp"

namespace acda::estimation {
namespace {

TEST(SmoothTurnProcess, BatchStepsAgreeWithGivenTrigAndWithTheModel) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (const model::MotionIntegrator integrator :
       {model::MotionIntegrator::kPaperEuler, model::MotionIntegrator::kExactArc}) {
    for (int trial = 0; trial < 50; ++trial) {
      Eigen::Matrix<double, 3, 7> states;
      for (int j = 0; j < 7; ++j)  // headings near +-pi included
        states.col(j) << 100.0 * uniform(rng), 100.0 * uniform(rng),
            j % 3 == 0 ? model::kPi - 0.05 * uniform(rng) : model::kPi * uniform(rng);
      const SmoothTurnProcess process{{12.0 + 5.0 * uniform(rng), 0.05 * uniform(rng)}, 1.0, integrator};
      Eigen::Matrix<double, 3, 7> next, sines, cosines;
      EXPECT_TRUE(process(states, next, sines, cosines).is_angle[2]);

      const Eigen::MatrixXd any_size = states;
      Eigen::Matrix<double, 3, Eigen::Dynamic> next_any(3, 7), sines_any(3, 7), cosines_any(3, 7);
      process(any_size, next_any, sines_any, cosines_any);

      double headings[7], heading_sines[7], heading_cosines[7];
      for (int j = 0; j < 7; ++j)
        headings[j] = states(2, j);
      uq::batch_sincos(headings, heading_sines, heading_cosines, 7);
      const double turn = process.maneuver.turn_rate_radps() * process.step_s;
      double turn_sine = 0.0, turn_cosine = 0.0;
      uq::batch_sincos(&turn, &turn_sine, &turn_cosine, 1);
      const SmoothTurnTrig trig{heading_sines, heading_cosines, turn_sine, turn_cosine};
      SmoothTurnProcess given = process;
      given.trig = &trig;
      Eigen::Matrix<double, 3, 7> next_given, sines_given, cosines_given;
      given(states, next_given, sines_given, cosines_given);

      EXPECT_EQ(next, next_any);
      EXPECT_EQ(next, next_given);
      EXPECT_EQ(sines.row(2), sines_any.row(2));
      EXPECT_EQ(cosines.row(2), cosines_given.row(2));
      EXPECT_EQ(sines.row(2), sines_given.row(2));
      for (int j = 0; j < 7; ++j) {
        const Vector<3> truth = model::step_smooth_turn(states.col(j), process.maneuver, 1.0, integrator);
        EXPECT_LT((next.col(j).head<2>() - truth.head<2>()).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_LT(std::abs(model::angle_difference(next(2, j), truth[2])), 1e-14);
        EXPECT_NEAR(sines(2, j), std::sin(truth[2]), 1e-14);
        EXPECT_NEAR(cosines(2, j), std::cos(truth[2]), 1e-14);
      }
    }
  }
}

}  // namespace
}  // namespace acda::estimation
