// Table II on our defaults over 50 realisations, through the library with the app's solvers (Ceres fitter,
// NLopt LN_BOBYQA, MPCM 3x3): the oracle is the upper limit on every seed; the learned controllers against
// GPS alignment.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "acda/sim/experiment.hpp"
#include "control_arms.hpp"

namespace acda::app {
namespace {

constexpr int kRealisations = 50;

const sim::ExperimentResult& table_two() {
  static const sim::ExperimentResult result = [] {
    sim::ExperimentOptions options;
    options.realizations = kRealisations;
    sim::ExperimentResult r = sim::run_experiment(sim::Scenario{}, table2_arms(ControlSettings{}), options);
    std::cout << r;
    for (std::size_t a = 1; a < r.arms.size(); ++a) {
      const sim::MeanWithError d = r.paired_rssi_difference(a, 0);
      std::cout << r.arms[a] << " - oracle: " << d.mean << " +- " << d.standard_error << " dB\n";
    }
    return r;
  }();
  return result;
}

std::size_t arm_index(const sim::ExperimentResult& result, const std::string& name) {
  return static_cast<std::size_t>(std::find(result.arms.begin(), result.arms.end(), name) -
                                  result.arms.begin());
}
std::size_t arm(const std::string& name) {
  return arm_index(table_two(), name);
}

TEST(TableTwo, OracleHasTheLargestRssiOnEverySeed) {
  const sim::ExperimentResult& r = table_two();
  for (std::size_t a = 1; a < r.arms.size(); ++a)
    for (std::size_t s = 0; s < r.seeds.size(); ++s)
      EXPECT_GE(r.metrics[0][s].rssi_true_mean_dbm, r.metrics[a][s].rssi_true_mean_dbm)
          << r.arms[a] << ", seed " << r.seeds[s];
}

void expect_beats_gps_alignment(const std::string& learned) {
  const sim::ArmSummary& mine = table_two().summaries[arm(learned)];
  const sim::ArmSummary& gps = table_two().summaries[arm("gps-alignment")];
  EXPECT_GT(mine.rssi_true_dbm.mean, gps.rssi_true_dbm.mean);
  EXPECT_LT(mine.antenna_error_both_rad.mean, gps.antenna_error_both_rad.mean);
}

TEST(TableTwo, LearnedFusionBeatsGpsAlignment) {
  expect_beats_gps_alignment("learned-fused");
}

// A finding, asserted so that a change which alters it is noticed (issue 5 stays open on it): on our
// defaults the RSSI-only controller does NOT beat GPS alignment (50 realisations, Ceres, lobing: -47.94 dBm /
// 0.263 rad against -46.49 dBm / 0.255 rad, paired -1.44 +- 0.73 dB; over 200 -2.03 +- 0.42). The sequential
// lobing (control/lobing.hpp) gains 1.76 +- 0.44 dB (200 paired); what follows was measured before it,
// without lobing (-50.1 dBm / 0.34 rad, paired -3.6 +- 1.0 dB). Measured causes (issue 5):
// - Not the learning: with the true environment parameters it is no better (-50.6 dBm).
// - Not the separation up to 100 m: starting 20 m or 100 m apart instead of 40 m loses as much (-3.8 dB
//   both; at 1 km it wins, see the next test); nor the RSSI noise (0.5 dB: -3.0 dB).
// - The GPS-denied window: 30 s (15 s of learning, then no GPS) of a remote flying unknown 2-s maneuvers at
//   10-15 m/s. In closed loop the antenna points at the estimate, where the pattern is flat (dAF/da = 0), so
//   the RSSI says almost nothing of the bearing: the MPCM-UKF with RSSI does as well as with no measurement
//   at all (-50.0 dBm both), its bearing error 0.2 rad 5 s after the cut. (Table I's RSSI-only row, with the
//   oracle's antennas, has 0.12 rad: there the pointing carries the truth.) A particle filter (1000
//   particles) in place of the MPCM-UKF after the cut gains 2 dB and still loses (-1.6 +- 0.7 dB); with a
//   +-0.3 rad conical scan of the antenna, -0.8 +- 0.5 dB.
//   RSSI-only wins only when the window is shorter (15 s: +0.4 +- 0.3 dB) or the remote nearly hovers
//   (speeds U[1, 1.5] m/s: +0.3 +- 0.2 dB; U[2, 3] m/s still loses), neither of which the paper states.
// When a change makes RSSI-only win, replace this by expect_beats_gps_alignment("learned-rssi").
TEST(TableTwo, LearnedRssiOnlyLosesToGpsAlignmentOnOurDefaults) {
  const sim::ArmSummary& rssi_only = table_two().summaries[arm("learned-rssi")];
  const sim::ArmSummary& gps = table_two().summaries[arm("gps-alignment")];
  EXPECT_LT(rssi_only.rssi_true_dbm.mean, gps.rssi_true_dbm.mean);
}

// On a long link it wins: UAV 2 starting 1 km ahead instead of 40 m, the remote's bearing moves slowly, and
// the learned RSSI-only controller beats GPS alignment in mean RSSI and in angle error (50 realisations:
// -63.24 dBm / 0.176 rad against -63.90 / 0.250, paired +0.65 +- 0.17 dB; 200: +0.65 +- 0.08; without lobing
// +0.74 +- 0.09, with fixed 0.2-rad lobes +0.13 +- 0.07: the lobes shrink with the bearing's uncertainty).
TEST(TableTwo, LearnedRssiOnlyBeatsGpsAlignmentOnAOneKilometreLink) {
  sim::Scenario scenario;
  scenario.uavs[1].initial_state[0] = 1000.0;
  sim::ExperimentOptions options;
  options.realizations = kRealisations;
  const sim::ExperimentResult r = sim::run_experiment(scenario, table2_arms(ControlSettings{}), options);
  const sim::ArmSummary &rssi_only = r.summaries[arm_index(r, "learned-rssi")],
                        &gps = r.summaries[arm_index(r, "gps-alignment")];
  EXPECT_GT(rssi_only.rssi_true_dbm.mean, gps.rssi_true_dbm.mean);
  EXPECT_LT(rssi_only.antenna_error_both_rad.mean, gps.antenna_error_both_rad.mean);
}

}  // namespace
}  // namespace acda::app
