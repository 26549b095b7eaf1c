#pragma once
// Options and summary of the unscented Kalman filter (ukf.hpp), in the manner of Ceres' Solver::Options and
// Solver::Summary: documented defaults, validated in one place, a summary that prints itself.
#include <string>

#include "acda/estimation/innovation_gate.hpp"
#include "acda/estimation/state_space.hpp"
#include "acda/uq/unscented.hpp"

namespace acda::estimation {

/// The options of the unscented Kalman filter (ukf.hpp).
struct UkfOptions {
  /// The sigma-point scheme: Julier with kappa = 3 - n, the paper's Step 3(a), unless set.
  uq::UnscentedOptions sigma_points;
  /// The mean of angle components over the sigma points (state_space.hpp).
  AngleMean angle_mean = AngleMean::kCircular;
  /// When a covariance fails its Cholesky factorisation it is symmetrised and `repair_jitter` times its
  /// largest diagonal entry is added to the diagonal, growing 100-fold per attempt, at most `repair_attempts`
  /// times; if that fails too, its eigenvalues are raised to `covariance_floor` (state units squared).
  double repair_jitter = 1e-9;     ///< (0, 1)
  int repair_attempts = 3;         ///< [0, 20]
  double covariance_floor = 1e-9;  ///< > 0
  /// The innovation gate of the measurement update (innovation_gate.hpp).
  GateOptions gate;
  /// Throws acda::InvalidArgument naming `prefix` + the field; `state_size` is n.
  void validate(int state_size, const std::string& prefix = "ukf.") const;
};

/// What the filter did, counted since construction (or the last reset of the summary).
struct UkfSummary {
  long predictions = 0;            ///< predict steps
  long updates = 0;                ///< accepted measurement updates
  long rejected_measurements = 0;  ///< a measurement with a NaN or Inf entry: not used
  long rejected_updates = 0;       ///< innovation covariance not positive definite, or non-finite result
  long nonfinite_predictions = 0;  ///< the process function returned NaN/Inf: prior kept, noise added
  long covariance_repairs = 0;     ///< Cholesky failed, repaired by symmetrising and adding jitter
  long covariance_resets = 0;      ///< jitter was not enough: eigenvalues raised to the floor
  long gated_measurements = 0;     ///< GPS fixes / RSSI values beyond the innovation gate: not used
  long gate_recoveries = 0;        ///< updates used whole after gate.recovery_after gated ones in a row

  /// Adds every count of `other`.
  UkfSummary& operator+=(const UkfSummary& other);
  /// One line per count, e.g. "predictions: 45".
  std::string report() const;
};

}  // namespace acda::estimation
