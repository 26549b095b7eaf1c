#pragma once
// wrap_angles' loops (private to lib/src/model), written once and compiled twice: in angles.cpp for any CPU,
// and in angles_avx2.cpp with -mavx2 (no -mfma), 4 doubles wide, to the same bits. Internal linkage and
// nothing called, as batch_link_kernel.hpp.
#include <cstddef>

namespace acda::model::detail {

/// within_a_turn compiled for AVX2 where the build has the AVX2 loops (angles_avx2.cpp; the portable loop
/// otherwise). Call only where the CPU has AVX2.
bool wrap_within_a_turn_avx2(double* angles_rad, std::ptrdiff_t count);

namespace {

constexpr double kPiForWraps = 3.14159265358979323846;  // model::kPi (this file includes nothing of acda)

/// If every angle is within a turn of (-pi, pi] (|a| < 3 pi), wraps each in place by a single -+ 2 pi, exact
/// (Sterbenz), and returns true; otherwise (one beyond, or NaN) changes nothing and returns false.
inline bool wrap_within_a_turn(double* angles_rad, std::ptrdiff_t count) {
  constexpr double pi = kPiForWraps, two_pi = 2.0 * kPiForWraps, three_pi = 3.0 * kPiForWraps;
  bool beyond_a_turn = false;
  for (std::ptrdiff_t i = 0; i < count; ++i)
    beyond_a_turn |= !(angles_rad[i] < three_pi && angles_rad[i] > -three_pi);
  if (beyond_a_turn)
    return false;
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    const double a = angles_rad[i];
    angles_rad[i] = a > pi ? a - two_pi : (a <= -pi ? a + two_pi : a);
  }
  return true;
}

}  // namespace
}  // namespace acda::model::detail
