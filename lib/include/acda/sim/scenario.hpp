#pragma once
// Every parameter of one study, with its documented default (the tables of papers/liu2020/README.md). The
// default-constructed Scenario is the paper's study of Section V: T = 45 s, delta = 1 s, two UAVs 40 m apart.
#include <array>
#include <memory>
#include <string>

#include "acda/model/antenna.hpp"
#include "acda/model/gps.hpp"
#include "acda/model/link.hpp"
#include "acda/model/maneuver_process.hpp"
#include "acda/model/mobility.hpp"

namespace acda::sim {

/// The number of UAVs of a scenario.
inline constexpr int kUavCount = 2;

/// One UAV: how it flies, where it starts, its antenna and its GPS.
struct UavConfig {
  model::MobilityModel mobility;  ///< its maneuver pdfs and switch rate
  /// How its maneuvers unfold in the simulated flight, from `mobility`'s pdfs; not null.
  std::shared_ptr<const model::ManeuverProcess> maneuver_process =
      std::make_shared<const model::SmoothTurnProcess>();
  model::UavState initial_state = model::UavState::Zero();  ///< x (m), y (m), heading (rad).
  model::AntennaInEnvironment antenna;                      ///< its antenna's pattern and true theta_env
  double antenna_initial_heading_rad = 0.0;                 ///< the antenna's heading at step 0 (rad)
  double antenna_max_rate_radps = 1.5707963267948966;       ///< gear-motor limit |omega'| (pi/2 rad/s).
  model::GpsModel gps;                                      ///< its GPS noise and denied windows

  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix) const;
};

/// Every parameter of one study; default-constructed, the paper's study of Section V.
struct Scenario {
  double duration_s = 45.0;                                ///< T of Tables I-II.
  double step_s = 1.0;                                     ///< delta, the sampling period.
  std::array<UavConfig, kUavCount> uavs = default_uavs();  ///< UAV 1 (the local one), UAV 2 (the remote one)
  model::LinkBudget link;                                  ///< the radio
  double rssi_noise_std_db = 2.0;                          ///< RSSI measurement noise (typical Wi-Fi jitter).

  /// Number of sampled steps: round(duration / step); step k is at time k * step_s, k = 0..count-1.
  int step_count() const;
  /// Throws acda::InvalidArgument naming the offending field (e.g. "uav2.mobility.speed_min_mps") when a
  /// value is out of range or the values contradict each other (speed_min > speed_max, lambda delta > 1).
  void validate() const;

  /// UAV 1 at the origin heading +x, UAV 2 40 m ahead on the x axis; antennas pointing at each other;
  /// theta_env 0.3 rad for UAV 1's antenna and -0.2 rad for UAV 2's.
  static std::array<UavConfig, kUavCount> default_uavs();
};

/// round(duration_s / step_s), the sampled steps of a study; throws acda::InvalidArgument naming
/// "duration_s" when that is more than an int counts.
int steps_in(double duration_s, double step_s);

/// The dotted names of the two UAVs in configs and messages: "uav1", "uav2".
std::string uav_key(int uav_index);

}  // namespace acda::sim
