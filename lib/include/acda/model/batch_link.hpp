#pragma once
// The RSSI of eq. (10) for many positions of the remote UAV at once (a particle cloud), with the local end,
// the remote antenna's heading and both antennas shared: rssi_dbm of link.hpp evaluated over arrays. The
// bearing is not formed: cos(bearing + c) comes from the direction vector (dx cos c - dy sin c) / r, and the
// array factor's ratio sin(n psi / 2) / sin(psi / 2) from the Chebyshev polynomial U_{n-1}(cos(psi / 2)),
// the cosine from the batch cos of uq/batch_math.hpp (SLEEF where the CPU has it): a value differs from
// rssi_dbm's by rounding only, which the recurrence grows as n^2 (tests/model compare the two), and the
// ratio's removable singularity (sin(psi / 2) = 0) needs no special case. Coincident positions are
// evaluated by rssi_dbm itself. Block by block on the stack: a call allocates nothing. Where uq's batch
// functions run SLEEF's AVX2 kernels, the loops run 4 doubles wide, to the same bits.
#include <cstddef>
#include <optional>

#include "acda/model/link.hpp"
#include "acda/model/pan_tilt.hpp"
#include "acda/uq/batch_math.hpp"

namespace acda::model {

/// out[i] = rssi_dbm(link, local, {(x[i], y[i]), remote_antenna_heading_rad, &remote_antenna}) for
/// i < count. `out` must not overlap `x` or `y`; local.antenna must not be null.
void batch_rssi_dbm(const LinkBudget& link, const LinkEnd& local, const AntennaInEnvironment& remote_antenna,
                    double remote_antenna_heading_rad, const double* x, const double* y, double* out,
                    std::ptrdiff_t count);
/// The same with the batch functions of a given kernel (tests and benchmarks compare them); throws
/// acda::InvalidArgument when it is not supported.
void batch_rssi_dbm(uq::BatchMathKernel kernel, const LinkBudget& link, const LinkEnd& local,
                    const AntennaInEnvironment& remote_antenna, double remote_antenna_heading_rad,
                    const double* x, const double* y, double* out, std::ptrdiff_t count);

/// The same in 3-D (pan_tilt.hpp's rssi_dbm): out[i] = the RSSI (dBm) between `own` and a UAV at (x[i],
/// y[i], altitude_m) whose antenna, of `other_pattern` and no shift, has its axis along `other_axis` (empty:
/// on its best gain, pointed back), for i < count. The cosines off both axes come from the direction vector
/// (no atan2), the gains as above. `out` must not overlap `x` or `y`; own.antenna must not be null (throws
/// acda::InvalidArgument).
void batch_rssi_dbm_3d(const LinkBudget& link, const LinkEnd3d& own, const AntennaPattern& other_pattern,
                       const std::optional<Pointing>& other_axis, const double* x, const double* y,
                       double altitude_m, double* out, std::ptrdiff_t count);

}  // namespace acda::model
