#pragma once
// The RSSI model a 3-D environment fit learns (beyond the paper, its future work): eq. (10) in 3-D
// (model/pan_tilt.hpp) with eq. (11)'s gains by the angle off the array axis and the environment's shift of
// the best axis in azimuth and in elevation, as a function of the own antenna's
// (G_max, G_min, d_az, d_el), with its analytic Jacobian. The remote antenna is taken at its optimum (the
// decentralised assumption u_2 = u_2^* of eq. 25): its gain is the learned G_max (`same_type`, the paper's
// two antennas of one type) or the known pattern's G_max (`known_pattern`). On the horizontal cut (both UAVs
// at one altitude, the axis level, d_el = 0) it is the 2-D RssiModel with the remote at its optimum.
//
// What the data identify (as in 2-D, rssi_model.hpp): the gains only through the variation of AF; the
// azimuth shift through the axis's azimuth offsets from the line of sight, the elevation shift through its
// elevation offsets. An axis that never leaves one offset identifies G_max alone.
#include <string>

#include <Eigen/Core>

#include "acda/learning/environment_parameters.hpp"
#include "acda/learning/rssi_model.hpp"
#include "acda/model/pan_tilt.hpp"

namespace acda::learning {

/// The own pan-tilt antenna's environment parameters. As a vector: (G_max, G_min, d_az, d_el).
struct PanTiltEnvironment {
  double gain_max_dbi = 13.0;        ///< G_max: the gain on the best axis (dBi)
  double gain_min_dbi = -10.0;       ///< G_min: the floor of eq. (11)'s linear form (dBi)
  double azimuth_shift_rad = 0.0;    ///< the best axis's shift from the line of sight in azimuth
  double elevation_shift_rad = 0.0;  ///< and in elevation

  /// (G_max, G_min, d_az, d_el).
  Eigen::Vector4d as_vector() const {
    return {gain_max_dbi, gain_min_dbi, azimuth_shift_rad, elevation_shift_rad};
  }
  /// From (G_max, G_min, d_az, d_el).
  static PanTiltEnvironment from_vector(const Eigen::Vector4d& v) { return {v[0], v[1], v[2], v[3]}; }
};

/// Box bounds of the learned 3-D parameters: the 2-D bounds of the gains and of the azimuth shift, and a
/// limit on the elevation shift.
struct PanTiltBounds {
  ParameterBounds horizontal;  ///< G_max, G_min, and |d_az| <= its environment_shift_limit_rad
  double elevation_shift_limit_rad = 0.349065850398866;  ///< |d_el| <= this, in [0, pi/2); 20 degrees

  /// (G_max lower, G_min lower, -azimuth limit, -elevation limit).
  Eigen::Vector4d lower() const;
  /// (G_max upper, G_min upper, azimuth limit, elevation limit).
  Eigen::Vector4d upper() const;
  /// Each parameter clamped into its interval.
  Eigen::Vector4d clamp(const Eigen::Vector4d& parameters) const;
  /// Whether any parameter lies on one of its bounds (within `tolerance`).
  bool on_bound(const Eigen::Vector4d& parameters, double tolerance = 1e-12) const;
  /// Throws acda::InvalidArgument naming `prefix` + the field when a bound is out of range.
  void validate(const std::string& prefix) const;
};

/// One observation of a 3-D fit: what a UAV knows when its RSSI is measured (positions are estimates).
struct PanTiltRssiSample {
  Eigen::Vector3d own_position_m = Eigen::Vector3d::Zero();     ///< this UAV (the fitted antenna's), m
  Eigen::Vector3d remote_position_m = Eigen::Vector3d::Zero();  ///< the other end, m
  model::Pointing own_axis;                                     ///< the own antenna's axis (world frame)
  double rssi_dbm = 0.0;                                        ///< the measured RSSI

  /// Every number finite; a fitter skips (and counts) any other sample.
  bool is_finite() const;
};

/// What of a sample does not depend on the learned parameters.
struct PreparedPanTiltSample {
  model::Pointing line_of_sight;  ///< the direction from the own UAV to the remote one
  model::Pointing own_axis;       ///< the own antenna's axis
  double fixed_dbm = 0.0;  ///< P_t + the free-space term at the 3-D distance (+ the known remote's gain)
  double rssi_dbm = 0.0;   ///< the measurement
};

/// The 3-D RSSI model of the own antenna's (G_max, G_min, d_az, d_el) (see the header's comment).
struct PanTiltRssiModel {
  model::LinkBudget link;  ///< the radio
  /// The own antenna's element count and spacing; its gains are the learned parameters, not these.
  model::AntennaPattern own_pattern_shape;
  /// Whether the remote's gain is the learned G_max or `remote_pattern.gain_max_dbi`.
  RemoteAntennaModel remote_model = RemoteAntennaModel::same_type;
  model::AntennaPattern remote_pattern;  ///< the remote's pattern, for known_pattern

  /// What of `sample` does not depend on the parameters.
  PreparedPanTiltSample prepare(const PanTiltRssiSample& sample) const;
  /// The RSSI without noise (dBm) with `parameters`; d RSSI / d(G_max, G_min, d_az, d_el) in `jacobian`
  /// when it is not null (analytic).
  double predict_rssi_dbm(const PanTiltEnvironment& parameters, const PreparedPanTiltSample& sample,
                          Eigen::RowVector4d* jacobian = nullptr) const;
  /// The own antenna with `parameters`, for model::rssi_dbm's 3-D link.
  model::PanTiltAntenna own_antenna(const PanTiltEnvironment& parameters) const;
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix) const;
};

}  // namespace acda::learning
