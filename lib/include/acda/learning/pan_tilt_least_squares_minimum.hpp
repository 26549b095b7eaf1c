#pragma once
// The global minimum of a 3-D fit's least-squares problem, as a reference that does not come from any fitter:
// over `samples`, minimise S(p) = sum_i (z_i - z_R(p; sample_i))^2 for p = (G_max, G_min, d_az, d_el) inside
// the bounds. The model is affine in the two gains at fixed shifts, so the gains are solved exactly at each
// (d_az, d_el) (the box-constrained linear least squares of the 2-D reference, least_squares_minimum.hpp);
// the profile over the shifts is searched on a grid over the bounds' rectangle, and its best grid point is
// refined by nested Brent searches (Boost) over the grid cells around it: the outer over d_az, the inner
// over d_el. No derivative is used. A prior on G_min (PanTiltFitSetup) is one more row of the linear problem,
// the shifts' priors a term of the profile; the minimum is then the MAP estimate the Ceres fitter's cost
// defines.
#include <span>

#include "acda/learning/pan_tilt_fitter.hpp"
#include "acda/learning/pan_tilt_rssi_model.hpp"

namespace acda::learning {

/// The global least-squares minimum of the 3-D model over some samples.
struct PanTiltLeastSquaresMinimum {
  PanTiltEnvironment parameters;  ///< the minimiser, inside the bounds
  double cost_db2 = 0.0;          ///< S at it (dB^2)
  double rms_residual_db = 0.0;   ///< sqrt(S / samples) (dB)
};

/// The minimum of `model` over `samples` (at least one, every number finite) inside `bounds`, the profile
/// searched on `grid_points` (>= 3) points per shift. Throws acda::InvalidArgument for no samples, a sample
/// that is not finite, or fewer than 3 grid points.
PanTiltLeastSquaresMinimum pan_tilt_least_squares_minimum(const PanTiltRssiModel& model,
                                                          std::span<const PanTiltRssiSample> samples,
                                                          const PanTiltBounds& bounds, int grid_points = 61);
/// The same for `setup`'s model, bounds and priors on prepared samples (at least one, finite); cost_db2 then
/// includes each prior's term, (rssi_noise_sigma_db / sd)^2 (parameter - mean)^2.
PanTiltLeastSquaresMinimum pan_tilt_least_squares_minimum(const PanTiltFitSetup& setup,
                                                          std::span<const PreparedPanTiltSample> samples,
                                                          int grid_points = 61);

/// The registered name of the fitter that returns this minimum: "profile".
inline constexpr const char* kProfileFitterName = "profile";
/// A PanTiltFitter whose fit is this minimum on a grid of `grid_points` per shift (the start is not used);
/// registered in pan_tilt_fitter_registry() as "profile" with 31 points.
std::unique_ptr<PanTiltFitter> make_profile_fitter(const PanTiltFitSetup& setup, int grid_points = 31);

}  // namespace acda::learning
