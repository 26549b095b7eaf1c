#pragma once
// How well a set of samples determines (G_max, G_min, theta_env): the Fisher information of the RSSI model
// under Gaussian RSSI noise, its conditioning, and the Cramer-Rao bounds it implies. Fitters report it at
// their estimate; tests use it to measure excitation rather than assume it.
#include <limits>
#include <span>

#include <Eigen/Core>

#include "acda/learning/rssi_model.hpp"

namespace acda::learning {

/// How well a set of samples determines (G_max, G_min, theta_env): the Fisher information, its conditioning
/// and the Cramer-Rao bounds.
struct Identifiability {
  /// F = J^T J / sigma^2 (J: d z_R / d parameters over the samples; units dB, dB, rad).
  Eigen::Matrix3d fisher_information = Eigen::Matrix3d::Zero();
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();  ///< of F, ascending.
  /// smallest / largest eigenvalue of F, in [0, 1]; 0 when F vanishes.
  double reciprocal_condition = 0.0;
  /// Eigenvalues above `rank_tolerance` times the largest.
  int rank = 0;
  /// F^-1 (the Cramer-Rao bound on the covariance of an unbiased estimate); set only when rank == 3.
  Eigen::Matrix3d covariance_bound = Eigen::Matrix3d::Constant(std::numeric_limits<double>::infinity());
  /// sqrt(diag(covariance_bound)): the smallest standard deviation of each parameter (inf when rank < 3).
  Eigen::Vector3d standard_deviation_bound =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
};

/// F at `parameters` over `samples`, with RSSI noise `rssi_noise_sigma_db` (> 0).
Identifiability assess_identifiability(const RssiModel& model, const EnvironmentParameters& parameters,
                                       std::span<const RssiSample> samples, double rssi_noise_sigma_db,
                                       double rank_tolerance = 1e-10);
/// The same on prepared samples.
Identifiability assess_identifiability(const RssiModel& model, const EnvironmentParameters& parameters,
                                       std::span<const PreparedSample> samples, double rssi_noise_sigma_db,
                                       double rank_tolerance = 1e-10);

}  // namespace acda::learning
