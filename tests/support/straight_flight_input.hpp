#pragma once
// The controllers' tests' clean input: two UAVs flying +x at 12 m/s, UAV 2 40 m ahead and 5 m aside, both
// GPS fixes, one RSSI value, the antenna at 0.1 rad; and the truth of that flight, for the oracle.
#include "acda/control/antenna_controller.hpp"

namespace acda::testing_support {

inline control::ControllerInput straight_flight_input(int k, double rssi_dbm) {
  control::ControllerInput in;
  in.step = k;
  in.time_s = k;
  in.own_gps_m = Eigen::Vector2d(12.0 * k, 0.0);
  in.remote_gps_m = Eigen::Vector2d(40.0 + 12.0 * k, 5.0);
  in.rssi_measured_dbm = rssi_dbm;
  in.own_maneuver = {12.0, 0.0};
  in.antenna_heading_rad = 0.1;
  return in;
}

inline control::TruthView straight_flight_truth(int k) {
  return {model::UavState(12.0 * k, 0.0, 0.0), model::UavState(40.0 + 12.0 * k, 5.0, 0.0), {12.0, 0.0}};
}

}  // namespace acda::testing_support
