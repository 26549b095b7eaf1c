#pragma once
// Which neighbour each of a UAV's antennas serves in a swarm (network_scenario.hpp), chosen afresh at every
// step from where the UAV expects everyone to be, so that the assignment follows the geometry.
#include <span>

#include <Eigen/Core>

#include "acda/model/pan_tilt.hpp"
#include "acda/sim/network_predictor.hpp"

namespace acda::sim {

/// Assigns the antennas of UAV `own` (axes `axes`, K of them) to neighbours, from `positions` (every UAV's
/// expected position, m; `own`'s own among them): the min(K, N - 1) nearest neighbours whose positions are
/// finite are served (ties: the lower index). An antenna keeps the neighbour it served (`assignment` on
/// entry: the last step's, kNoNeighbour or any index) when that neighbour is served again; the others are
/// matched greedily, the pair of antenna and neighbour with the smallest angle between the axis and the
/// direction to the neighbour first (ties: the lower antenna, then the lower neighbour). On return every
/// served neighbour has exactly one antenna and every other antenna kNoNeighbour; all antennas
/// kNoNeighbour when `own`'s position is not finite. Preconditions: assignment.size() == axes.size(),
/// 0 <= own < positions.size().
void assign_antennas(int own, std::span<const Eigen::Vector3d> positions,
                     std::span<const model::Pointing> axes, std::span<int> assignment);

}  // namespace acda::sim
