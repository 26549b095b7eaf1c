#pragma once
// The batch RSSI's arithmetic (private to lib/src/model), written once and compiled twice: in batch_link.cpp
// for any x86-64 (or other) CPU, and in batch_link_avx2.cpp with -mavx2, whose loops the compiler then runs 4
// doubles wide. Both do the same IEEE operations in the same order (no FMA: -mfma is not given), so the two
// give the same bits when their cos and log are the same. The code here has internal linkage and calls
// nothing but its arguments: no inline function compiled for AVX2 can be picked by the linker for code that
// runs anywhere. It includes nothing of acda (batch_link_constants.hpp makes its constants).
#include <cstddef>

namespace acda::model::detail {

/// One antenna's pattern as the gain of eq. (11) needs it.
struct GainConstants {
  int element_count;    // n
  double ka_da;         // 2 pi d_a / lambda
  double pi_over_n;     // pi / n, the Hansen-Woodyard phase
  double scale;         // (G_max - G_min) sin(pi / (2 n))
  double gain_min_dbi;  // G_min
};

/// What batch_rssi_dbm shares over the cloud.
struct RssiConstants {
  double local_x, local_y;        // the local UAV's position (m)
  double cos_local, sin_local;    // of the local antenna's turn: shift - heading
  double cos_remote, sin_remote;  // of the remote antenna's turn
  double min_squared;             // the clamp's squared distance (m^2)
  double at_one_metre;            // P_t + 20 log10(lambda / 4 pi) (dBm)
  double per_log;                 // 10 / ln 10
  GainConstants local_gain, remote_gain;
};

/// Positions at a time: its working arrays (4 of them) stay in the L1 cache.
constexpr std::ptrdiff_t kRssiBlock = 256;

/// The RSSI of the AVX2 translation unit (batch_link_avx2.cpp): rssi_blocks with SLEEF's AVX2 cos and log
/// of 1.0 ULP (those of uq::batch_cos and batch_log with BatchMathKernel::kAvx2). Returns the number of
/// coincident positions. Call only where the CPU has AVX2 and FMA (SLEEF's kernels need both).
std::ptrdiff_t rssi_avx2(const RssiConstants& c, const double* x, const double* y, double* out,
                         std::ptrdiff_t count);

namespace {

constexpr double kSmallestNormal = 0x1p-1022;  // DBL_MIN: the floor under the square root

/// U_{n-1}(two_cos / 2) for `Chunk` values at a time: n - 2 steps of U_{k+1} = 2 c U_k - U_{k-1} from
/// U_0 = 1, U_1 = 2 c, side by side.
template <int Chunk>
inline void chebyshev_u(int n, const double* two_cos, double* out) {
  double previous[Chunk], current[Chunk];
  for (int l = 0; l < Chunk; ++l) {
    previous[l] = 1.0;
    current[l] = n == 1 ? 1.0 : two_cos[l];
  }
  for (int k = 1; k + 1 < n; ++k)
    for (int l = 0; l < Chunk; ++l) {
      const double next = two_cos[l] * current[l] - previous[l];
      previous[l] = current[l];
      current[l] = next;
    }
  for (int l = 0; l < Chunk; ++l)
    out[l] = current[l];
}

/// gains[i] = the gain (dBi) at the offsets whose cosines are gains[i] (in place), eq. (11): the array
/// factor's ratio sin(n x) / sin(x), x = psi / 2, as U_{n-1}(cos x), with no singularity where sin(x) = 0.
/// `work` holds `count` doubles.
template <class Cos>
inline void gains_dbi(const GainConstants& g, double* gains, double* work, std::ptrdiff_t count, Cos cos) {
  for (std::ptrdiff_t i = 0; i < count; ++i)
    work[i] = 0.5 * (g.ka_da * (gains[i] - 1.0) - g.pi_over_n);  // psi / 2
  cos(work, work, count);
  for (std::ptrdiff_t i = 0; i < count; ++i)
    work[i] *= 2.0;
  constexpr std::ptrdiff_t kChunk = 8;
  std::ptrdiff_t i = 0;
  for (; i + kChunk <= count; i += kChunk)
    chebyshev_u<kChunk>(g.element_count, work + i, gains + i);
  for (; i < count; ++i)
    chebyshev_u<1>(g.element_count, work + i, gains + i);
  for (std::ptrdiff_t j = 0; j < count; ++j)
    gains[j] = g.scale * gains[j] + g.gain_min_dbi;
}

/// out[i] = the RSSI (dBm) of eq. (10) at (x[i], y[i]), block by block, with `cos` and `log` mapping an array
/// of doubles (in place allowed). Coincident positions (distance 0) get a finite placeholder, to be replaced
/// by the caller; returns their number.
template <class Cos, class Log>
inline std::ptrdiff_t rssi_blocks(const RssiConstants& c, const double* x, const double* y, double* out,
                                  std::ptrdiff_t count, Cos cos, Log log) {
  double local[kRssiBlock], remote[kRssiBlock], distance[kRssiBlock], work[kRssiBlock];
  std::ptrdiff_t coincident = 0;
  for (std::ptrdiff_t start = 0; start < count; start += kRssiBlock) {
    const std::ptrdiff_t size = count - start < kRssiBlock ? count - start : kRssiBlock;
    const double* bx = x + start;
    const double* by = y + start;
    // Branch-free, one square root and one division per position: cos(bearing + turn) from the direction
    // (dx, dy) / r (eqs. 12-13; the remote's offset is its bearing + pi), and the squared distance clamped
    // at the minimum's square, whose log is 2 ln d. Written as std::max's comparisons, NaN kept.
    for (std::ptrdiff_t i = 0; i < size; ++i) {
      const double dx = bx[i] - c.local_x, dy = by[i] - c.local_y;
      const double squared = dx * dx + dy * dy;
      coincident += squared > 0.0 ? 0 : 1;
      const double floored = squared < kSmallestNormal ? kSmallestNormal : squared;
      const double inverse = 1.0 / __builtin_sqrt(floored);
      const double cb = dx * inverse, sb = dy * inverse;
      local[i] = cb * c.cos_local - sb * c.sin_local;
      remote[i] = -(cb * c.cos_remote - sb * c.sin_remote);
      distance[i] = squared < c.min_squared ? c.min_squared : squared;
    }
    gains_dbi(c.local_gain, local, work, size, cos);
    gains_dbi(c.remote_gain, remote, work, size, cos);
    // 20 log10(lambda / (4 pi d)) = 20 log10(lambda / 4 pi) - (10 / ln 10) ln d^2.
    log(distance, distance, size);
    double* bout = out + start;
    for (std::ptrdiff_t i = 0; i < size; ++i)
      bout[i] = c.at_one_metre - c.per_log * distance[i] + local[i] + remote[i];
  }
  return coincident;
}

}  // namespace
}  // namespace acda::model::detail
