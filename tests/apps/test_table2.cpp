// Table II on our defaults over 50 realisations, through the library with the app's solvers (Ceres fitter,
// NLopt LN_BOBYQA, MPCM 3x3): the oracle is the upper limit on every seed; the learned controllers against
// GPS alignment.
#include <gtest/gtest.h>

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

std::size_t arm(const std::string& name) {
  const auto& arms = table_two().arms;
  return static_cast<std::size_t>(std::find(arms.begin(), arms.end(), name) - arms.begin());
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
// defaults the RSSI-only controller does NOT beat GPS alignment (50 realisations, Ceres: -50.0 dBm / 0.34 rad
// against -46.5 dBm / 0.26 rad). With the true environment parameters in place of the learned ones it is no
// better (-50.6 dBm): the cause is the GPS-denied remote estimate, not the learning. Our UAVs fly apart (40 m
// at t = 0, about 250 m when GPS is cut at 15 s); there one RSSI value with 2 dB noise fixes the range to
// +-60 m and says next to nothing of the bearing, so the RSSI-only MPCM-UKF drifts by tens of metres a step.
// When a change makes RSSI-only win, replace this by expect_beats_gps_alignment("learned-rssi").
TEST(TableTwo, LearnedRssiOnlyLosesToGpsAlignmentOnOurDefaults) {
  const sim::ArmSummary& rssi_only = table_two().summaries[arm("learned-rssi")];
  const sim::ArmSummary& gps = table_two().summaries[arm("gps-alignment")];
  EXPECT_LT(rssi_only.rssi_true_dbm.mean, gps.rssi_true_dbm.mean);
}

}  // namespace
}  // namespace acda::app
