#include "acda/sim/network_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "acda/error.hpp"

namespace acda::sim {

bool links_connect(int uav_count, const std::vector<char>& up) {
  // A search from UAV 0 over the links up.
  std::vector<char> reached(static_cast<std::size_t>(uav_count), 0);
  std::vector<int> frontier{0};
  reached[0] = 1;
  int reached_count = 1;
  while (!frontier.empty()) {
    const int i = frontier.back();
    frontier.pop_back();
    for (int j = 0; j < uav_count; ++j)
      if (j != i && !reached[static_cast<std::size_t>(j)] &&
          up[static_cast<std::size_t>(pair_index(uav_count, i, j))]) {
        reached[static_cast<std::size_t>(j)] = 1;
        ++reached_count;
        frontier.push_back(j);
      }
  }
  return reached_count == uav_count;
}

NetworkMetrics network_metrics(const NetworkRealization& realization, double threshold_dbm) {
  if (realization.steps < 2)
    throw InvalidArgument("network realization", std::to_string(realization.steps) + " steps",
                          "must have at least two steps to be scored");
  const int n = realization.uav_count;
  const auto pairs = static_cast<std::size_t>(n * (n - 1) / 2);
  NetworkMetrics metrics;
  metrics.pair_mean_rssi_dbm.assign(pairs, 0.0);
  std::vector<char> up(pairs);
  long all_up_steps = 0;
  long connected_steps = 0;
  long served = 0;
  double served_rssi_sum = 0.0;
  for (int k = 1; k < realization.steps; ++k) {
    const std::size_t first = static_cast<std::size_t>(k) * pairs;
    for (std::size_t p = 0; p < pairs; ++p) {
      const double rssi = realization.rssi_true_dbm[first + p];
      metrics.pair_mean_rssi_dbm[p] += rssi;
      up[p] = rssi >= threshold_dbm ? 1 : 0;
      if (realization.served[first + p]) {
        ++served;
        served_rssi_sum += rssi;
      }
    }
    all_up_steps += std::all_of(up.begin(), up.end(), [](char u) { return u != 0; }) ? 1 : 0;
    connected_steps += links_connect(n, up) ? 1 : 0;
  }
  const double scored = realization.steps - 1;
  for (double& mean : metrics.pair_mean_rssi_dbm)
    mean /= scored;
  metrics.mean_rssi_dbm =
      std::accumulate(metrics.pair_mean_rssi_dbm.begin(), metrics.pair_mean_rssi_dbm.end(), 0.0) /
      static_cast<double>(pairs);
  metrics.worst_pair_mean_rssi_dbm =
      *std::min_element(metrics.pair_mean_rssi_dbm.begin(), metrics.pair_mean_rssi_dbm.end());
  metrics.all_links_up_fraction = all_up_steps / scored;
  metrics.connected_fraction = connected_steps / scored;
  metrics.served_fraction = served / (scored * static_cast<double>(pairs));
  metrics.served_mean_rssi_dbm = served > 0 ? served_rssi_sum / static_cast<double>(served) : NAN;
  return metrics;
}

}  // namespace acda::sim
