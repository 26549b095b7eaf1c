#include "fusion_output.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "output_number.hpp"

namespace acda::app {

namespace {

std::string fixed(double value, const char* pattern = "%.3f") {
  return format_text(pattern, value);
}

void mean_columns(std::ostringstream& csv, const sim::MeanWithError& value) {
  csv << ',' << number_text(value.mean) << ',' << number_text(value.standard_error);
}

}  // namespace

std::string fusion_bound_csv(const sim::PositionBoundResult& result) {
  std::ostringstream csv;
  csv << "row,gps_only_rms_m,gps_only_se_m,fused_rms_m,fused_se_m,ratio\n"
      << "bound";
  mean_columns(csv, result.bound_gps_only);
  mean_columns(csv, result.bound_fused);
  csv << ',' << number_text(result.bound_ratio) << '\n';
  for (const sim::MeasuredRmsRow& row : result.measured) {
    csv << row.estimator;
    mean_columns(csv, row.gps_only);
    mean_columns(csv, row.fused);
    csv << ',' << number_text(row.ratio) << '\n';
  }
  return csv.str();
}

std::string fusion_sweep_csv(const studies::FusionGainSweep& sweep) {
  std::ostringstream csv;
  csv << "parameter,value,mean_separation_m,bound_gps_only_m,bound_fused_m,bound_ratio,measured_gps_only_m,"
         "measured_fused_m,measured_ratio\n";
  for (const studies::FusionGainPoint& p : sweep.points) {
    const sim::PositionBoundResult& r = p.result;
    csv << to_string(p.parameter) << ',' << number_text(p.value) << ','
        << number_text(r.mean_separation_m.mean) << ',' << number_text(r.bound_gps_only.mean) << ','
        << number_text(r.bound_fused.mean) << ',' << number_text(r.bound_ratio);
    if (r.measured.empty())
      csv << ",,,\n";
    else
      csv << ',' << number_text(r.measured[0].gps_only.mean) << ',' << number_text(r.measured[0].fused.mean)
          << ',' << number_text(r.measured[0].ratio) << '\n';
  }
  return csv.str();
}

std::string fusion_grid_csv(const studies::FusionGainSweep& sweep, const studies::FusionGainSweepSpec& spec) {
  std::ostringstream csv;
  csv << "rssi_noise_db,separation_m,bound_gps_only_m,bound_fused_m,bound_ratio\n";
  for (std::size_t i = 0; i < sweep.grid.size(); ++i)
    for (std::size_t j = 0; j < sweep.grid[i].size(); ++j) {
      const sim::PositionBoundResult& cell = sweep.grid[i][j];
      csv << number_text(spec.rssi_noise_db[i]) << ',' << number_text(spec.separation_m[j]) << ','
          << number_text(cell.bound_gps_only.mean) << ',' << number_text(cell.bound_fused.mean) << ','
          << number_text(cell.bound_ratio) << '\n';
    }
  return csv.str();
}

void fusion_bound_section(std::ostringstream& md, const studies::ReproduceResult& tables,
                          const studies::FusionGainSweepSpec& spec) {
  const sim::PositionBoundResult& b = tables.fusion_bound;
  if (b.seeds.empty())
    return;
  md << "## Table I: how much can one RSSI reading tell?\n\n"
     << "The posterior Cramer-Rao bound of the remote's position on Table I's " << b.seeds.size()
     << " flights (the Fisher information of each GPS fix and RSSI reading, the maneuvers as a Gaussian "
        "process of the switching's moments), beside what the estimators reach on the same flights: "
        "root-mean-square position error over the flight, mean over realisations +- its standard error. "
        "`fusion_bound.csv`.\n\n"
     << "| row | GPS only (m) | fused (m) | fused / GPS only |\n|---|---:|---:|---:|\n"
     << "| bound | " << fixed(b.bound_gps_only.mean) << " +- " << fixed(b.bound_gps_only.standard_error)
     << " | " << fixed(b.bound_fused.mean) << " +- " << fixed(b.bound_fused.standard_error) << " | "
     << fixed(b.bound_ratio, "%.4f") << " |\n";
  for (const sim::MeasuredRmsRow& row : b.measured)
    md << "| " << row.estimator << " | " << fixed(row.gps_only.mean) << " +- "
       << fixed(row.gps_only.standard_error) << " | " << fixed(row.fused.mean) << " +- "
       << fixed(row.fused.standard_error) << " | " << fixed(row.ratio, "%.4f") << " |\n";
  const sim::MeasuredRmsRow& mpcm = b.measured.front();
  md << "\n- The moment-matched MPCM-UKF's fused row is "
     << fixed(100.0 * (mpcm.fused.mean / b.bound_fused.mean - 1.0), "%.1f")
     << " % above its bound. The bound lets fusion gain " << fixed(100.0 * (1.0 - b.bound_ratio), "%.2f")
     << " % over GPS alone on these flights; the paper's Table I has "
     << fixed(100.0 * (1.0 - studies::kPaperFusionRatio), "%.0f") << " % (0.89 to 0.56 m).\n";
  // The grid's best cell, and whether any reaches the paper's ratio.
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_i = 0, best_j = 0, reaching = 0;
  for (std::size_t i = 0; i < tables.fusion_sweep.grid.size(); ++i)
    for (std::size_t j = 0; j < tables.fusion_sweep.grid[i].size(); ++j) {
      const double ratio = tables.fusion_sweep.grid[i][j].bound_ratio;
      reaching += ratio <= studies::kPaperFusionRatio;
      if (ratio < best) {
        best = ratio;
        best_i = i;
        best_j = j;
      }
    }
  if (!tables.fusion_sweep.grid.empty()) {
    md << "- Over RSSI noise " << number_text(spec.rssi_noise_db.front()) << "-"
       << number_text(spec.rssi_noise_db.back()) << " dB and a separation held at "
       << number_text(spec.separation_m.front()) << "-" << number_text(spec.separation_m.back())
       << " m (`fusion_grid.csv`), the bound's lowest ratio is " << fixed(best) << " ("
       << number_text(spec.rssi_noise_db[best_i]) << " dB, " << number_text(spec.separation_m[best_j])
       << " m); "
       << (reaching == 0 ? "no setting reaches the paper's " + fixed(studies::kPaperFusionRatio, "%.2f")
                         : std::to_string(reaching) + " settings reach the paper's " +
                               fixed(studies::kPaperFusionRatio, "%.2f"))
       << ". With both antennas on their optimum (Table I's oracle) the gain's slope is 0 there, so a "
          "reading "
          "tells the range alone (20 / (d ln 10) dB/m along the line of sight), and range alone cannot cut "
          "an "
          "isotropic GPS error below 1/sqrt(2) = 0.707 of itself. The paper's Table I would need bearing "
          "information (antennas off their optimum, where the gain's slope is steep), or a GPS error much "
          "larger along the line of sight than across it.\n";
  }
  md << "- The sweep, one parameter at a time from the defaults, measured (moment-matched MPCM-UKF) and "
        "bound "
        "(`fusion_sweep.csv`, `figures/fusion_gain.png`); the starting distance barely moves the mean "
        "separation, since the UAVs drift apart within the flight:\n\n"
     << "| parameter | value | mean separation (m) | bound ratio | measured ratio "
        "|\n|---|---:|---:|---:|---:|\n";
  for (const studies::FusionGainPoint& p : tables.fusion_sweep.points)
    md << "| " << to_string(p.parameter) << " | " << number_text(p.value) << " | "
       << fixed(p.result.mean_separation_m.mean, "%.0f") << " | " << fixed(p.result.bound_ratio) << " | "
       << (p.result.measured.empty() ? std::string("-") : fixed(p.result.measured[0].ratio)) << " |\n";
  md << "\n";
}

}  // namespace acda::app
