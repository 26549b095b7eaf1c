#pragma once
// What a network researcher reads of one swarm realisation (network_simulator.hpp), scored over the steps
// 1..K-1 (step 0 is the formation's start, the same under every predictor): the links' mean RSSI, the worst
// link, and how often the links are up (noise-free RSSI at least the scenario's threshold): all of them, and
// enough of them to connect the swarm.
#include <vector>

#include "acda/sim/network_simulator.hpp"

namespace acda::sim {

/// The metrics of one realisation (see the header's comment).
struct NetworkMetrics {
  std::vector<double> pair_mean_rssi_dbm;  ///< each pair's mean RSSI (dBm), index pair_index
  double mean_rssi_dbm = 0.0;              ///< the mean of pair_mean_rssi_dbm (dBm)
  double worst_pair_mean_rssi_dbm = 0.0;   ///< its smallest (dBm): the worst link
  double all_links_up_fraction = 0.0;      ///< the fraction of steps on which every link is up
  double connected_fraction = 0.0;         ///< the fraction of steps on which the links up connect all UAVs
  double served_fraction = 0.0;            ///< the fraction of (pair, step) served at both ends
  /// The mean RSSI over the (pair, step) served at both ends (dBm): what pointing achieves where it points;
  /// NaN when none is served.
  double served_mean_rssi_dbm = 0.0;
};

/// The metrics of `realization` (at least two steps) with links up at `threshold_dbm`. Throws
/// acda::InvalidArgument when it has fewer than two steps.
NetworkMetrics network_metrics(const NetworkRealization& realization, double threshold_dbm);

/// Whether the links up (`up[pair_index]` != 0) connect all `uav_count` UAVs.
bool links_connect(int uav_count, const std::vector<char>& up);

}  // namespace acda::sim
