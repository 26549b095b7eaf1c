#include "acda/model/batch_link.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "acda/model/angles.hpp"
#include "acda/uq/batch_math.hpp"

namespace acda::model {
namespace {

/// gains[i] = the pattern's gain (dBi) at the offsets whose cosines are gains[i] (in place), eq. (11); the
/// indices where sin(psi / 2) is too small for the ratio are marked in `singular`.
void batch_gain_dbi(const AntennaPattern& pattern, double* gains, std::size_t count,
                    BatchLinkScratch& scratch) {
  std::vector<char>& singular = scratch.singular;
  const double n = pattern.element_count;
  const double ka_da = 2.0 * kPi * pattern.element_spacing_wavelengths;
  double* half = scratch.half_phase.data();
  double* full = scratch.full_phase.data();
  for (std::size_t i = 0; i < count; ++i) {
    half[i] = 0.5 * (ka_da * (gains[i] - 1.0) - kPi / n);  // psi / 2, the Hansen-Woodyard phase
    full[i] = n * half[i];
  }
  const auto length = static_cast<std::ptrdiff_t>(count);
  uq::batch_sin(half, half, length);
  uq::batch_sin(full, full, length);
  const double scale = (pattern.gain_max_dbi - pattern.gain_min_dbi) * std::sin(kPi / (2.0 * n));
  for (std::size_t i = 0; i < count; ++i) {
    singular[i] |= std::abs(half[i]) > 1e-12 ? 0 : 1;
    gains[i] = scale * (full[i] / half[i]) + pattern.gain_min_dbi;
  }
}

}  // namespace

void batch_rssi_dbm(const LinkBudget& link, const LinkEnd& local, const AntennaInEnvironment& remote_antenna,
                    double remote_antenna_heading_rad, const double* x, const double* y, double* out,
                    std::ptrdiff_t count, BatchLinkScratch& scratch) {
  if (count <= 0)
    return;
  const auto size = static_cast<std::size_t>(count);
  for (std::vector<double>* array :
       {&scratch.local_cos, &scratch.remote_cos, &scratch.distance, &scratch.half_phase, &scratch.full_phase})
    array->resize(size);
  scratch.singular.resize(size);
  std::vector<char>& singular = scratch.singular;
  // offset_local = bearing + (shift - heading); offset_remote = bearing + pi + (shift - heading) (eqs.
  // 12-13).
  const double local_turn = local.antenna->environment_shift_rad - local.antenna_heading_rad;
  const double remote_turn = remote_antenna.environment_shift_rad - remote_antenna_heading_rad;
  const double cos_local = std::cos(local_turn), sin_local = std::sin(local_turn);
  const double cos_remote = std::cos(remote_turn), sin_remote = std::sin(remote_turn);
  for (std::size_t i = 0; i < size; ++i) {
    const double dx = x[i] - local.position_m.x(), dy = y[i] - local.position_m.y();
    const double r = std::sqrt(dx * dx + dy * dy);
    singular[i] = r > 0.0 ? 0 : 1;  // atan2(0, 0) = 0 at both ends: rssi_dbm decides
    const double cb = r > 0.0 ? dx / r : 1.0, sb = r > 0.0 ? dy / r : 0.0;
    scratch.local_cos[i] = cb * cos_local - sb * sin_local;
    scratch.remote_cos[i] = -(cb * cos_remote - sb * sin_remote);
    scratch.distance[i] = std::max(r, link.min_distance_m);
  }
  batch_gain_dbi(local.antenna->pattern, scratch.local_cos.data(), size, scratch);
  batch_gain_dbi(remote_antenna.pattern, scratch.remote_cos.data(), size, scratch);
  // 20 log10(lambda / (4 pi d)) = 20 log10(lambda / 4 pi) - (20 / ln 10) ln d, the log over the whole array.
  Eigen::Map<Eigen::ArrayXd> distance(scratch.distance.data(), count);
  distance = distance.log();
  const double at_one_metre = link.tx_power_dbm + 20.0 * std::log10(link.wavelength_m() / (4.0 * kPi));
  const double per_log = 20.0 / std::log(10.0);
  for (std::size_t i = 0; i < size; ++i)
    out[i] = at_one_metre - per_log * scratch.distance[i] + scratch.local_cos[i] + scratch.remote_cos[i];
  for (std::size_t i = 0; i < size; ++i)
    if (singular[i] != 0)
      out[i] =
          rssi_dbm(link, local, {Eigen::Vector2d(x[i], y[i]), remote_antenna_heading_rad, &remote_antenna});
}

}  // namespace acda::model
