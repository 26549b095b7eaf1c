#pragma once
// The local UAV's filter (paper Section III-A1, first paragraph): a UKF on [x, y, heading] whose process is
// the smooth turn under the UAV's own, known maneuver, updated by its own GPS (eq. 9). Steps without GPS
// are predict-only and counted.
#include <optional>
#include <string>

#include <Eigen/Core>

#include "acda/estimation/measurement_models.hpp"
#include "acda/estimation/smooth_turn_process.hpp"
#include "acda/estimation/ukf.hpp"

namespace acda::estimation {

/// The options of the local UAV's filter (LocalUavFilter).
struct LocalFilterOptions {
  double step_s = 1.0;                                                        ///< delta, > 0
  model::MotionIntegrator integrator = model::MotionIntegrator::kPaperEuler;  ///< as the simulated flight
  ProcessNoise process_noise;    ///< the process noise of the smooth turn (smooth_turn_process.hpp).
  double gps_noise_std_m = 1.0;  ///< > 0; papers/liu2020/README.md: 1 m per axis
  UkfOptions ukf;                ///< the sigma points, gate and covariance repair.
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix = "local_filter.") const;
};

/// The counts of a LocalUavFilter.
struct LocalFilterSummary {
  long steps = 0;               ///< step() calls.
  long predict_only_steps = 0;  ///< no GPS at that step (denied window, or the fix was rejected)
  UkfSummary ukf;               ///< the counts of the UKF steps.
  /// Every count, on one line.
  std::string report() const;
};

/// The local UAV's filter (Section III-A1): a UKF on [x, y, heading] under the UAV's own known maneuver,
/// updated by its own GPS (eq. 9).
class LocalUavFilter {
 public:
  /// Validates `options` (throws acda::InvalidArgument naming the field).
  explicit LocalUavFilter(const LocalFilterOptions& options = {});
  /// Step 1: the estimate at step 0.
  void initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance);
  /// From step k-1 to k: predicts under `maneuver` (in force from k-1 to k), then updates with the GPS fix
  /// of step k when there is one.
  void step(const model::Maneuver& maneuver, const std::optional<Eigen::Vector2d>& gps_m);
  /// The GPS update alone (e.g. the fix of step 0 right after initialize).
  void update(const Eigen::Vector2d& gps_m);

  /// The estimate [x, y, heading] (m, m, rad).
  const model::UavState& state() const { return filter_.mean(); }
  /// Its covariance (m^2, rad^2).
  const Eigen::Matrix3d& covariance() const { return filter_.covariance(); }
  /// The counts so far.
  LocalFilterSummary summary() const;

 private:
  LocalFilterOptions options_;
  UnscentedKalmanFilter<3> filter_;
  Matrix<3> process_noise_;
  long steps_ = 0;
  long predict_only_steps_ = 0;
};

}  // namespace acda::estimation
