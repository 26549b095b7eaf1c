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
  double begin_s = 0.0;
  double end_s = 0.0;
  bool contains(double time_s) const { return time_s >= begin_s && time_s < end_s; }
};

struct GpsModel {
  double noise_std_m =
      1.0;  ///< per axis; Table I's raw GPS error 1.25 m = 1.2533 * std (papers/liu2020/README.md).
  std::vector<TimeWindow> denied_windows;

  bool available(double time_s) const;
  Eigen::Matrix2d covariance() const { return noise_std_m * noise_std_m * Eigen::Matrix2d::Identity(); }
  void validate(const std::string& prefix) const;
};

/// The measured position, or nothing when GPS is denied at `time_s`. Draws two normals from `rng` whether or
/// not GPS is available, so a denied window does not shift the noise of later steps.
std::optional<Eigen::Vector2d> measure_gps(const UavState& state, const GpsModel& gps, double time_s,
                                           Rng& rng);

}  // namespace acda::model
