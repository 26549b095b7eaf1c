// The assignment of a UAV's antennas to neighbours: the nearest neighbours served, each by one antenna;
// an antenna keeps its neighbour while it is served; the greedy match by angle; unknown positions.
#include "acda/sim/link_assignment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include <boost/random/uniform_real_distribution.hpp>

#include "acda/random.hpp"

namespace acda::sim {
namespace {

TEST(LinkAssignment, TheNearestNeighboursAreServedOnceEach) {
  boost::random::uniform_real_distribution<double> coordinate(-300.0, 300.0);
  for (int trial = 0; trial < 200; ++trial) {
    Rng rng = make_stream(static_cast<std::uint64_t>(trial), 9);
    const int uav_count = 2 + trial % 7, antenna_count = 1 + trial % 4, own = trial % uav_count;
    std::vector<Eigen::Vector3d> positions;
    for (int u = 0; u < uav_count; ++u) {
      const double x = coordinate(rng);
      const double y = coordinate(rng);
      const double z = coordinate(rng);
      positions.emplace_back(x, y, z);
    }
    std::vector<model::Pointing> axes(static_cast<std::size_t>(antenna_count));
    for (model::Pointing& axis : axes)
      axis = {coordinate(rng) / 100.0, coordinate(rng) / 600.0};
    std::vector<int> assignment(axes.size(), trial % 3 - 1);  // -1, 0 or 1 left from a "last step"
    assign_antennas(own, positions, axes, assignment);

    // The expected served set: the neighbours by distance, written out here.
    std::vector<int> by_distance;
    for (int u = 0; u < uav_count; ++u)
      if (u != own)
        by_distance.push_back(u);
    std::sort(by_distance.begin(), by_distance.end(), [&](int a, int b) {
      return (positions[a] - positions[own]).norm() < (positions[b] - positions[own]).norm();
    });
    by_distance.resize(std::min<std::size_t>(by_distance.size(), axes.size()));
    std::vector<int> served;
    for (int target : assignment)
      if (target != kNoNeighbour)
        served.push_back(target);
    std::sort(served.begin(), served.end());
    std::sort(by_distance.begin(), by_distance.end());
    EXPECT_EQ(served, by_distance) << "trial " << trial;  // each once: the sorted lists are equal
  }
}

TEST(LinkAssignment, AnAntennaKeepsItsNeighbourWhileItIsServed) {
  const std::vector<Eigen::Vector3d> positions = {
      {0, 0, 0}, {100, 0, 0}, {0, 100, 0}, {-100, 0, 0}, {0, -500, 0}};
  // Antenna 0 points at UAV 3 (azimuth pi) but served UAV 1 last step: it keeps UAV 1.
  const std::vector<model::Pointing> axes = {{M_PI, 0.0}, {0.0, 0.0}, {M_PI / 2, 0.0}};
  std::vector<int> assignment = {1, kNoNeighbour, kNoNeighbour};
  assign_antennas(0, positions, axes, assignment);
  EXPECT_EQ(assignment[0], 1);
  // The free antennas take the rest greedily by angle: antenna 2 (pi/2) takes UAV 2 (pi/2) first; antenna 1
  // (azimuth 0) is left with UAV 3 (pi). UAV 4 is the farthest: not served.
  EXPECT_EQ(assignment[2], 2);
  EXPECT_EQ(assignment[1], 3);
}

TEST(LinkAssignment, UnknownPositionsAreNotServed) {
  std::vector<Eigen::Vector3d> positions = {{0, 0, 0}, {NAN, 0, 0}, {50, 0, 0}};
  const std::vector<model::Pointing> axes = {{0.0, 0.0}, {1.0, 0.0}};
  std::vector<int> assignment = {1, 1};
  assign_antennas(0, positions, axes, assignment);
  EXPECT_EQ(assignment, (std::vector<int>{2, kNoNeighbour}));
  positions[0].z() = INFINITY;  // its own position unknown: nothing is served
  assign_antennas(0, positions, axes, assignment);
  EXPECT_EQ(assignment, (std::vector<int>{kNoNeighbour, kNoNeighbour}));
}

}  // namespace
}  // namespace acda::sim
