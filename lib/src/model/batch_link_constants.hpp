#pragma once
// The constants of the batch RSSI's arithmetic (batch_link_kernel.hpp) from batch_rssi_dbm's arguments
// (private to lib/src/model; the tests of tests/model build the portable loops with them).
#include "acda/model/link.hpp"
#include "batch_link_kernel.hpp"

namespace acda::model::detail {

/// The local position, both antennas' turns (shift - heading) as cos and sin, the link budget's constants
/// and both patterns' gain constants.
RssiConstants rssi_constants(const LinkBudget& link, const LinkEnd& local,
                             const AntennaInEnvironment& remote_antenna, double remote_antenna_heading_rad);

}  // namespace acda::model::detail
