#pragma once
// The RSSI of eq. (10) for many positions of the remote UAV at once (a particle cloud), with the local end,
// the remote antenna's heading and both antennas shared: rssi_dbm of link.hpp evaluated over arrays. The
// bearing is not formed: cos(bearing + c) comes from the direction vector (dx cos c - dy sin c) / r, and the
// array factor's two sines come from the batch sin of uq/batch_math.hpp (SLEEF where the CPU has it), so a
// value differs from rssi_dbm's by rounding only (tests/model compare the two). Coincident positions and the
// array factor's removable singularity (sin(psi/2) = 0) are evaluated by rssi_dbm itself.
#include <cstddef>
#include <vector>

#include "acda/model/link.hpp"

namespace acda::model {

/// The working arrays of batch_rssi_dbm, kept by the caller: once they have grown, a call allocates nothing.
struct BatchLinkScratch {
  std::vector<double> local_cos;   ///< cos of the local antenna's offset, then its gain
  std::vector<double> remote_cos;  ///< the same for the remote antenna
  std::vector<double> distance;    ///< the separation, clamped at the link's minimum distance
  std::vector<double> half_phase;  ///< psi / 2, then sin(psi / 2)
  std::vector<double> full_phase;  ///< n psi / 2, then sin(n psi / 2)
  std::vector<char> singular;      ///< 1 where rssi_dbm itself gives the value
};

/// out[i] = rssi_dbm(link, local, {(x[i], y[i]), remote_antenna_heading_rad, &remote_antenna}) for
/// i < count. `out` must not overlap `x` or `y`; local.antenna must not be null.
void batch_rssi_dbm(const LinkBudget& link, const LinkEnd& local, const AntennaInEnvironment& remote_antenna,
                    double remote_antenna_heading_rad, const double* x, const double* y, double* out,
                    std::ptrdiff_t count, BatchLinkScratch& scratch);

}  // namespace acda::model
