#include "acda/model/batch_link.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "acda/error.hpp"
#include "acda/model/angles.hpp"
#include "acda/uq/batch_math.hpp"
#include "batch_link_constants.hpp"

namespace acda::model {

static_assert(detail::kSmallestNormal == std::numeric_limits<double>::min());

namespace detail {

namespace {

GainConstants gain_constants(const AntennaPattern& pattern) {
  const int n = pattern.element_count;
  return {n, 2.0 * kPi * pattern.element_spacing_wavelengths, kPi / n,
          (pattern.gain_max_dbi - pattern.gain_min_dbi) * std::sin(kPi / (2.0 * n)), pattern.gain_min_dbi};
}

}  // namespace

RssiConstants rssi_constants(const LinkBudget& link, const LinkEnd& local,
                             const AntennaInEnvironment& remote_antenna, double remote_antenna_heading_rad) {
  // offset_local = bearing + (shift - heading); offset_remote = bearing + pi + (shift - heading) (eqs.
  // 12-13).
  const double local_turn = local.antenna->environment_shift_rad - local.antenna_heading_rad;
  const double remote_turn = remote_antenna.environment_shift_rad - remote_antenna_heading_rad;
  return {local.position_m.x(),
          local.position_m.y(),
          std::cos(local_turn),
          std::sin(local_turn),
          std::cos(remote_turn),
          std::sin(remote_turn),
          link.min_distance_m * link.min_distance_m,
          link.tx_power_dbm + 20.0 * std::log10(link.wavelength_m() / (4.0 * kPi)),
          10.0 / std::log(10.0),
          gain_constants(local.antenna->pattern),
          gain_constants(remote_antenna.pattern)};
}

}  // namespace detail

namespace {

/// batch_rssi_dbm with `kernel`'s batch functions `cos` and `log` (its AVX2 loops for kAvx2, where built).
template <class Cos, class Log>
void evaluate(uq::BatchMathKernel kernel, const LinkBudget& link, const LinkEnd& local,
              const AntennaInEnvironment& remote_antenna, double remote_antenna_heading_rad, const double* x,
              const double* y, double* out, std::ptrdiff_t count, Cos cos, Log log) {
  if (count <= 0)
    return;
  const detail::RssiConstants constants =
      detail::rssi_constants(link, local, remote_antenna, remote_antenna_heading_rad);
  std::ptrdiff_t coincident = 0;
#ifdef ACDA_AVX2_LOOPS
  if (kernel == uq::BatchMathKernel::kAvx2)
    coincident = detail::rssi_avx2(constants, x, y, out, count);
  else
#endif
    coincident = detail::rssi_blocks(constants, x, y, out, count, cos, log);
  if (coincident == 0)
    return;
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    const double dx = x[i] - constants.local_x, dy = y[i] - constants.local_y;
    if (!(dx * dx + dy * dy > 0.0))
      out[i] =
          rssi_dbm(link, local, {Eigen::Vector2d(x[i], y[i]), remote_antenna_heading_rad, &remote_antenna});
  }
}

}  // namespace

void batch_rssi_dbm(const LinkBudget& link, const LinkEnd& local, const AntennaInEnvironment& remote_antenna,
                    double remote_antenna_heading_rad, const double* x, const double* y, double* out,
                    std::ptrdiff_t count) {
  // The kernel in use: its batch functions without a support check per block.
  evaluate(
      uq::batch_math_kernel(), link, local, remote_antenna, remote_antenna_heading_rad, x, y, out, count,
      [](const double* in, double* result, std::ptrdiff_t n) { uq::batch_cos(in, result, n); },
      [](const double* in, double* result, std::ptrdiff_t n) { uq::batch_log(in, result, n); });
}

void batch_rssi_dbm(uq::BatchMathKernel kernel, const LinkBudget& link, const LinkEnd& local,
                    const AntennaInEnvironment& remote_antenna, double remote_antenna_heading_rad,
                    const double* x, const double* y, double* out, std::ptrdiff_t count) {
  if (!uq::batch_math_supported(kernel))
    throw InvalidArgument("batch_rssi_dbm.kernel", uq::to_string(kernel),
                          "is not built in or not supported by this CPU");
  evaluate(
      kernel, link, local, remote_antenna, remote_antenna_heading_rad, x, y, out, count,
      [kernel](const double* in, double* result, std::ptrdiff_t n) { uq::batch_cos(kernel, in, result, n); },
      [kernel](const double* in, double* result, std::ptrdiff_t n) { uq::batch_log(kernel, in, result, n); });
}

