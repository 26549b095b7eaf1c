#pragma once
// The particle filter's motion over the cloud (private to lib/src/estimation), written once and compiled
// twice: in particle_filter.cpp for any CPU, and in particle_motion_avx2.cpp with -mavx2 (no -mfma), whose
// loops the compiler then runs 4 doubles wide with the same IEEE operations in the same order: the same
// bits. Internal linkage, and nothing called but the arguments, so that no function compiled for AVX2 can
// be picked by the linker for code that runs anywhere.
#include <cstddef>

namespace acda::estimation::detail {

/// The cloud's rows, each `count` long.
struct CloudRows {
  double* x;
  double* y;
  double* heading;
  const double* speed;
  const double* curvature;
  const double* cos_heading;  // of the headings before the step
  const double* sin_heading;
};

/// euler_motion compiled for AVX2 where the build has the AVX2 loops (particle_motion_avx2.cpp; the portable
/// loop otherwise). Call only where the CPU has AVX2.
std::ptrdiff_t euler_motion_avx2(const CloudRows& cloud, double step_s, std::ptrdiff_t count);

namespace {

constexpr double kPiForMotion = 3.14159265358979323846;  // model::kPi (this file includes nothing of acda)

/// eq. (4) as printed over the cloud, as model::step_smooth_turn(state, cos, sin, maneuver, step_s) gives it
/// per particle: the position along the heading at the start of the step, the heading turned by v kappa
/// delta and wrapped to (-pi, pi]. A heading within a turn of the range is wrapped by -+ 2 pi, which is
/// exact (Sterbenz) and so wrap_angle's own result; one beyond it (or NaN) is left as it is, for the caller
/// to wrap. Returns their number.
inline std::ptrdiff_t euler_motion(const CloudRows& cloud, double step_s, std::ptrdiff_t count) {
  constexpr double pi = kPiForMotion, two_pi = 2.0 * kPiForMotion, three_pi = 3.0 * kPiForMotion;
  std::ptrdiff_t beyond = 0;
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    const double distance = cloud.speed[i] * step_s;
    const double turn = cloud.speed[i] * cloud.curvature[i] * step_s;
    cloud.x[i] = cloud.x[i] + distance * cloud.cos_heading[i];
    cloud.y[i] = cloud.y[i] + distance * cloud.sin_heading[i];
    const double heading = cloud.heading[i] + turn;
    const bool within = heading < three_pi && heading > -three_pi;
    beyond += within ? 0 : 1;
    const double wrapped = heading > pi ? heading - two_pi : (heading <= -pi ? heading + two_pi : heading);
    cloud.heading[i] = within ? wrapped : heading;
  }
  return beyond;
}

}  // namespace
}  // namespace acda::estimation::detail
