#pragma once
// The SIMD kernels of batch_math.cpp (private to lib/src/uq). Each lives in its own translation unit,
// compiled for its instruction set (lib/CMakeLists.txt), and includes nothing but SLEEF and the intrinsics,
// so that no inline function compiled for AVX can be picked by the linker for code that runs anywhere.
#include <cstddef>

namespace acda::uq::detail {

void cos_avx2(const double* angles, double* out, std::ptrdiff_t count);
void sin_avx2(const double* angles, double* out, std::ptrdiff_t count);
void sincos_avx2(const double* angles, double* sin_out, double* cos_out, std::ptrdiff_t count);
void log_avx2(const double* values, double* out, std::ptrdiff_t count);
void exp_avx2(const double* values, double* out, std::ptrdiff_t count);

void cos_avx512(const double* angles, double* out, std::ptrdiff_t count);
void sin_avx512(const double* angles, double* out, std::ptrdiff_t count);
void sincos_avx512(const double* angles, double* sin_out, double* cos_out, std::ptrdiff_t count);
void log_avx512(const double* values, double* out, std::ptrdiff_t count);
void exp_avx512(const double* values, double* out, std::ptrdiff_t count);

}  // namespace acda::uq::detail
