#include "acda/uq/batch_math.hpp"

#include <cmath>

#include "acda/error.hpp"
#include "batch_math_kernels.hpp"

#if defined(ACDA_HAVE_SLEEF) && defined(__x86_64__)
#define ACDA_SLEEF_X86 1
#include <sleef.h>  // SSE2 is part of x86-64: its kernels need no special flags
#endif

namespace acda::uq {

namespace {

using Map = void (*)(const double*, double*, std::ptrdiff_t);
using MapTwo = void (*)(const double*, double*, double*, std::ptrdiff_t);

struct Kernels {
  Map cos;
  Map sin;
  MapTwo sincos;
  Map log;
  Map exp;
};

void cos_scalar(const double* angles, double* out, std::ptrdiff_t count) {
  for (std::ptrdiff_t i = 0; i < count; ++i)
    out[i] = std::cos(angles[i]);
}
void sin_scalar(const double* angles, double* out, std::ptrdiff_t count) {
  for (std::ptrdiff_t i = 0; i < count; ++i)
    out[i] = std::sin(angles[i]);
}
void log_scalar(const double* values, double* out, std::ptrdiff_t count) {
  for (std::ptrdiff_t i = 0; i < count; ++i)
    out[i] = std::log(values[i]);
}
void exp_scalar(const double* values, double* out, std::ptrdiff_t count) {
  for (std::ptrdiff_t i = 0; i < count; ++i)
    out[i] = std::exp(values[i]);
}
void sincos_scalar(const double* angles, double* sin_out, double* cos_out, std::ptrdiff_t count) {
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    const double a = angles[i];
    sin_out[i] = std::sin(a);
    cos_out[i] = std::cos(a);
  }
}

#ifdef ACDA_SLEEF_X86
template <class Function>
void map_sse2(const double* angles, double* out, std::ptrdiff_t count, Function f) {
  std::ptrdiff_t i = 0;
  for (; i + 2 <= count; i += 2)
    _mm_storeu_pd(out + i, f(_mm_loadu_pd(angles + i)));
  if (i < count)
    _mm_store_sd(out + i, f(_mm_load_sd(angles + i)));
}
void cos_sse2(const double* angles, double* out, std::ptrdiff_t count) {
  map_sse2(angles, out, count, [](__m128d x) { return Sleef_cosd2_u10sse2(x); });
}
void sin_sse2(const double* angles, double* out, std::ptrdiff_t count) {
  map_sse2(angles, out, count, [](__m128d x) { return Sleef_sind2_u10sse2(x); });
}
void log_sse2(const double* values, double* out, std::ptrdiff_t count) {
  map_sse2(values, out, count, [](__m128d x) { return Sleef_logd2_u10sse2(x); });
}
void exp_sse2(const double* values, double* out, std::ptrdiff_t count) {
  map_sse2(values, out, count, [](__m128d x) { return Sleef_expd2_u10sse2(x); });
}
void sincos_sse2(const double* angles, double* sin_out, double* cos_out, std::ptrdiff_t count) {
  std::ptrdiff_t i = 0;
  for (; i + 2 <= count; i += 2) {
    const Sleef___m128d_2 r = Sleef_sincosd2_u10sse2(_mm_loadu_pd(angles + i));
    _mm_storeu_pd(sin_out + i, r.x);
    _mm_storeu_pd(cos_out + i, r.y);
  }
  if (i < count) {
    const Sleef___m128d_2 r = Sleef_sincosd2_u10sse2(_mm_load_sd(angles + i));
    _mm_store_sd(sin_out + i, r.x);
    _mm_store_sd(cos_out + i, r.y);
  }
}
#endif

bool supported(BatchMathKernel kernel) {
  switch (kernel) {
    case BatchMathKernel::kScalar:
      return true;
#ifdef ACDA_SLEEF_X86
    case BatchMathKernel::kSse2:
      return true;
    case BatchMathKernel::kAvx2:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case BatchMathKernel::kAvx512:
      return __builtin_cpu_supports("avx512f");
#endif
    default:
      return false;
  }
}

Kernels kernels_of(BatchMathKernel kernel) {
  switch (kernel) {
#ifdef ACDA_SLEEF_X86
    case BatchMathKernel::kSse2:
      return {cos_sse2, sin_sse2, sincos_sse2, log_sse2, exp_sse2};
    case BatchMathKernel::kAvx2:
      return {detail::cos_avx2, detail::sin_avx2, detail::sincos_avx2, detail::log_avx2, detail::exp_avx2};
    case BatchMathKernel::kAvx512:
      return {detail::cos_avx512, detail::sin_avx512, detail::sincos_avx512, detail::log_avx512,
              detail::exp_avx512};
#endif
    default:
      return {cos_scalar, sin_scalar, sincos_scalar, log_scalar, exp_scalar};
  }
}

BatchMathKernel best_kernel() {
  for (BatchMathKernel kernel : {BatchMathKernel::kAvx512, BatchMathKernel::kAvx2, BatchMathKernel::kSse2})
    if (supported(kernel))
      return kernel;
  return BatchMathKernel::kScalar;
}

const Kernels& active() {
  static const Kernels kernels = kernels_of(best_kernel());
  return kernels;
}

Kernels checked(BatchMathKernel kernel) {
  if (!supported(kernel))
    throw InvalidArgument("batch_math.kernel", to_string(kernel),
                          "is not built in or not supported by this CPU");
  return kernels_of(kernel);
}

}  // namespace

const char* to_string(BatchMathKernel kernel) {
  switch (kernel) {
    case BatchMathKernel::kSse2:
      return "sleef-sse2";
    case BatchMathKernel::kAvx2:
      return "sleef-avx2";
    case BatchMathKernel::kAvx512:
      return "sleef-avx512f";
    default:
      return "scalar";
  }
}

BatchMathKernel batch_math_kernel() {
  static const BatchMathKernel kernel = best_kernel();
  return kernel;
}

bool batch_math_supported(BatchMathKernel kernel) {
  return supported(kernel);
}

void batch_cos(const double* angles, double* out, std::ptrdiff_t count) {
  active().cos(angles, out, count);
}
void batch_sin(const double* angles, double* out, std::ptrdiff_t count) {
  active().sin(angles, out, count);
}
void batch_sincos(const double* angles, double* sin_out, double* cos_out, std::ptrdiff_t count) {
  active().sincos(angles, sin_out, cos_out, count);
}

void batch_log(const double* values, double* out, std::ptrdiff_t count) {
  active().log(values, out, count);
}
void batch_exp(const double* values, double* out, std::ptrdiff_t count) {
  active().exp(values, out, count);
}

void batch_cos(BatchMathKernel kernel, const double* angles, double* out, std::ptrdiff_t count) {
  checked(kernel).cos(angles, out, count);
}
void batch_sin(BatchMathKernel kernel, const double* angles, double* out, std::ptrdiff_t count) {
  checked(kernel).sin(angles, out, count);
}
void batch_sincos(BatchMathKernel kernel, const double* angles, double* sin_out, double* cos_out,
                  std::ptrdiff_t count) {
  checked(kernel).sincos(angles, sin_out, cos_out, count);
}

void batch_log(BatchMathKernel kernel, const double* values, double* out, std::ptrdiff_t count) {
  checked(kernel).log(values, out, count);
}
void batch_exp(BatchMathKernel kernel, const double* values, double* out, std::ptrdiff_t count) {
  checked(kernel).exp(values, out, count);
}

}  // namespace acda::uq
