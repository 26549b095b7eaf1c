// The batch RSSI compiled for AVX2 (-mavx2, no -mfma: lib/CMakeLists.txt), its cos and log SLEEF's AVX2
// kernels, 4 doubles a call, a block's tail through a padded buffer as uq's AVX2 kernels do. Called only
// where the CPU has AVX2 and FMA (batch_link.cpp).
#if defined(ACDA_AVX2_LOOPS) && defined(__AVX2__)
#include <sleef.h>

#include "batch_link_kernel.hpp"

namespace acda::model::detail {
namespace {

template <class Function>
inline void map4(const double* in, double* out, std::ptrdiff_t count, Function f) {
  std::ptrdiff_t i = 0;
  for (; i + 4 <= count; i += 4)
    _mm256_storeu_pd(out + i, f(_mm256_loadu_pd(in + i)));
  if (i < count) {
    double buffer[4] = {0.0, 0.0, 0.0, 0.0};
    for (std::ptrdiff_t k = 0; k < count - i; ++k)
      buffer[k] = in[i + k];
    _mm256_storeu_pd(buffer, f(_mm256_loadu_pd(buffer)));
    for (std::ptrdiff_t k = 0; k < count - i; ++k)
      out[i + k] = buffer[k];
  }
}

}  // namespace

std::ptrdiff_t rssi_avx2(const RssiConstants& c, const double* x, const double* y, double* out,
                         std::ptrdiff_t count) {
  const auto cos = [](const double* in, double* result, std::ptrdiff_t n) {
    map4(in, result, n, [](__m256d v) { return Sleef_cosd4_u10avx2(v); });
  };
  const auto log = [](const double* in, double* result, std::ptrdiff_t n) {
    map4(in, result, n, [](__m256d v) { return Sleef_logd4_u10avx2(v); });
  };
  return rssi_blocks(c, x, y, out, count, cos, log);
}

}  // namespace acda::model::detail
#endif
