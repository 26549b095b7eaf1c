#pragma once
// Learning one pan-tilt antenna's environment shift in 3-D from its link's RSSI (beyond the paper): a
// Kalman filter on [c, d_az, d_el] under the pattern's quadratic model near its axis,
//   G(angle off the best axis) ~ G_max - kappa angle^2,
//   angle^2 ~ cos^2(e) (p - d_az)^2 + (q - d_el)^2,
// with p, q the axis's offsets from the line of sight in azimuth and elevation, e the line of sight's
// elevation. Then y = RSSI - P_t - free-space term + kappa (cos^2(e) p^2 + q^2) is linear in the state:
//   y = c + 2 kappa cos^2(e) p d_az + 2 kappa q d_el + noise,
// where c gathers G_max, the other end's gain and the model's constant (a random walk: the other end moves
// its antenna, the distance is estimated). The shifts start from the prior the environment allows (uniform
// in +-max: variance max^2 / 3). Offsets of the axis that vary (probing) are what make the shifts
// observable: with the axis held on one offset, p and q are constant and only their combination with c is.
#include <string>

#include <Eigen/Core>

#include "acda/model/antenna.hpp"
#include "acda/model/pan_tilt.hpp"

namespace acda::estimation {

/// kappa of the quadratic model (dB/rad^2): the pattern's drop from G_max at `offset_rad` (> 0) over
/// offset_rad^2, the secant through the offsets a probing antenna sweeps.
double quadratic_gain_curvature(const model::AntennaPattern& pattern, double offset_rad);

/// The options of a PointingShiftFilter.
struct PointingShiftFilterOptions {
  double max_azimuth_shift_rad = 0.3;    ///< the prior: d_az uniform in [-max, max], max in [0, pi]
  double max_elevation_shift_rad = 0.1;  ///< the same for d_el, in [0, pi/2)
  double curvature_db_per_rad2 = 20.0;   ///< kappa (> 0), e.g. quadratic_gain_curvature
  double rssi_noise_std_db = 2.0;        ///< the RSSI's noise (> 0)
  /// The random walk of c per sample (dB, >= 0; our choice: the other end's probing and the distance's
  /// error move it by about this).
  double offset_drift_db = 0.2;
  /// A sample whose innovation exceeds this many of its standard deviations is dropped and counted (the
  /// other end not pointing back, a sidelobe); > 0, or 0: none dropped. c's random walk goes on meanwhile,
  /// so that a lasting change of c is taken up again.
  double gate_sigmas = 4.0;
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix = "shift_filter.") const;
};

/// The filter (see the header's comment).
class PointingShiftFilter {
 public:
  /// Validates `options` (throws acda::InvalidArgument naming the field); the state at its prior, c
  /// unknown (a variance of 1e4 dB^2).
  explicit PointingShiftFilter(const PointingShiftFilterOptions& options);
  /// One sample: the axis and the line of sight it was measured along (the axis's offsets from it are
  /// wrapped), and `rssi_less_free_space_db` = RSSI - P_t - free-space term (dB). A non-finite value is
  /// dropped and counted, and so is a sample beyond the gate.
  void update(const model::Pointing& axis, const model::Pointing& line_of_sight,
              double rssi_less_free_space_db);
  /// The shifts' estimate (azimuth, elevation; rad).
  model::Pointing shift() const { return {state_[1], state_[2]}; }
  /// Its covariance (rad^2), azimuth first.
  Eigen::Matrix2d shift_covariance() const { return covariance_.bottomRightCorner<2, 2>(); }
  /// A new link (the antenna serves another neighbour): c is unknown again, the shifts' estimate kept.
  void forget_offset();
  /// The samples used, those dropped as not finite, and those dropped by the gate.
  long samples() const { return samples_; }
  long rejected() const { return rejected_; }  ///< not finite
  long gated() const { return gated_; }        ///< beyond the gate

 private:
  PointingShiftFilterOptions options_;
  Eigen::Vector3d state_;       // c (dB), d_az, d_el (rad)
  Eigen::Matrix3d covariance_;  // its covariance
  long samples_ = 0;
  long rejected_ = 0;
  long gated_ = 0;
};

}  // namespace acda::estimation
