#pragma once
// Directional antenna: heading dynamics (eq. 8) and the Hansen-Woodyard end-fire gain pattern (eq. 11 in
// the corrected form of papers/liu2020/README.md).
#include <string>

namespace acda::model {

/// Gain pattern of one end-fire array antenna, normalised so the gain is gain_max_dbi on the beam axis.
/// gain(a) = (gain_max - gain_min) * AF(a) + gain_min, with
///   AF(a) = sin(pi/(2n)) sin(n psi/2) / sin(psi/2),  psi = k_a d_a (cos a - 1) - pi/n,  k_a d_a = 2 pi
///   d/lambda.
/// With n = 8, d = lambda/10, AF < 0 between about +-68 and +-151 degrees (minimum about -0.36 near +-100
/// degrees), so the gain dips below gain_min there: the paper's linear form, kept on purpose.
struct AntennaPattern {
  int element_count = 8;                     ///< n of eq. (11).
  double element_spacing_wavelengths = 0.1;  ///< d_a / lambda.
  double gain_max_dbi = 13.0;                ///< G_max: NanoStation loco M5 datasheet.
  double gain_min_dbi = -10.0;               ///< G_min: gives a -3 dB beamwidth of about 45 degrees.

  /// AF(offset), offset = gamma - theta (rad, any value); AF(0) = 1.
  double array_factor(double offset_rad) const;
  /// Gain in dBi at `offset_rad` from the beam axis.
  double gain_dbi(double offset_rad) const;
  /// AF and the gain (dBi) at the offset whose cosine is `cos_offset` (in [-1, 1]): the pattern depends on
  /// the offset through its cosine alone, so in 3-D it is that of the angle off the array axis.
  double array_factor_at_cosine(double cos_offset) const;
  double gain_dbi_at_cosine(double cos_offset) const;  ///< the gain, as array_factor_at_cosine
  /// Throws acda::InvalidArgument naming `prefix` + the field when a value is out of its physical range.
  void validate(const std::string& prefix) const;
};

/// AF of eq. (11) at offset a (rad), and dAF/da in `derivative`, from the Dirichlet-sum form of
/// sin(n x)/sin(x): no removable singularity, two trigonometric calls (equal to AntennaPattern::array_factor
/// to rounding).
double array_factor_with_derivative(const AntennaPattern& shape, double offset_rad, double& derivative);
/// AF at the offset whose cosine is `cos_offset` (in [-1, 1]), and dAF/d(cos_offset) in `derivative`: the
/// chain rule of a 3-D fit through the angle off the array axis (pan_tilt.hpp), smooth where that angle is 0.
double array_factor_at_cosine_with_derivative(const AntennaPattern& shape, double cos_offset,
                                              double& derivative);
/// dAF/da alone.
double array_factor_derivative(const AntennaPattern& shape, double offset_rad);

/// eq. (8): theta[k+1] = theta[k] + (omega'[k] + omega[k]) delta, wrapped. `control_rate_radps` is the
/// motor's rate omega' (already within its limit), `uav_turn_rate_radps` the UAV's own omega.
double step_antenna_heading(double heading_rad, double control_rate_radps, double uav_turn_rate_radps,
                            double step_s);

/// The motor limit |omega'| <= max_rate; NaN commands give 0 (the motor holds).
double clamp_control_rate(double control_rate_radps, double max_rate_radps);

}  // namespace acda::model
