// The particle filter's motion over the cloud (lib/src/estimation/particle_motion_kernel.hpp) against
// model::step_smooth_turn particle by particle, bit for bit: headings inside the range, across +-pi, at
// -pi, beyond a turn, NaN; and the loops compiled for AVX2 against the portable ones.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "../../lib/src/estimation/particle_motion_kernel.hpp"
#include "acda/model/angles.hpp"
#include "acda/model/mobility.hpp"
#include "acda/uq/batch_math.hpp"

namespace acda::estimation {
namespace {

struct Cloud {
  std::vector<double> x, y, heading, speed, curvature, cos_heading, sin_heading;
  detail::CloudRows rows() {
    return {x.data(),         y.data(),           heading.data(),    speed.data(),
            curvature.data(), cos_heading.data(), sin_heading.data()};
  }
};

Cloud test_cloud() {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Cloud cloud;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> special{model::kPi, -model::kPi, model::kPi - 1e-9, 2.9 * model::kPi, 40.0, nan};
  for (int i = 0; i < 203; ++i) {  // not a multiple of 4: a tail
    const double heading = i < static_cast<int>(special.size()) ? special[static_cast<std::size_t>(i)]
                                                                : model::kPi * (2.0 * unit(rng) - 1.0);
    cloud.x.push_back(100.0 * unit(rng));
    cloud.y.push_back(-50.0 * unit(rng));
    cloud.heading.push_back(heading);
    cloud.speed.push_back(10.0 + 5.0 * unit(rng));
    // Turns of up to 0.6 rad a step carry headings near +-pi across it; 2.9 pi turned by 0.4-0.6 rad ends
    // beyond a turn; particle 7 turns by 3-4.5 rad, within one.
    cloud.curvature.push_back(i == 3 ? 0.04 : (i == 7 ? 0.3 : 0.04 * (2.0 * unit(rng) - 1.0)));
    cloud.cos_heading.push_back(std::cos(heading));
    cloud.sin_heading.push_back(std::sin(heading));
  }
  return cloud;
}

void expect_same_bits(double actual, double expected, std::size_t i) {
  if (std::isnan(expected))
    EXPECT_TRUE(std::isnan(actual)) << i;
  else
    EXPECT_EQ(actual, expected) << i;
}

TEST(ParticleMotion, EqualsStepSmoothTurnParticleByParticle) {
  Cloud cloud = test_cloud();
  const Cloud before = cloud;
  const std::ptrdiff_t beyond =
      detail::euler_motion(cloud.rows(), 1.0, static_cast<std::ptrdiff_t>(cloud.x.size()));
  model::wrap_angles(cloud.heading.data(),
                     static_cast<std::ptrdiff_t>(cloud.heading.size()));  // as the filter
  EXPECT_EQ(beyond, 3);                                                   // 2.9 pi turned, 40 rad, NaN
  for (std::size_t i = 0; i < cloud.x.size(); ++i) {
    const model::UavState expected = model::step_smooth_turn(
        model::UavState(before.x[i], before.y[i], before.heading[i]), before.cos_heading[i],
        before.sin_heading[i], {before.speed[i], before.curvature[i]}, 1.0,
        model::MotionIntegrator::kPaperEuler);
    expect_same_bits(cloud.x[i], expected[0], i);
    expect_same_bits(cloud.y[i], expected[1], i);
    expect_same_bits(cloud.heading[i], expected[2], i);
  }
}

TEST(ParticleMotion, TheAvx2LoopsGiveThePortableLoopsBits) {
  if (!uq::batch_math_supported(uq::BatchMathKernel::kAvx2))
    GTEST_SKIP() << "no AVX2 on this CPU";
  Cloud portable = test_cloud(), wide = test_cloud();
  const auto count = static_cast<std::ptrdiff_t>(portable.x.size());
  EXPECT_EQ(detail::euler_motion_avx2(wide.rows(), 0.7, count),
            detail::euler_motion(portable.rows(), 0.7, count));
  for (std::size_t i = 0; i < portable.x.size(); ++i) {
    expect_same_bits(wide.x[i], portable.x[i], i);
    expect_same_bits(wide.y[i], portable.y[i], i);
    expect_same_bits(wide.heading[i], portable.heading[i], i);
  }
}

}  // namespace
}  // namespace acda::estimation
