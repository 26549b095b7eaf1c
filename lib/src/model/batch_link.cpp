#include "acda/model/batch_link.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "acda/model/angles.hpp"
#include "acda/uq/batch_math.hpp"

namespace acda::model {
namespace {

/// out[i] = U_{n-1}(c_i), c_i = two_cos[i] / 2, for `Chunk` indices at a time: the chunk's recurrences run
/// side by side in registers, n - 2 steps of U_{k+1} = 2 c U_k - U_{k-1} from U_0 = 1, U_1 = 2 c.
template <int Chunk>
void chebyshev_u(int n, const double* two_cos, double* out) {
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

/// gains[i] = the pattern's gain (dBi) at the offsets whose cosines are gains[i] (in place), eq. (11). The
/// array factor's ratio sin(n x) / sin(x), x = psi / 2, is the Chebyshev polynomial U_{n-1}(cos x): one
/// cosine and n - 2 steps of a recurrence, with no singularity where sin(x) = 0.
void batch_gain_dbi(const AntennaPattern& pattern, double* gains, std::size_t count,
                    BatchLinkScratch& scratch) {
  const int n = pattern.element_count;
  const double ka_da = 2.0 * kPi * pattern.element_spacing_wavelengths;
  double* two_cos = scratch.two_cos_half_phase.data();
  for (std::size_t i = 0; i < count; ++i)
    two_cos[i] = 0.5 * (ka_da * (gains[i] - 1.0) - kPi / n);  // psi / 2, the Hansen-Woodyard phase
  uq::batch_cos(two_cos, two_cos, static_cast<std::ptrdiff_t>(count));
  for (std::size_t i = 0; i < count; ++i)
    two_cos[i] *= 2.0;
  constexpr std::size_t kChunk = 8;
  std::size_t i = 0;
  for (; i + kChunk <= count; i += kChunk)
    chebyshev_u<kChunk>(n, two_cos + i, gains + i);
  for (; i < count; ++i)
    chebyshev_u<1>(n, two_cos + i, gains + i);
  const double scale = (pattern.gain_max_dbi - pattern.gain_min_dbi) * std::sin(kPi / (2.0 * n));
  for (std::size_t j = 0; j < count; ++j)
    gains[j] = scale * gains[j] + pattern.gain_min_dbi;
}

}  // namespace

void batch_rssi_dbm(const LinkBudget& link, const LinkEnd& local, const AntennaInEnvironment& remote_antenna,
                    double remote_antenna_heading_rad, const double* x, const double* y, double* out,
                    std::ptrdiff_t count, BatchLinkScratch& scratch) {
  if (count <= 0)
    return;
  const auto size = static_cast<std::size_t>(count);
  for (std::vector<double>* array :
       {&scratch.local_cos, &scratch.remote_cos, &scratch.distance, &scratch.two_cos_half_phase})
    array->resize(size);
  scratch.coincident.resize(size);
  std::vector<char>& coincident = scratch.coincident;
  // offset_local = bearing + (shift - heading); offset_remote = bearing + pi + (shift - heading) (eqs.
  // 12-13).
  const double local_turn = local.antenna->environment_shift_rad - local.antenna_heading_rad;
  const double remote_turn = remote_antenna.environment_shift_rad - remote_antenna_heading_rad;
  const double cos_local = std::cos(local_turn), sin_local = std::sin(local_turn);
  const double cos_remote = std::cos(remote_turn), sin_remote = std::sin(remote_turn);
  // Branch-free, one square root and one division per position: the direction (dx, dy) / r, and the squared
  // distance clamped at the minimum's square, whose log is 2 ln d. Coincident positions (r = 0) get a
  // finite direction of 0 here and their value from rssi_dbm below.
  const double min_squared = link.min_distance_m * link.min_distance_m;
  for (std::size_t i = 0; i < size; ++i) {
    const double dx = x[i] - local.position_m.x(), dy = y[i] - local.position_m.y();
    const double squared = dx * dx + dy * dy;
    coincident[i] = squared > 0.0 ? 0 : 1;
    const double inverse = 1.0 / std::sqrt(std::max(squared, std::numeric_limits<double>::min()));
    const double cb = dx * inverse, sb = dy * inverse;
    scratch.local_cos[i] = cb * cos_local - sb * sin_local;
    scratch.remote_cos[i] = -(cb * cos_remote - sb * sin_remote);
    scratch.distance[i] = std::max(squared, min_squared);
  }
  batch_gain_dbi(local.antenna->pattern, scratch.local_cos.data(), size, scratch);
  batch_gain_dbi(remote_antenna.pattern, scratch.remote_cos.data(), size, scratch);
  // 20 log10(lambda / (4 pi d)) = 20 log10(lambda / 4 pi) - (10 / ln 10) ln d^2, the log over the whole
  // array.
  uq::batch_log(scratch.distance.data(), scratch.distance.data(), count);
  const double at_one_metre = link.tx_power_dbm + 20.0 * std::log10(link.wavelength_m() / (4.0 * kPi));
  const double per_log = 10.0 / std::log(10.0);
  for (std::size_t i = 0; i < size; ++i)
    out[i] = at_one_metre - per_log * scratch.distance[i] + scratch.local_cos[i] + scratch.remote_cos[i];
  for (std::size_t i = 0; i < size; ++i)
    if (coincident[i] != 0)
      out[i] =
          rssi_dbm(link, local, {Eigen::Vector2d(x[i], y[i]), remote_antenna_heading_rad, &remote_antenna});
}

}  // namespace acda::model
