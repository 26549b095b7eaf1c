#pragma once
// Test data: one realisation of the paper's two-UAV study made with acda::model directly (the simulator sits
// above estimation): smooth-turn flights from the default starts (UAV 1 at the origin, UAV 2 40 m ahead, both
// heading +x), GPS of 1 m per axis, RSSI at UAV 1 with 2 dB noise, both antennas on their true optimal
// heading. Streams as the simulator's (acda/sim/simulator.hpp RandomStream), so a seed gives the same flight.
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "acda/estimation/measurement_models.hpp"
#include "acda/estimation/remote_estimator.hpp"
#include "acda/model/gps.hpp"
#include "acda/model/mobility.hpp"

namespace acda::estimation::testing {

struct TwoUavData {
  std::vector<model::UavState> local_truth, remote_truth;
  std::vector<model::Maneuver> local_maneuvers, remote_maneuvers;  ///< in force from step k to k+1
  std::vector<std::optional<Eigen::Vector2d>> local_gps, remote_gps;
  std::vector<double> rssi_at_local_dbm;
  std::vector<double> local_antenna_heading_rad, remote_antenna_heading_rad;
  int steps() const { return static_cast<int>(local_truth.size()); }
};

/// The RSSI model of the defaults (papers/liu2020/README.md): theta_env 0.3 rad at UAV 1, -0.2 rad at UAV 2,
/// 2 dB noise.
RssiModel default_rssi_model();
model::MobilityModel default_mobility();

TwoUavData make_two_uav_data(std::uint64_t seed, int steps = 45, const model::GpsModel& gps = {});

/// Observations of the remote UAV at steps 1..K-1, the RSSI geometry from the local estimates `local_track`.
std::vector<RemoteObservation> remote_observations(const TwoUavData& data,
                                                   const std::vector<model::UavState>& local_track);

}  // namespace acda::estimation::testing
