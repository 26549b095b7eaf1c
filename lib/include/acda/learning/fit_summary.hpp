#pragma once
// What one fitter update did (Ceres-style summary: it prints itself).
#include <optional>
#include <ostream>
#include <string>

#include <Eigen/Core>

#include "acda/learning/environment_parameters.hpp"

namespace acda::learning {

/// How a fitter update ended.
enum class FitTermination {
  converged,            ///< the solver's tolerance was met.
  max_iterations,       ///< the iteration cap was reached first.
  ill_conditioned,      ///< the equations were (near) singular and the step skipped: parameters kept.
  waiting_for_samples,  ///< fewer samples than the fitter needs: no fit yet, parameters kept.
  rejected_sample,      ///< the sample had a non-finite number: dropped, parameters kept.
  failed,               ///< the back-end reported a failure: parameters kept.
};
/// The enumerator's name ("converged", "ill_conditioned", ...).
const char* to_string(FitTermination termination);

/// What one fitter update did (it prints itself).
struct FitSummary {
  FitTermination termination = FitTermination::waiting_for_samples;  ///< how the update ended.
  std::string message;               ///< the back-end's own words, when it has some.
  EnvironmentParameters parameters;  ///< the estimate after the update.
  int iterations = 0;                ///< the back-end's iterations.
  int ill_conditioned_steps = 0;  ///< steps of this update on a (near) singular system (damped or skipped).
  int samples_used = 0;           ///< samples of the window the fit saw.
  double initial_rms_residual_db = 0.0;  ///< over the samples used, at the warm start.
  double final_rms_residual_db = 0.0;    ///< over the samples used, at the estimate.
  bool at_bound = false;                 ///< a parameter ends on a bound of ParameterBounds.
  /// smallest / largest eigenvalue of J^T J over the samples used, at the estimate (0: singular).
  double reciprocal_condition = 0.0;
  /// sigma^2 (J^T J)^-1 with the assumed RSSI noise (FitSetup::rssi_noise_sigma_db): the linearised
  /// covariance of the estimate; empty when J^T J is singular.
  std::optional<Eigen::Matrix3d> covariance;
  double time_s = 0.0;  ///< wall time of the update (s).

  bool updated() const;              ///< a fit ran (converged or max_iterations).
  std::string brief_report() const;  ///< one line.
  std::string full_report() const;   ///< several lines, every field.
};
/// Writes summary.brief_report().
std::ostream& operator<<(std::ostream& out, const FitSummary& summary);

}  // namespace acda::learning
