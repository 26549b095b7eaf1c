#pragma once
// The RSSI model a fitter learns: eq. (10) with eq. (11)'s gains and eq. (13)'s shift, as a function of the
// own antenna's environment parameters, with its analytic derivative (the Jacobian of Newton's method and of
// the least-squares fits).
//
// What the data can identify (the structure of the Jacobian):
// - Only the sum of the two antennas' gains enters eq. (10). With `RemoteAntennaModel::same_type` (the
//   paper: both antennas of one type, so the remote's G_max, G_min are the learned ones) and the remote at
//   its optimum, z = const + G_max (1 + AF_own) + G_min (1 - AF_own): G_max and G_min are told apart only
//   through the variation of AF_own. With `known_pattern` the remote's gain is a known offset.
// - The remote's theta_env is not identifiable from the own antenna's data: it is a model input
//   (`remote_antenna.environment_shift_rad`), used only when a sample carries the remote heading.
// - Pointing steadily at the optimum (AF_own = 1, dAF/da = 0) identifies G_max alone: the columns of G_min
//   and theta_env in the Jacobian vanish. Pointing steadily at the line of sight (offset theta_env, constant)
//   gives one equation repeated: rank 1, and +theta_env and -theta_env fit equally (AF is even). All three
//   parameters need the offset gamma - theta to vary, i.e. the antenna to move across its beam.
#include <string>

#include <Eigen/Core>

#include "acda/learning/environment_parameters.hpp"
#include "acda/learning/rssi_sample.hpp"
#include "acda/model/link.hpp"

namespace acda::learning {

/// What the fitter's model takes the remote antenna's gains to be.
enum class RemoteAntennaModel {
  same_type,      ///< the remote antenna has the learned G_max, G_min (paper, Section II-B2).
  known_pattern,  ///< the remote antenna's gains are `RssiModel::remote_antenna.pattern`'s: not learned.
};

/// Parses "same_type" / "known_pattern"; anything else is an InvalidArgument naming `field`.
RemoteAntennaModel remote_antenna_model_from_name(const std::string& field, const std::string& name);
/// "same_type", "known_pattern".
const char* to_string(RemoteAntennaModel model);

/// What of a sample does not depend on the learned parameters, computed once per sample, since solvers
/// evaluate the model on the same samples again and again.
struct PreparedSample {
  double line_of_sight_rad = 0.0;        ///< the bearing from the own UAV to the remote one.
  double own_antenna_heading_rad = 0.0;  ///< theta of the own antenna.
  double remote_array_factor = 1.0;      ///< AF of the remote antenna (1: assumed at its optimum).
  double fixed_dbm = 0.0;  ///< P_t + the free-space terms of eq. (10) (+ the remote's gain if it is known).
  double rssi_dbm = 0.0;   ///< the measurement.
};

/// The RSSI model a fitter learns: eq. (10) with eq. (11)'s gains and eq. (13)'s shift, as a function of the
/// own antenna's (G_max, G_min, theta_env), with its analytic Jacobian.
struct RssiModel {
  model::LinkBudget link;  ///< the radio: transmit power, carrier frequency, distance clamp.
  /// The own antenna's element count and spacing (eq. 11); its gains are the learned parameters, not these.
  model::AntennaPattern own_pattern_shape;
  /// Whether the remote's gains are the learned ones or known.
  RemoteAntennaModel remote_model = RemoteAntennaModel::same_type;
  /// The remote antenna: its shift (used with a sample's remote heading), its shape, and for
  /// `known_pattern` its gains.
  model::AntennaInEnvironment remote_antenna;

  /// What of `sample` does not depend on the learned parameters.
  PreparedSample prepare(const RssiSample& sample) const;
  /// z_R of eq. (10) without noise, in dBm, with `parameters` for the own antenna.
  double predict_rssi_dbm(const EnvironmentParameters& parameters, const RssiSample& sample) const;
  /// The same, and d z_R / d(G_max, G_min, theta_env) in `jacobian` (analytic).
  double predict_rssi_dbm(const EnvironmentParameters& parameters, const RssiSample& sample,
                          Eigen::RowVector3d& jacobian) const;
  /// The same on a prepared sample; the Jacobian only when `jacobian` is not null.
  double predict_rssi_dbm(const EnvironmentParameters& parameters, const PreparedSample& sample,
                          Eigen::RowVector3d* jacobian = nullptr) const;
  /// The own antenna with `parameters`, for model::rssi_dbm (the simulator's form of the same model).
  model::AntennaInEnvironment own_antenna(const EnvironmentParameters& parameters) const;
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix) const;
};

}  // namespace acda::learning
