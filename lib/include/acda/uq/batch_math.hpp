#pragma once
// Vectorised cos, sin, log and exp over contiguous arrays of doubles, for batch mappings (expectation.hpp)
// and any other caller that evaluates many values at once (a particle cloud). With SLEEF (the build option
// ACDA_WITH_SLEEF, on by default) the kernel is chosen once at run time from what the CPU supports:
// SLEEF's AVX-512F, AVX2+FMA or SSE2 functions of 1.0 ULP maximum error (u10), any argument, with the
// C library's special values (log of 0 is -inf, of a negative NaN; exp underflows to 0 and overflows to
// inf). Without SLEEF, or off x86-64, it is the scalar glibc loop. glibc's own functions are within 1 ULP,
// so a batch result and a per-point std:: call differ by at most 2 ULP of the result.
#include <cstddef>

namespace acda::uq {

/// The implementations of the batch functions.
enum class BatchMathKernel {
  kScalar,  ///< the C library (std::cos, std::sin, std::log, std::exp), one value at a time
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

/// out[i] = log(values[i]) (natural), as batch_cos.
void batch_log(const double* values, double* out, std::ptrdiff_t count);
/// out[i] = exp(values[i]), as batch_cos.
void batch_exp(const double* values, double* out, std::ptrdiff_t count);

/// The same with a given kernel (tests and benchmarks compare them); it must be supported.
void batch_cos(BatchMathKernel kernel, const double* angles, double* out, std::ptrdiff_t count);
/// batch_sin with a given kernel.
void batch_sin(BatchMathKernel kernel, const double* angles, double* out, std::ptrdiff_t count);
/// batch_sincos with a given kernel.
void batch_sincos(BatchMathKernel kernel, const double* angles, double* sin_out, double* cos_out,
                  std::ptrdiff_t count);
/// batch_log with a given kernel.
void batch_log(BatchMathKernel kernel, const double* values, double* out, std::ptrdiff_t count);
/// batch_exp with a given kernel.
void batch_exp(BatchMathKernel kernel, const double* values, double* out, std::ptrdiff_t count);

}  // namespace acda::uq
