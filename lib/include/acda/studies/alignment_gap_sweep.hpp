#pragma once
// Where Table II's gap between the learned controller and GPS alignment comes from. GPS alignment points
// each antenna along the line of sight, so its angle error is about |theta_env| (eqs. 12-13), and the gap is
// what the gain pattern (eq. 11) loses at that offset. The sweep sets one parameter at a time on both
// antennas (theta_env scaled, the element count, the element spacing, G_min) and reports the gap from the
// gain model alone (an ideal learner at the optimum against GPS alignment at theta_env: the sum over both
// antennas of G(0) - G(theta_env)) beside the measured one (learned-fused minus gps-alignment, paired on the
// same seeds), with both controllers' angle errors; and the model's gap over a grid of element count x
// spacing at each G_min of the sweep (the grid's own lists). The paper has a 16-18 dB gap with GPS alignment
// at 0.3 rad.
#include <string>
#include <vector>

#include "acda/sim/experiment.hpp"
#include "acda/sim/scenario.hpp"
#include "acda/studies/control_settings.hpp"

namespace acda::studies {

/// The paper's Table II: the learned controllers' RSSI over GPS alignment's, dB, its low end.
inline constexpr double kPaperGapLowDb = 16.0;
/// The same, its high end.
inline constexpr double kPaperGapHighDb = 18.0;
/// The paper's Table II: GPS alignment's angle error, rad.
inline constexpr double kPaperGpsAngleErrorRad = 0.3;

/// What the sweep runs.
struct AlignmentGapSpec {
  sim::Scenario scenario;        ///< every point's scenario but the swept parameter
  ControlSettings control;       ///< the learned controller's settings
  std::uint64_t first_seed = 1;  ///< the seeds of every point's experiment
  int realizations = 10;         ///< R of every point's experiment, >= 1
  int jobs = 1;                  ///< threads (0: every core); the result does not depend on it
  /// Multiplies both antennas' theta_env, each in (0, 5].
  std::vector<double> environment_shift_scale = {0.5, 1.0, 2.0};
  std::vector<double> element_count = {4, 8, 16, 32};        ///< n of eq. (11), whole numbers in [1, 64]
  std::vector<double> element_spacing = {0.1, 0.2, 0.3};     ///< d / lambda, each in (0, 0.5]
  std::vector<double> gain_min_dbi = {-10.0, -20.0, -30.0};  ///< G_min, each below G_max
  ///@{
  /// The model's grid: element counts and spacings (as above), at each of gain_min_dbi.
  std::vector<double> grid_element_count = {4, 8, 12, 16, 24, 32};
  std::vector<double> grid_element_spacing = {0.1, 0.15, 0.2, 0.25, 0.3, 0.4};
  ///@}
  /// Throws acda::InvalidArgument naming "gap_sweep.<field>", or the control settings' field.
  void validate() const;
};

/// The swept parameters.
enum class GapParameter { kEnvironmentShiftScale, kElementCount, kElementSpacing, kGainMin };
/// "environment_shift_scale", "element_count", "element_spacing_wavelengths", "gain_min_dbi".
const char* to_string(GapParameter parameter);

/// `scenario` with `parameter` set to `value` on both antennas.
sim::Scenario with_gap_parameter(const sim::Scenario& scenario, GapParameter parameter, double value);

/// The gap of the gain model alone: sum over both antennas of G(0) - G(theta_env) (dB).
double model_gap_db(const sim::Scenario& scenario);

/// One point of the sweep.
struct AlignmentGapPoint {
  GapParameter parameter = GapParameter::kElementCount;  ///< what was swept
  double value = 0.0;                                    ///< its value here
  double model_gap_db = 0.0;                             ///< model_gap_db of the point's scenario
  sim::MeanWithError measured_gap_db;          ///< learned-fused minus gps-alignment mean RSSI, paired
  sim::MeanWithError learned_angle_error_rad;  ///< learned-fused's angle error, both UAVs' mean
  sim::MeanWithError gps_angle_error_rad;      ///< gps-alignment's angle error, both UAVs' mean
  /// The paper's gap and angle error together: the measured gap within [16, 18] dB and GPS alignment's
  /// angle error within 0.05 rad of 0.3.
  bool paper_like = false;
};

/// One cell of the model's grid.
struct ModelGapCell {
  double gain_min_dbi = 0.0;     ///< G_min of both antennas
  double element_count = 0.0;    ///< their element count
  double element_spacing = 0.0;  ///< their element spacing (wavelengths)
  double model_gap_db = 0.0;     ///< model_gap_db there
};

/// The sweep: the measured points, then the model's grid.
struct AlignmentGapSweep {
  std::vector<AlignmentGapPoint>
      points;  ///< theta_env scale, element count, spacing, G_min, in the spec's order
  std::vector<ModelGapCell>
      grid;  ///< gain_min x grid_element_count x grid_element_spacing, in the spec's order
};

/// Runs every point (learned-fused and gps-alignment on the spec's seeds) and the grid. Validates the spec.
AlignmentGapSweep run_alignment_gap_sweep(const AlignmentGapSpec& spec);

}  // namespace acda::studies
