#pragma once
// The paper's learning step (Section III-A2, after eq. 27): "three time steps (k, k+1 and k+2) are needed to
// come up with three equations to iteratively solve for the three parameters", solved by Newton's method.
// The equations are z_R[i] = model(G_max, G_min, theta_env; sample i), i = k, k+1, k+2 (eqs. 10-13); the
// Jacobian is analytic (learning::RssiModel). After each step the parameters are clamped to the bounds
// (Section V); when the equations have no solution inside the bounds (noisy RSSI often does that to three
// samples) the iteration stops on the bound as soon as the residual stops falling. A step whose Jacobian is
// (near) singular -- three samples at one offset, or the antenna held at the optimum where dz/dG_min =
// dz/dtheta_env = 0 -- is detected by LU's reciprocal-condition estimate and either damped
// (Levenberg-Marquardt) or skipped, and counted. With noisy RSSI the three-sample solution carries the full
// noise: its covariance is sigma^2 (J^T J)^-1 (reported in the summary).
#include <string>

#include "acda/learning/environment_fitter.hpp"

namespace acda::solvers::newton {

/// What the Newton fitter does with a step on a (near) singular system.
enum class IllConditionedStep {
  damp,  ///< take the Levenberg-Marquardt step (J^T J + mu I) dp = -J^T r instead.
  skip,  ///< stop this update and keep the parameters it started from.
};
/// Parses "damp" / "skip"; anything else is an InvalidArgument naming `field`.
IllConditionedStep ill_conditioned_step_from_name(const std::string& field, const std::string& name);
/// "damp", "skip".
const char* to_string(IllConditionedStep handling);

/// The options of the Newton fitter.
struct NewtonFitterOptions {
  learning::FitSetup setup;             ///< the model, bounds, initial guess and noise.
  int max_iterations = 20;              ///< Newton steps per update, >= 1.
  double step_tolerance = 1e-10;        ///< converged when |dp|_inf (dB and rad) is below this, > 0.
  double residual_tolerance_db = 1e-9;  ///< converged when |r|_inf is below this, > 0.
  /// A step is ill-conditioned when LU's estimate of 1/cond_1(J) is below this, in (0, 1).
  double min_reciprocal_condition = 1e-8;
  IllConditionedStep ill_conditioned_step = IllConditionedStep::damp;  ///< what an ill-conditioned step does.
  /// mu = damping * trace(J^T J) / 3 for a damped step, > 0.
  double damping = 1e-3;
  void validate() const;  ///< throws InvalidArgument naming the field and its range.
};

/// One line on the Newton fitter, for listings.
inline constexpr const char* kNewtonDescription = "Newton's method on the latest three samples (the paper's)";
/// Adds "newton" to learning::fitter_registry(), made with the request's setup (once: later calls do
/// nothing). Thread-safe.
void register_newton_fitter();

/// The paper's fitter: Newton's method on the latest three samples (three equations, three unknowns).
class NewtonFitter final : public learning::EnvironmentFitter {
 public:
  /// Throws acda::InvalidArgument naming the field when `options` are out of range.
  explicit NewtonFitter(NewtonFitterOptions options = {});
  std::string name() const override { return "newton"; }
  /// The options, validated.
  const NewtonFitterOptions& options() const { return options_; }

 private:
  void fit(std::span<const learning::PreparedSample> window, Eigen::Vector3d& estimate,
           learning::FitSummary& summary) override;
  NewtonFitterOptions options_;
};

}  // namespace acda::solvers::newton
