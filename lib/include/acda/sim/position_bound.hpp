#pragma once
// How well the remote UAV's position can be known at all: the posterior Cramer-Rao bound (PCRB; Tichavsky,
// Muravchik, Nehorai 1998) of the remote's position along a realisation of the estimation study, with GPS
// alone and with GPS and RSSI fused, beside the position errors the study's estimators reach on the same
// flights.
//
// The bound's model: the state [x, y, heading, speed, curvature]; eq. (4) linearised along the true flight;
// the maneuver (speed, curvature) as the AR(1) process with the smooth-turn switching's first two moments:
// m[k+1] = a m[k] + (1 - a) mean + w, a = exp(-lambda delta), Cov w = (1 - a^2) Cov(maneuver pdf) (the
// Gauss-Markov process of maneuver_process.hpp exactly; for the switching process a Gaussian of the same
// autocovariance, so the bound is the PCRB of that Gaussian approximation). The prior: the study's initial
// covariance and the maneuver pdf's. Measurements at step k as the estimators get them: the remote's GPS fix
// (when there is one; noise std of uav2.gps), and in fused mode the RSSI at the local UAV, whose Fisher
// information (rssi_information.hpp) is taken at the true positions and antenna headings.
#include <cstdint>
#include <string>
#include <vector>

#include "acda/sim/estimation_study.hpp"
#include "acda/sim/experiment.hpp"

namespace acda::sim {

/// The bound along one realisation: sqrt(trace of the position block of the bound's covariance), m, at
/// steps 1..K-1 (the steps the estimation study scores).
struct PositionBoundTrack {
  std::vector<double> gps_only_m;  ///< with the remote's GPS fixes alone
  std::vector<double> fused_m;     ///< with the GPS fixes and the RSSI
};

/// The bound along the realisation of `inputs` (make_estimation_inputs) of `scenario`. With
/// `fixed_separation_m` > 0 the RSSI's information is taken with the remote that far from the local UAV along
/// the true line of sight (the flight's bearings and antenna aims at a distance of one's choosing: the
/// mobility model lets the UAVs drift apart, so no flight holds a separation). Validates nothing.
PositionBoundTrack position_bound(const Scenario& scenario, const EstimationInputs& inputs,
                                  double fixed_separation_m = 0.0);

/// The root of the mean square of `values` (0 for none).
double root_mean_square(const std::vector<double>& values);

/// The options of the bound's study.
struct PositionBoundOptions {
  /// The estimation study's options: its seeds, realisations, jobs, initial covariance and the estimators
  /// measured beside the bound (remote_estimators; each in GPS-only and fused mode).
  EstimationStudyOptions estimation;
  /// > 0: the bound's RSSI information at this separation (position_bound); the estimators, which fly the
  /// real geometry, are then not run (remote_estimators must be empty). 0: the flight's own geometry.
  double fixed_separation_m = 0.0;
  /// Throws acda::InvalidArgument naming `prefix` + the field (as EstimationStudyOptions::validate), or
  /// when an estimator does not run in GPS-only and fused mode, or for estimators with a fixed separation.
  void validate(const std::string& prefix = "estimation.") const;
};

/// One estimator beside the bound: the root-mean-square position error over steps 1..K-1 of each
/// realisation (m), paired with the bound's realisations.
struct MeasuredRmsRow {
  std::string estimator;           ///< its name in the registry
  std::vector<double> gps_only_m;  ///< [realisation]
  std::vector<double> fused_m;     ///< [realisation]
  MeanWithError gps_only;          ///< gps_only_m over the realisations
  MeanWithError fused;             ///< fused_m over the realisations
  /// mean fused / mean GPS-only RMS error: below 1 where fusion helps.
  double ratio = 0.0;
};

/// The bound and the measured errors over the realisations.
struct PositionBoundResult {
  std::vector<std::uint64_t> seeds;  ///< of the realisations, in order
  ///@{
  /// The bound's root-mean-square over steps 1..K-1 of each realisation (m), [realisation].
  std::vector<double> bound_gps_only_m, bound_fused_m;
  ///@}
  MeanWithError bound_gps_only;          ///< bound_gps_only_m over the realisations
  MeanWithError bound_fused;             ///< bound_fused_m over the realisations
  MeanWithError mean_separation_m;       ///< the UAVs' mean distance over steps 1..K-1 (m)
  double bound_ratio = 0.0;              ///< mean fused / mean GPS-only bound
  std::vector<MeasuredRmsRow> measured;  ///< in the order of options.estimation.remote_estimators
};

/// The bound and the estimators' errors on the seeds of options.estimation, on its jobs (the result does
/// not depend on them). Validates the scenario and the options.
PositionBoundResult run_position_bound_study(const Scenario& scenario, const PositionBoundOptions& options,
                                             const IndexProgress& progress = {});

}  // namespace acda::sim
