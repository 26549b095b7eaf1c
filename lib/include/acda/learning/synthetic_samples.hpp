#pragma once
// Samples of a link whose truth is known, to check and compare fitters on the same data (noise levels,
// outliers, excitation). The RSSI comes from model::rssi_dbm -- the simulator's form of eqs. (10)-(13) --
// not from learning::RssiModel, so a fitter's model is checked against an independent implementation.
//
// Geometry: the own UAV flies straight along x; the remote one sits at `separation_m` (+- 20 % over
// `separation_period_steps`) at a bearing turning by `bearing_rate_radps`. The own antenna points at
//   line of sight + aim_offset_rad + sweep_amplitude_rad sin(2 pi k / sweep_period_steps),
// so aim_offset_rad = 0 is GPS alignment and aim_offset_rad = theta_env the optimum; the sweep is the
// excitation. The remote antenna points at its optimum, its heading recorded in the sample or not.
#include <vector>

#include "acda/learning/environment_parameters.hpp"
#include "acda/learning/rssi_model.hpp"
#include "acda/learning/rssi_sample.hpp"
#include "acda/model/link.hpp"
#include "acda/random.hpp"

namespace acda::learning {

/// A synthetic link whose truth is known (see the header's comment for the geometry).
struct SyntheticLinkOptions {
  model::LinkBudget link;                                                     ///< the radio.
  model::AntennaInEnvironment own_antenna{model::AntennaPattern{}, 0.3};      ///< the truth to learn.
  model::AntennaInEnvironment remote_antenna{model::AntennaPattern{}, -0.2};  ///< the remote's truth.
  double step_s = 1.0;                                                        ///< between samples (s), > 0.
  double own_speed_mps = 12.5;            ///< the own UAV's speed along x (m/s).
  double separation_m = 40.0;             ///< the mean distance to the remote (m), > 0.
  double separation_period_steps = 17.0;  ///< the period of the +-20 % change of the distance (steps).
  double bearing_rate_radps = 0.05;       ///< the rate at which the remote's bearing turns (rad/s).
  /// The own antenna's aim off the line of sight (rad); theta_env: the optimum.
  double aim_offset_rad = 0.0;
  double sweep_amplitude_rad = 0.5;    ///< the sweep's amplitude (rad); 0: no sweep.
  double sweep_period_steps = 7.0;     ///< the sweep's period (steps).
  bool record_remote_heading = false;  ///< false: samples leave it empty (remote assumed at its optimum).
  double rssi_noise_sigma_db = 0.0;    ///< Gaussian RSSI noise, >= 0.
  double outlier_probability = 0.0;    ///< each sample, in [0, 1]: add +-outlier_magnitude_db.
  double outlier_magnitude_db = 15.0;  ///< dB.
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix) const;
};

/// Default options with both antennas of one type (the paper's case): the own antenna has `truth`, the
/// remote one the same gains and the shift `remote_shift_rad`.
SyntheticLinkOptions same_type_link(const EnvironmentParameters& truth, double remote_shift_rad = -0.2);

/// The fitter's model of the link `options` describes (same radio, same antenna shapes, the remote's truth).
RssiModel rssi_model_of(const SyntheticLinkOptions& options, RemoteAntennaModel remote_model);

/// `count` consecutive samples (k = 0 .. count-1); noise and outliers drawn from `rng`.
std::vector<RssiSample> synthetic_samples(const SyntheticLinkOptions& options, int count, Rng& rng);

}  // namespace acda::learning
