#pragma once
// Sequential lobing (beyond the paper): in the GPS-denied phase the antenna is pointed alternately either
// side of the derived optimum (the one predicted for the step the command reaches), so that the RSSI, whose
// pattern is flat on the beam axis, tells the remote estimator on which side the remote is. Each UAV lobes
// with its own code, orthogonal to the other's over four steps: UAV 1 + - + -, UAV 2 + + - -. With one code
// on both, each UAV reads the other's lobing as its own bearing error (papers/liu2020/FINDINGS.md, lobing).
// The lobes cost RSSI (eq. 11: 0.73 dB per antenna at 0.2 rad off the axis of the default 45-degree beam), so
// with `bearing_sigmas` > 0 they shrink with the estimate's bearing uncertainty: a remote far away, whose
// bearing moves slowly, needs little lobing.
#include <string>

#include <Eigen/Core>

namespace acda::control {

/// The sign pattern of a UAV's lobes; the two UAVs' codes are orthogonal over four steps.
enum class LobeCode {
  kAlternate,  ///< + - + - ...
  kPairs,      ///< + + - - ...
};

/// Sequential lobing of the GPS-denied control phase (beyond the paper): off by default.
struct SequentialLobing {
  double amplitude_rad = 0.0;  ///< in [0, pi/2); 0: off (the paper's policy decides every command).
  /// >= 0: the lobe is min(amplitude_rad, bearing_sigmas * the bearing's standard deviation); 0: always
  /// amplitude_rad.
  double bearing_sigmas = 0.0;
  /// The sign pattern (UAV 1: kAlternate, UAV 2: kPairs, for orthogonal codes).
  LobeCode code = LobeCode::kAlternate;
  /// Throws InvalidArgument naming `prefix` + "amplitude_rad" or "bearing_sigmas".
  void validate(const std::string& prefix) const;
  /// The offset from the derived optimum of lobed command number `index` (0, 1, 2, ...) when the bearing's
  /// standard deviation is `bearing_std_rad` (not finite: the full amplitude).
  double offset_rad(long index, double bearing_std_rad) const;
};

/// The standard deviation (rad) of the bearing from `from_m` to a remote at `remote_m` whose position has
/// `covariance` (m^2): the spread across the line of sight over the range (floored at 1 m), to first order;
/// infinite when the two positions coincide or are not finite.
double bearing_standard_deviation_rad(const Eigen::Vector2d& from_m, const Eigen::Vector2d& remote_m,
                                      const Eigen::Matrix2d& covariance);

}  // namespace acda::control
