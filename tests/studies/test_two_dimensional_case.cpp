// Table II's 2-D special case through the swarm's 3-D code path: two UAVs of the swarm's simulator set up
// as the 2-D study's (level flight, the same start, pdfs, GPS, antenna and environment shifts, one antenna
// each, pan only) against the 2-D study's own rows, realisation means on independent draws.
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "acda/studies/network_study.hpp"
#include "acda/studies/table2.hpp"

namespace acda::studies {
namespace {

/// The 2-D scenario's two UAVs in the swarm: UAV 1 of the swarm starts at (-20, 0), where the 2-D UAV 1 is
/// (0, 0), and the swarm's UAV 0 at (20, 0) as the 2-D UAV 2 at (40, 0); both heading +x at the same
/// altitude, neither climbing; each antenna with its 2-D twin's shift, none in elevation; the altitude's
/// GPS noise as small as it may be (the 2-D study has no altitude to point by).
sim::NetworkScenario as_the_two_dimensional_study(const sim::Scenario& flat) {
  sim::NetworkScenario swarm;
  swarm.uav_count = 2;
  swarm.antennas_per_uav = 1;
  swarm.duration_s = flat.duration_s;
  swarm.step_s = flat.step_s;
  swarm.formation_spacing_m =
      (flat.uavs[1].initial_state.head<2>() - flat.uavs[0].initial_state.head<2>()).norm();
  swarm.vertical = model::VerticalMobility{};
  swarm.mobility = flat.uavs[0].mobility;
  swarm.antenna.pattern = flat.uavs[0].antenna.pattern;
  swarm.antenna.limits.max_pan_rate_radps = flat.uavs[0].antenna_max_rate_radps;
  swarm.max_azimuth_shift_rad = 0.5;
  swarm.max_elevation_shift_rad = 0.0;
  swarm.fixed_shifts = {{flat.uavs[1].antenna.environment_shift_rad, 0.0},
                        {flat.uavs[0].antenna.environment_shift_rad, 0.0}};
  swarm.gps.horizontal = flat.uavs[0].gps;
  swarm.gps.vertical_noise_std_m = 1e-9;
  swarm.link = flat.link;
  return swarm;
}

/// Mean and standard error of `values`.
struct Estimate {
  double mean = 0.0, error = 0.0;
};
Estimate estimate_of(const std::vector<double>& values) {
  double sum = 0.0, square = 0.0;
  for (const double v : values)
    sum += v;
  const double n = static_cast<double>(values.size()), mean = sum / n;
  for (const double v : values)
    square += (v - mean) * (v - mean);
  return {mean, std::sqrt(square / (n - 1.0) / n)};
}

void expect_the_same(const char* what, const std::vector<double>& flat, const std::vector<double>& swarm) {
  const Estimate a = estimate_of(flat), b = estimate_of(swarm);
  const double error = std::hypot(a.error, b.error);
  std::printf("%-30s 2-D %8.3f +- %.3f, swarm %8.3f +- %.3f: %+.3f +- %.3f dB\n", what, a.mean, a.error,
              b.mean, b.error, b.mean - a.mean, error);
  EXPECT_NEAR(b.mean, a.mean, 4.0 * error) << what;
}

TEST(TwoDimensionalCase, TableTwosRowsComeOutOfTheSwarmsSimulator) {
  // Each row's mean RSSI, and the oracle's lead over GPS alignment (paired within each study, far tighter):
  // the swarm's within 4 standard errors of the difference of the 2-D study's, over 1000 realisations each.
  const sim::Scenario flat;
  ASSERT_EQ(flat.uavs[0].mobility.speed_max_mps, flat.uavs[1].mobility.speed_max_mps);
  constexpr int kRealizations = 1000;
  Table2Spec table;
  table.controllers = {"oracle", "gps-alignment"};
  table.realizations = kRealizations;
  table.jobs = 2;
  table.control.metrics_from_step = 1;  // as network_metrics: from step 1, the first the antennas are pointed
  const sim::ExperimentResult two_d = run_table2(flat, table);
  NetworkStudySpec spec;
  spec.predictors = {"oracle", "gps-alignment"};
  spec.realizations = kRealizations;
  spec.first_seed = 100001;  // independent of the 2-D study's draws
  spec.jobs = 2;
  const NetworkStudyResult swarm = run_network_study(as_the_two_dimensional_study(flat), spec);
  std::vector<std::vector<double>> flat_rssi(2), swarm_rssi(2);
  std::vector<double> flat_lead, swarm_lead;
  for (int r = 0; r < kRealizations; ++r) {
    for (std::size_t p = 0; p < 2; ++p) {
      flat_rssi[p].push_back(two_d.metrics[p][r].rssi_true_mean_dbm);
      swarm_rssi[p].push_back(swarm.metrics[p][r].mean_rssi_dbm);
    }
    flat_lead.push_back(flat_rssi[0].back() - flat_rssi[1].back());
    swarm_lead.push_back(swarm_rssi[0].back() - swarm_rssi[1].back());
  }
  expect_the_same("oracle, mean RSSI (dBm)", flat_rssi[0], swarm_rssi[0]);
  expect_the_same("gps-alignment, mean RSSI (dBm)", flat_rssi[1], swarm_rssi[1]);
  expect_the_same("oracle - gps-alignment (dB)", flat_lead, swarm_lead);
}

}  // namespace
}  // namespace acda::studies
