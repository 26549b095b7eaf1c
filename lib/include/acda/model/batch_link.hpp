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

#include "acda/model/link.hpp"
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

}  // namespace acda::model
