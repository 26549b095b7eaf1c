// SLEEF's AVX-512F kernels (u10: 1.0 ULP), 8 doubles at a time, the tail by masked loads and stores.
// Compiled with -mavx512f (lib/CMakeLists.txt); called only when the CPU has AVX-512F (batch_math.cpp).
#if defined(ACDA_HAVE_SLEEF) && defined(__AVX512F__)
#include <sleef.h>

#include "batch_math_kernels.hpp"

namespace acda::uq::detail {

namespace {

inline __mmask8 tail_mask(std::ptrdiff_t remaining) {
  return static_cast<__mmask8>((1u << remaining) - 1u);
}

// The tail is stored whole into a buffer and copied out by scalar moves: a load that follows a masked store
// is not forwarded from it (the caller's reads of a short result would wait for the store to retire).
inline void store_tail(__m512d value, double* out, std::ptrdiff_t remaining) {
  double buffer[8];
  _mm512_storeu_pd(buffer, value);
  for (std::ptrdiff_t k = 0; k < remaining; ++k)
    out[k] = buffer[k];
}

template <class Function>
inline void map(const double* angles, double* out, std::ptrdiff_t count, Function f) {
  std::ptrdiff_t i = 0;
  for (; i + 8 <= count; i += 8)
    _mm512_storeu_pd(out + i, f(_mm512_loadu_pd(angles + i)));
  if (i < count)
    store_tail(f(_mm512_maskz_loadu_pd(tail_mask(count - i), angles + i)), out + i, count - i);
}

}  // namespace

void cos_avx512(const double* angles, double* out, std::ptrdiff_t count) {
  map(angles, out, count, [](__m512d x) { return Sleef_cosd8_u10avx512f(x); });
}

void sin_avx512(const double* angles, double* out, std::ptrdiff_t count) {
  map(angles, out, count, [](__m512d x) { return Sleef_sind8_u10avx512f(x); });
}

void log_avx512(const double* values, double* out, std::ptrdiff_t count) {
  map(values, out, count, [](__m512d x) { return Sleef_logd8_u10avx512f(x); });
}

void exp_avx512(const double* values, double* out, std::ptrdiff_t count) {
  map(values, out, count, [](__m512d x) { return Sleef_expd8_u10avx512f(x); });
}

void sincos_avx512(const double* angles, double* sin_out, double* cos_out, std::ptrdiff_t count) {
  std::ptrdiff_t i = 0;
  for (; i + 8 <= count; i += 8) {
    const Sleef___m512d_2 r = Sleef_sincosd8_u10avx512f(_mm512_loadu_pd(angles + i));
    _mm512_storeu_pd(sin_out + i, r.x);
    _mm512_storeu_pd(cos_out + i, r.y);
  }
  if (i < count) {
    const Sleef___m512d_2 r =
        Sleef_sincosd8_u10avx512f(_mm512_maskz_loadu_pd(tail_mask(count - i), angles + i));
    store_tail(r.x, sin_out + i, count - i);
    store_tail(r.y, cos_out + i, count - i);
  }
}

}  // namespace acda::uq::detail
#endif
