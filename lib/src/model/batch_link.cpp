#include "acda/model/batch_link.hpp"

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

}  // namespace acda::model
