#pragma once
// Vectorised cos and sin over contiguous arrays of doubles, for batch mappings (expectation.hpp) and any
// other caller that evaluates many angles at once. With SLEEF (the build option ACDA_WITH_SLEEF, on by
// default) the kernel is chosen once at run time from what the CPU supports: SLEEF's AVX-512F, AVX2+FMA or
// SSE2 functions of 1.0 ULP maximum error (u10), any argument. Without SLEEF, or off x86-64, it is the
// scalar glibc loop. glibc's own cos and sin are within 1 ULP, so a batch result and a per-point std::cos
// differ by at most 2 ULP of the result.
#include <cstddef>

namespace acda::uq {

/// The implementations of the batch cos and sin.
enum class BatchMathKernel {
  kScalar,  ///< std::cos / std::sin, one value at a time
  kSse2,    ///< SLEEF, 2 doubles per call
  kAvx2,    ///< SLEEF, 4 doubles per call (AVX2 + FMA)
  kAvx512   ///< SLEEF, 8 doubles per call (AVX-512F)
};

/// "scalar", "sleef-sse2", "sleef-avx2", "sleef-avx512f".
const char* to_string(BatchMathKernel kernel);
/// The kernel in use: the widest one this build and this CPU support.
BatchMathKernel batch_math_kernel();
/// Whether `kernel` is built in and runs on this CPU.
bool batch_math_supported(BatchMathKernel kernel);

/// out[i] = cos(angles[i]) for i < count; `out` may be `angles` (in place), otherwise they must not overlap.
void batch_cos(const double* angles, double* out, std::ptrdiff_t count);
/// out[i] = sin(angles[i]), as batch_cos.
void batch_sin(const double* angles, double* out, std::ptrdiff_t count);
/// sin_out[i] = sin(angles[i]), cos_out[i] = cos(angles[i]); either output may be `angles`.
void batch_sincos(const double* angles, double* sin_out, double* cos_out, std::ptrdiff_t count);

/// The same with a given kernel (tests and benchmarks compare them); it must be supported.
void batch_cos(BatchMathKernel kernel, const double* angles, double* out, std::ptrdiff_t count);
/// batch_sin with a given kernel.
void batch_sin(BatchMathKernel kernel, const double* angles, double* out, std::ptrdiff_t count);
/// batch_sincos with a given kernel.
void batch_sincos(BatchMathKernel kernel, const double* angles, double* sin_out, double* cos_out,
                  std::ptrdiff_t count);

}  // namespace acda::uq
