// SLEEF's AVX2+FMA kernels (u10: 1.0 ULP), 4 doubles at a time, the tail through a padded buffer.
// Compiled with -mavx2 -mfma (lib/CMakeLists.txt); called only when the CPU has both (batch_math.cpp).
#if defined(ACDA_HAVE_SLEEF) && defined(__AVX2__) && defined(__FMA__)
#include <sleef.h>

#include "batch_math_kernels.hpp"

namespace acda::uq::detail {

namespace {

inline __m256d load_tail(const double* in, std::ptrdiff_t remaining) {
  double buffer[4] = {0.0, 0.0, 0.0, 0.0};
  for (std::ptrdiff_t k = 0; k < remaining; ++k)
    buffer[k] = in[k];
  return _mm256_loadu_pd(buffer);
}

inline void store_tail(__m256d value, double* out, std::ptrdiff_t remaining) {
  double buffer[4];
  _mm256_storeu_pd(buffer, value);
  for (std::ptrdiff_t k = 0; k < remaining; ++k)
    out[k] = buffer[k];
}

template <class Function>
inline void map(const double* angles, double* out, std::ptrdiff_t count, Function f) {
  std::ptrdiff_t i = 0;
  for (; i + 4 <= count; i += 4)
    _mm256_storeu_pd(out + i, f(_mm256_loadu_pd(angles + i)));
  if (i < count)
    store_tail(f(load_tail(angles + i, count - i)), out + i, count - i);
}

}  // namespace

void cos_avx2(const double* angles, double* out, std::ptrdiff_t count) {
  map(angles, out, count, [](__m256d x) { return Sleef_cosd4_u10avx2(x); });
}

void sin_avx2(const double* angles, double* out, std::ptrdiff_t count) {
  map(angles, out, count, [](__m256d x) { return Sleef_sind4_u10avx2(x); });
}

void log_avx2(const double* values, double* out, std::ptrdiff_t count) {
  map(values, out, count, [](__m256d x) { return Sleef_logd4_u10avx2(x); });
}

void exp_avx2(const double* values, double* out, std::ptrdiff_t count) {
  map(values, out, count, [](__m256d x) { return Sleef_expd4_u10avx2(x); });
}

void sincos_avx2(const double* angles, double* sin_out, double* cos_out, std::ptrdiff_t count) {
  std::ptrdiff_t i = 0;
  for (; i + 4 <= count; i += 4) {
    const Sleef___m256d_2 r = Sleef_sincosd4_u10avx2(_mm256_loadu_pd(angles + i));
    _mm256_storeu_pd(sin_out + i, r.x);
    _mm256_storeu_pd(cos_out + i, r.y);
  }
  if (i < count) {
    const Sleef___m256d_2 r = Sleef_sincosd4_u10avx2(load_tail(angles + i, count - i));
    store_tail(r.x, sin_out + i, count - i);
    store_tail(r.y, cos_out + i, count - i);
  }
}

}  // namespace acda::uq::detail
#endif
