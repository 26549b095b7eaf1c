#pragma once
// GPS measurement of one UAV (eq. 9): z = H x + noise, H = [I_2 0], noise ~ N(0, R), R = std^2 I_2,
// available outside the configured GPS-denied time windows.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "acda/model/mobility.hpp"
#include "acda/random.hpp"

namespace acda::model {

/// [begin_s, end_s): a half-open interval of time.
struct TimeWindow {
  double begin_s = 0.0;  ///< the window's start (s).
  double end_s = 0.0;    ///< its end (s), not included.
  /// begin_s <= time_s < end_s.
  bool contains(double time_s) const { return time_s >= begin_s && time_s < end_s; }
};

/// The GPS of one UAV (eq. 9): noise of `noise_std_m` per axis, none inside the denied windows.
struct GpsModel {
  double noise_std_m =
      1.0;  ///< per axis; Table I's raw GPS error 1.25 m = 1.2533 * std (papers/liu2020/README.md).
  std::vector<TimeWindow> denied_windows;  ///< the times without GPS.

  /// No denied window contains `time_s`.
  bool available(double time_s) const;
  /// R = noise_std_m^2 I (m^2).
  Eigen::Matrix2d covariance() const { return noise_std_m * noise_std_m * Eigen::Matrix2d::Identity(); }
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix) const;
};

/// The measured position, or nothing when GPS is denied at `time_s`. Draws two normals from `rng` whether or
/// not GPS is available, so a denied window does not shift the noise of later steps.
std::optional<Eigen::Vector2d> measure_gps(const UavState& state, const GpsModel& gps, double time_s,
                                           Rng& rng);

}  // namespace acda::model
