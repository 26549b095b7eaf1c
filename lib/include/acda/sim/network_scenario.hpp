#pragma once
// A swarm with a link per pair (beyond the paper, its Remark 3 and future work): N UAVs flying in 3-D, each
// with K pan-tilt antennas, every pair of UAVs a link. Every parameter of one network study, with its
// documented default: four UAVs with three antennas each (every link served), the paper's horizontal
// maneuver pdfs, climb rates N(0, 1 m/s) switching at 0.2 /s, T = 45 s at delta = 1 s.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "acda/model/gps_3d.hpp"
#include "acda/model/link.hpp"
#include "acda/model/mobility.hpp"
#include "acda/model/pan_tilt.hpp"
#include "acda/model/vertical_mobility.hpp"

namespace acda::sim {

/// The largest swarm a network study takes (4032 directed links).
inline constexpr int kMaxNetworkUavs = 64;
/// The most antennas a UAV of a network carries.
inline constexpr int kMaxAntennasPerUav = 8;

/// Every parameter of one network study (see the header's comment).
struct NetworkScenario {
  int uav_count = 4;         ///< N, in [2, kMaxNetworkUavs]
  int antennas_per_uav = 3;  ///< K, in [1, kMaxAntennasPerUav]; K >= N - 1 serves every link
  double duration_s = 45.0;  ///< T (s)
  double step_s = 1.0;       ///< delta (s)
  /// The start: the UAVs evenly on a horizontal circle, neighbours on it this far apart (m, > 0), all at
  /// initial_altitude_m and heading +x; UAV i at angle 2 pi i / N from +x.
  double formation_spacing_m = 40.0;
  double initial_altitude_m = 100.0;  ///< (m), within the vertical process's limits
  model::MobilityModel mobility;      ///< every UAV's horizontal maneuver pdfs and switch rate (eqs. 1-3)
  model::VerticalMobility vertical = default_vertical();  ///< every UAV's climb-rate process
  /// What a UAV's filters (the "tracking" and "learned" predictors') assume of every other UAV's
  /// horizontal maneuvers and of its climbs; nullopt: the true `mobility`, `vertical`. Table III's
  /// estimates in 3-D (climb_intention_study.hpp) close the loop of the paper's Fig. 3 here.
  std::optional<model::MobilityModel> believed_mobility;
  std::optional<model::VerticalMobility> believed_vertical;  ///< as believed_mobility
  /// Every antenna's pattern and motors; its shifts are not used: each antenna's are drawn (below).
  model::PanTiltAntenna antenna;
  /// Each antenna's environment shift is drawn once per realisation, uniform in [-max, max] (rad), in
  /// azimuth (in [0, pi]) and in elevation (in [0, pi/2)).
  double max_azimuth_shift_rad = 0.3;
  double max_elevation_shift_rad = 0.1;  ///< as max_azimuth_shift_rad
  /// Every antenna's shift fixed instead (azimuth, elevation; rad), UAV-major: antenna a of UAV u at
  /// u K + a, N K of them, each within the bounds above; empty: drawn. The draws are made either way, so
  /// nothing else of a realisation changes.
  std::vector<model::Pointing> fixed_shifts;
  model::GpsModel3d gps;           ///< every UAV's GPS; a fix reaches every other UAV over the links
  model::LinkBudget link;          ///< the radio of every link
  double rssi_noise_std_db = 2.0;  ///< the RSSI's noise at each receiver (dB), as the 2-D study's
  /// A link is up while its noise-free RSSI is at least this (dBm; our choice, a rate a Wi-Fi link keeps).
  double link_threshold_dbm = -65.0;

  /// believed_mobility, or the true mobility.
  const model::MobilityModel& assumed_mobility() const {
    return believed_mobility ? *believed_mobility : mobility;
  }
  /// believed_vertical, or the true vertical process.
  const model::VerticalMobility& assumed_vertical() const {
    return believed_vertical ? *believed_vertical : vertical;
  }
  /// The climb rates N(0, 1 m/s) switching at 0.2 /s between 20 and 400 m.
  static model::VerticalMobility default_vertical();
  /// round(duration_s / step_s); step k is at k step_s.
  int step_count() const;
  /// The directed links N (N - 1).
  int directed_link_count() const { return uav_count * (uav_count - 1); }
  /// The UAV pairs N (N - 1) / 2.
  int pair_count() const { return uav_count * (uav_count - 1) / 2; }
  /// Throws acda::InvalidArgument naming the field ("network.uav_count", "network.vertical.altitude_max_m")
  /// when a value is out of range or the values contradict each other.
  void validate(const std::string& prefix = "network.") const;
};

/// The index of the pair (i, j), i != j, in [0, N (N - 1) / 2): pairs ordered (0,1), (0,2), ..., (1,2), ...
int pair_index(int uav_count, int i, int j);

/// Stream ids of a network realisation's draws, for make_stream(seed, id): each UAV's own.
enum class NetworkStream : std::uint64_t {
  kManeuvers = 0,      ///< its horizontal maneuver schedule
  kClimbs = 1,         ///< its climb-rate schedule
  kGps = 2,            ///< its GPS noise
  kAntennaShifts = 3,  ///< its antennas' environment shifts
  kRssi = 4,           ///< the noise of the RSSI its receivers measure
};
/// The stream id of `purpose` for UAV `uav` (from 0): distinct from every RandomStream of simulator.hpp.
std::uint64_t network_stream(int uav, NetworkStream purpose);

}  // namespace acda::sim
