#pragma once
// The least-squares gains at a fixed shift (internal to learning): every RSSI model a fitter learns is affine
// in (G_max, G_min) once the shift is fixed, z_i = c_i + a_i G_max + b_i G_min, so the best gains inside the
// box of ParameterBounds are a box-constrained linear least-squares problem solved exactly: the interior
// solution of the normal equations when it is feasible and unique, else the best point on the box's four
// edges (the minimum of a convex quadratic over a rectangle lies there). The variable projection of the
// global references (least_squares_minimum.hpp, pan_tilt_least_squares_minimum.hpp).
#include <limits>
#include <vector>

#include "acda/learning/environment_parameters.hpp"

namespace acda::learning::detail {

/// The samples' affine form in the gains at one shift, and their measurements.
struct AffineGains {
  std::vector<double> constant, gain_max, gain_min;  ///< c_i, a_i, b_i
  std::vector<double> measured;                      ///< z_i (dBm)
};

/// The best gains and their cost S (dB^2).
struct GainFit {
  double gain_max = 0.0, gain_min = 0.0, cost = std::numeric_limits<double>::infinity();
};

/// S = sum_i (z_i - c_i - a_i G_max - b_i G_min)^2, summed from the residuals.
double cost_of(const AffineGains& form, double gain_max, double gain_min);

/// min over the bounds' box of the gains of S.
GainFit best_gains(const AffineGains& form, const ParameterBounds& bounds);

}  // namespace acda::learning::detail
