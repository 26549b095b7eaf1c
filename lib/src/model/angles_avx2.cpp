// wrap_angles' loops compiled for AVX2 (-mavx2, no -mfma: lib/CMakeLists.txt), where the build has the AVX2
// loops (ACDA_AVX2_LOOPS); otherwise the portable loop again. angles.cpp calls it only where the CPU has
// AVX2.
#include "angles_kernel.hpp"

namespace acda::model::detail {

bool wrap_within_a_turn_avx2(double* angles_rad, std::ptrdiff_t count) {
  return wrap_within_a_turn(angles_rad, count);
}

}  // namespace acda::model::detail
