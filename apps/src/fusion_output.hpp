#pragma once
// The files of the fusion bound (studies/reproduce.hpp's kFusionBound part): fusion_bound.csv (the bound on
// Table I's flights beside the estimators), fusion_sweep.csv (the sweep, measured and bound) and
// fusion_grid.csv (the bound over RSSI noise x fixed separation), and the report's section on them.
#include <sstream>
#include <string>

#include "acda/studies/reproduce.hpp"

namespace acda::app {

/// row,gps_only_rms_m,gps_only_se_m,fused_rms_m,fused_se_m,ratio: the bound, then each estimator.
std::string fusion_bound_csv(const sim::PositionBoundResult& result);
/// parameter,value,mean_separation_m,bound_gps_only_m,bound_fused_m,bound_ratio,measured_gps_only_m,
/// measured_fused_m,measured_ratio (the first estimator measured)
std::string fusion_sweep_csv(const studies::FusionGainSweep& sweep);
/// rssi_noise_db,separation_m,bound_gps_only_m,bound_fused_m,bound_ratio
std::string fusion_grid_csv(const studies::FusionGainSweep& sweep, const studies::FusionGainSweepSpec& spec);
/// The report's section "Table I: how much can one RSSI reading tell?".
void fusion_bound_section(std::ostringstream& md, const studies::ReproduceResult& tables,
                          const studies::FusionGainSweepSpec& spec);

}  // namespace acda::app
