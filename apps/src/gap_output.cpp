#include "gap_output.hpp"

#include <algorithm>
#include <cstdio>

#include "output_number.hpp"

namespace acda::app {

std::string gap_sweep_csv(const studies::AlignmentGapSweep& sweep) {
  std::ostringstream csv;
  csv << "parameter,value,model_gap_db,measured_gap_db,measured_gap_se_db,learned_angle_error_rad,"
         "gps_angle_error_rad,paper_like\n";
  for (const studies::AlignmentGapPoint& p : sweep.points)
    csv << to_string(p.parameter) << ',' << number_text(p.value) << ',' << number_text(p.model_gap_db) << ','
        << number_text(p.measured_gap_db.mean) << ',' << number_text(p.measured_gap_db.standard_error) << ','
        << number_text(p.learned_angle_error_rad.mean) << ',' << number_text(p.gps_angle_error_rad.mean)
        << ',' << (p.paper_like ? 1 : 0) << '\n';
  return csv.str();
}

std::string gap_grid_csv(const studies::AlignmentGapSweep& sweep) {
  std::ostringstream csv;
  csv << "gain_min_dbi,element_count,element_spacing_wavelengths,model_gap_db\n";
  for (const studies::ModelGapCell& c : sweep.grid)
    csv << number_text(c.gain_min_dbi) << ',' << number_text(c.element_count) << ','
        << number_text(c.element_spacing) << ',' << number_text(c.model_gap_db) << '\n';
  return csv.str();
}

void gap_section(std::ostringstream& md, const studies::AlignmentGapSweep& sweep) {
  if (sweep.points.empty())
    return;
  md << "## Table II: where a 16 dB gap can come from\n\n"
     << "GPS alignment points along the line of sight, so its angle error is about |theta_env|, and its loss "
        "is the gain pattern's at that offset. One parameter at a time on both antennas: the gap of the gain "
        "model alone (an ideal learner on the optimum against GPS alignment at theta_env, both antennas) "
        "beside the measured one (learned-fused minus gps-alignment, paired, on Table II's seeds) and both "
        "controllers' angle errors. `gap_sweep.csv`, the model over element count x spacing x G_min in "
        "`gap_grid.csv`, `figures/gap_sweep.png`.\n\n"
     << "| parameter | value | model gap (dB) | measured gap (dB) | learned angle error | GPS alignment "
        "angle error |\n|---|---:|---:|---:|---:|---:|\n";
  for (const studies::AlignmentGapPoint& p : sweep.points)
    md << "| " << to_string(p.parameter) << " | " << number_text(p.value) << " | "
       << format_text("%.2f", p.model_gap_db) << " | " << format_text("%.2f", p.measured_gap_db.mean)
       << " +- " << format_text("%.2f", p.measured_gap_db.standard_error) << " | "
       << format_text("%.3f", p.learned_angle_error_rad.mean) << " | "
       << format_text("%.3f", p.gps_angle_error_rad.mean) << " |\n";
  const auto widest = std::max_element(
      sweep.points.begin(), sweep.points.end(),
      [](const auto& a, const auto& b) { return a.measured_gap_db.mean < b.measured_gap_db.mean; });
  const auto worst_aim =
      std::max_element(sweep.points.begin(), sweep.points.end(), [](const auto& a, const auto& b) {
        return a.learned_angle_error_rad.mean < b.learned_angle_error_rad.mean;
      });
  const auto paper_cells =
      std::count_if(sweep.grid.begin(), sweep.grid.end(), [](const studies::ModelGapCell& c) {
        return c.model_gap_db >= studies::kPaperGapLowDb && c.model_gap_db <= studies::kPaperGapHighDb;
      });
  const bool paper_like =
      std::any_of(sweep.points.begin(), sweep.points.end(), [](const auto& p) { return p.paper_like; });
  md << "\n- " << (paper_like ? "Some" : "No") << " measured setting gives the paper's "
     << number_text(studies::kPaperGapLowDb) << "-" << number_text(studies::kPaperGapHighDb)
     << " dB gap with GPS alignment near " << number_text(studies::kPaperGpsAngleErrorRad)
     << " rad: the widest measured gap is " << format_text("%.2f", widest->measured_gap_db.mean) << " dB ("
     << to_string(widest->parameter) << " " << number_text(widest->value) << ", GPS alignment at "
     << format_text("%.2f", widest->gps_angle_error_rad.mean)
     << " rad). The gain model alone gives the paper's gap at "
     << "theta_env in " << paper_cells << " of the grid's " << sweep.grid.size()
     << " beams (`gap_grid.csv`); as the beam narrows, the measured learned controller's own angle error "
        "grows "
        "(up to "
     << format_text("%.3f", worst_aim->learned_angle_error_rad.mean) << " rad at "
     << to_string(worst_aim->parameter) << " " << number_text(worst_aim->value)
     << "), so the measured gap falls short of the model's.\n\n";
}

}  // namespace acda::app
