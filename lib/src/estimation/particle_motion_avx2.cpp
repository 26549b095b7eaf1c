// The particle filter's motion compiled for AVX2 (-mavx2, no -mfma: lib/CMakeLists.txt), where the build has
// the AVX2 loops (ACDA_AVX2_LOOPS); otherwise this is the portable loop again. particle_filter.cpp calls it
// only where the CPU has AVX2.
#include "particle_motion_kernel.hpp"

namespace acda::estimation::detail {

std::ptrdiff_t euler_motion_avx2(const CloudRows& cloud, double step_s, std::ptrdiff_t count) {
  return euler_motion(cloud, step_s, count);
}

}  // namespace acda::estimation::detail
