#pragma once
// The global minimum of a fitter's least-squares problem, as a reference that does not come from any
// fitter: over `samples`, minimise S(p) = sum_i (z_i - z_R(p; sample_i))^2 for p = (G_max, G_min, theta_env)
// inside the bounds. The model is affine in the two gains for a fixed shift (rssi_model.hpp), so the
// minimum over the gains at each theta_env is a box-constrained linear least-squares problem solved exactly
// (the interior solution when it is feasible and unique, else the best point on the box's four edges: the
// minimum of a convex quadratic over a rectangle lies there). What remains, the profile
// P(theta) = min over the gains of S, is searched on a dense grid over [-limit, limit], and each of its local
// minima on the grid is refined by Brent's method (Boost) inside its grid cell: the variable projection of
// Golub and Pereyra, a multi-start over every basin of theta_env.
#include <span>

#include "acda/learning/environment_parameters.hpp"
#include "acda/learning/rssi_model.hpp"

namespace acda::learning {

/// The global least-squares minimum of the RSSI model over some samples.
struct LeastSquaresMinimum {
  EnvironmentParameters parameters;  ///< the minimiser, inside the bounds.
  double cost_db2 = 0.0;             ///< S at it (dB^2).
  double rms_residual_db = 0.0;      ///< sqrt(S / samples) (dB).
  /// The lowest S at a shift at least `distinct_shift_rad` from the minimiser's (+inf when the box has
  /// none): close to cost_db2, the data do not tell the shifts apart (a second basin such as -theta_env, or
  /// a flat profile).
  double runner_up_cost_db2 = 0.0;
  double runner_up_shift_rad = 0.0;  ///< theta_env of that point (0 when there is none).
};

/// The least-squares minimum of `model` over `samples` (at least one) inside `bounds`, with the profile
/// searched on `shift_grid_points` (>= 3) points. Throws acda::InvalidArgument for no samples, a sample that
/// is not finite, fewer than 3 grid points or a distinct_shift_rad that is not > 0.
LeastSquaresMinimum least_squares_minimum(const RssiModel& model, std::span<const PreparedSample> samples,
                                          const ParameterBounds& bounds, int shift_grid_points = 721,
                                          double distinct_shift_rad = 0.05);

}  // namespace acda::learning
