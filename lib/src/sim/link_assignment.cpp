#include "acda/sim/link_assignment.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace acda::sim {

void assign_antennas(int own, std::span<const Eigen::Vector3d> positions,
                     std::span<const model::Pointing> axes, std::span<int> assignment) {
  const int uav_count = static_cast<int>(positions.size());
  const int antenna_count = static_cast<int>(axes.size());
  const Eigen::Vector3d& here = positions[static_cast<std::size_t>(own)];
  if (!here.allFinite()) {
    std::fill(assignment.begin(), assignment.end(), kNoNeighbour);
    return;
  }
  // The nearest neighbours with a finite position (the sort is stable: ties keep the lower index).
  std::vector<int> neighbours;
  neighbours.reserve(static_cast<std::size_t>(uav_count));
  for (int j = 0; j < uav_count; ++j)
    if (j != own && positions[static_cast<std::size_t>(j)].allFinite())
      neighbours.push_back(j);
  const auto distance = [&](int j) { return (positions[static_cast<std::size_t>(j)] - here).squaredNorm(); };
  const auto served_count = static_cast<std::size_t>(std::min<int>(antenna_count, neighbours.size()));
  std::stable_sort(neighbours.begin(), neighbours.end(),
                   [&](int a, int b) { return distance(a) < distance(b); });
  neighbours.resize(served_count);

  // Antennas keep the neighbours they served that are served again.
  std::vector<char> neighbour_taken(served_count, 0);
  for (int a = 0; a < antenna_count; ++a) {
    int& target = assignment[static_cast<std::size_t>(a)];
    const auto kept = std::find(neighbours.begin(), neighbours.end(), target);
    if (kept == neighbours.end() || neighbour_taken[static_cast<std::size_t>(kept - neighbours.begin())]) {
      target = kNoNeighbour;
      continue;
    }
    neighbour_taken[static_cast<std::size_t>(kept - neighbours.begin())] = 1;
  }
  // The rest: the free antenna and neighbour closest in angle first (the largest cosine).
  std::vector<model::Pointing> directions(served_count);
  for (std::size_t n = 0; n < served_count; ++n)
    directions[n] = model::direction_to(here, positions[static_cast<std::size_t>(neighbours[n])]);
  while (true) {
    double best_cosine = -std::numeric_limits<double>::infinity();
    int best_antenna = kNoNeighbour;
    std::size_t best_neighbour = 0;
    for (int a = 0; a < antenna_count; ++a) {
      if (assignment[static_cast<std::size_t>(a)] != kNoNeighbour)
        continue;
      for (std::size_t n = 0; n < served_count; ++n) {
        if (neighbour_taken[n])
          continue;
        const double cosine = model::cos_angle_between(axes[static_cast<std::size_t>(a)], directions[n]);
        if (cosine > best_cosine) {
          best_cosine = cosine;
          best_antenna = a;
          best_neighbour = n;
        }
      }
    }
    if (best_antenna == kNoNeighbour)
      return;
    assignment[static_cast<std::size_t>(best_antenna)] = neighbours[best_neighbour];
    neighbour_taken[best_neighbour] = 1;
  }
}

}  // namespace acda::sim