void batch_rssi_dbm_3d(const LinkBudget& link, const LinkEnd3d& own, const AntennaPattern& other_pattern,
                       const std::optional<Pointing>& other_axis, const double* x, const double* y,
                       double altitude_m, double* out, std::ptrdiff_t count) {
  if (own.antenna == nullptr)
    throw InvalidArgument("batch_rssi_dbm_3d.own.antenna", "null", "must name the own antenna");
  const auto cos = [](const double* in, double* result, std::ptrdiff_t n) { uq::batch_cos(in, result, n); };
  const detail::GainConstants own_gain = detail::gain_constants(own.antenna->pattern);
  const detail::GainConstants other_gain = detail::gain_constants(other_pattern);
  // The own antenna: cos of the angle between its axis (a, e) and the line of sight (alpha, eps) turned by
  // its shifts (da, de), cos e cos(eps + de) cos(a - da - alpha) + sin e sin(eps + de), with alpha's and
  // eps's cosines and sines from (dx, dy, dz); where the line of sight has none (straight above, or
  // coincident) as direction_to's atan2(0, 0) = 0 has it.
  const double turned = own.axis.azimuth_rad - own.antenna->azimuth_shift_rad;
  const double c1 = std::cos(turned), s1 = std::sin(turned);
  const double ce = std::cos(own.axis.elevation_rad), se = std::sin(own.axis.elevation_rad);
  const double cd = std::cos(own.antenna->elevation_shift_rad),
               sd = std::sin(own.antenna->elevation_shift_rad);
  // The other antenna along its axis: the cosine with the line of sight back, -(axis . d) / |d|.
  const bool aimed =
      other_axis && std::isfinite(other_axis->azimuth_rad) && std::isfinite(other_axis->elevation_rad);
  const double ax = aimed ? std::cos(other_axis->elevation_rad) * std::cos(other_axis->azimuth_rad) : 0.0;
  const double ay = aimed ? std::cos(other_axis->elevation_rad) * std::sin(other_axis->azimuth_rad) : 0.0;
  const double az = aimed ? std::sin(other_axis->elevation_rad) : 0.0;
  const double dz = altitude_m - own.position_m.z();
  const double at_one_metre = link.tx_power_dbm + 20.0 * std::log10(link.wavelength_m() / (4.0 * kPi));
  const double per_log = 10.0 / std::log(10.0);
  const double min_squared = link.min_distance_m * link.min_distance_m;
  double own_cos[detail::kRssiBlock], other_cos[detail::kRssiBlock], squared[detail::kRssiBlock],
      work[detail::kRssiBlock];
  for (std::ptrdiff_t start = 0; start < count; start += detail::kRssiBlock) {
    const std::ptrdiff_t size = std::min(count - start, detail::kRssiBlock);
    for (std::ptrdiff_t i = 0; i < size; ++i) {
      const double dx = x[start + i] - own.position_m.x(), dy = y[start + i] - own.position_m.y();
      const double horizontal = std::sqrt(dx * dx + dy * dy);
      const double distance_squared = horizontal * horizontal + dz * dz;
      const double distance = std::sqrt(distance_squared);
      const double cos_azimuth = horizontal > 0.0 ? dx / horizontal : 1.0;
      const double sin_azimuth = horizontal > 0.0 ? dy / horizontal : 0.0;
      const double cos_elevation = distance > 0.0 ? horizontal / distance : 1.0;
      const double sin_elevation = distance > 0.0 ? dz / distance : 0.0;
      own_cos[i] =
          std::clamp(ce * (cos_elevation * cd - sin_elevation * sd) * (c1 * cos_azimuth + s1 * sin_azimuth) +
                         se * (sin_elevation * cd + cos_elevation * sd),
                     -1.0, 1.0);
      // A coincident pair's line of sight back is (0, 0): the cosine with the axis's horizontal part.
      other_cos[i] = std::clamp(distance > 0.0 ? -(ax * dx + ay * dy + az * dz) / distance : ax, -1.0, 1.0);
      squared[i] = std::max(distance_squared, min_squared);
    }
    detail::gains_dbi(own_gain, own_cos, work, size, cos);
    if (aimed)
      detail::gains_dbi(other_gain, other_cos, work, size, cos);
    // 20 log10(lambda / (4 pi d)) = 20 log10(lambda / 4 pi) - (10 / ln 10) ln d^2.
    uq::batch_log(squared, squared, size);
    for (std::ptrdiff_t i = 0; i < size; ++i)
      out[start + i] = at_one_metre - per_log * squared[i] + own_cos[i] +
                       (aimed ? other_cos[i] : other_pattern.gain_max_dbi);
  }
}

}  // namespace acda::model
