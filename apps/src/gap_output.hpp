#pragma once
// The files of the alignment-gap sweep (studies/reproduce.hpp's kAlignmentGap part): gap_sweep.csv (the
// measured and model gaps), gap_grid.csv (the model's gap over G_min x element count x spacing), and the
// report's section on them.
#include <sstream>
#include <string>

#include "acda/studies/alignment_gap_sweep.hpp"

namespace acda::app {

/// parameter,value,model_gap_db,measured_gap_db,measured_gap_se_db,learned_angle_error_rad,
/// gps_angle_error_rad,paper_like (0 or 1)
std::string gap_sweep_csv(const studies::AlignmentGapSweep& sweep);
/// gain_min_dbi,element_count,element_spacing_wavelengths,model_gap_db
std::string gap_grid_csv(const studies::AlignmentGapSweep& sweep);
/// The report's section "Table II: where a 16 dB gap can come from" (nothing when the sweep is empty).
void gap_section(std::ostringstream& md, const studies::AlignmentGapSweep& sweep);

}  // namespace acda::app
