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
  return table_two().arm_index(name);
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

// Issue 5's goal: learned fusion within 1 dB of the oracle in mean RSSI, paired realisation by realisation,
// by more than three standard errors (50 realisations: -0.76 +- 0.03 dB; 10,000: -0.83 +- 0.00; without the
// opening lobes of the learning phase -0.99 +- 0.08 and -1.12 +- 0.01).
TEST(TableTwo, LearnedFusionIsWithinOneDecibelOfTheOracle) {
  const sim::MeanWithError d = table_two().paired_rssi_difference(arm("learned-fused"), arm("oracle"));
  EXPECT_GT(d.mean - 3.0 * d.standard_error, -1.0) << d.mean << " +- " << d.standard_error;
}

// The RSSI-only controller's angle error is below GPS alignment's (50 realisations: 0.237 against 0.255 rad),
// though its mean RSSI is not above it (the next test).
TEST(TableTwo, LearnedRssiOnlyHasTheSmallerAngleError) {
  EXPECT_LT(table_two().summaries[arm("learned-rssi")].antenna_error_both_rad.mean,
            table_two().summaries[arm("gps-alignment")].antenna_error_both_rad.mean);
}

// A finding, asserted so that a change which alters it is noticed (issue 5 stays open on it): on our
// defaults the RSSI-only controller does NOT beat GPS alignment in mean RSSI (50 realisations: -47.25 dBm /
// 0.237 rad against -46.49 dBm / 0.255 rad, paired -0.76 +- 0.58 dB; over 200 -0.66 +- 0.28, over 10,000
// -0.79 +- 0.04; before the opening lobes of the learning phase -1.16, -0.96 and -1.30). The figures below
// were measured before the opening lobes. The median realisation wins (+0.5 dB);
// about one in seven loses the remote after GPS is cut and then lies 10-25 dB below: a close pass, or the
// RSSI model off by 1.4-1.7 dB rms at the cut (mostly the remote antenna's pointing loss, which the estimator
// takes for distance). Measured, 200 paired:
// - What our additions gain: the lobing (control/lobing.hpp) 2.7 dB (-3.62 +- 0.52 without), of which its
//   lobes centred on the optimum predicted for the next step 0.6 dB; the rollout window policy 0.35 dB; the
//   remote estimator kept across the end of learning 0.1 dB.
// - Not the learning alone: with the true environment parameters -0.27 +- 0.31 dB (angle error 0.197 rad).
// - Not the RSSI noise alone: at 0.5 dB (before the rollout and the lobe centring) -0.37 +- 0.36 dB, 11 % of
//   the realisations still losing the remote.
// - The separation, i.e. how fast the remote's bearing moves: 100 m -0.58 +- 0.22 dB, 200 m -0.22 +- 0.17,
//   400 m +0.17 +- 0.10, 1 km +0.46 +- 0.08 (the next test).
// - Before the lobing (the paper's policy), the MPCM-UKF with RSSI did as well as with no measurement at all:
//   the antenna points at the estimate, where the pattern is flat (dAF/da = 0); a particle filter in its
//   place gained 2 dB and still lost; RSSI-only won only with a 15-s GPS-denied window or a remote that
//   nearly hovers, neither of which the paper states.
// When a change makes RSSI-only win, replace this by expect_beats_gps_alignment("learned-rssi").
TEST(TableTwo, LearnedRssiOnlyLosesToGpsAlignmentOnOurDefaults) {
  const sim::ArmSummary& rssi_only = table_two().summaries[arm("learned-rssi")];
  const sim::ArmSummary& gps = table_two().summaries[arm("gps-alignment")];
  EXPECT_LT(rssi_only.rssi_true_dbm.mean, gps.rssi_true_dbm.mean);
}

// On a long link it wins: UAV 2 starting 1 km ahead instead of 40 m, the remote's bearing moves slowly, and
// the learned RSSI-only controller beats GPS alignment in mean RSSI and in angle error (50 realisations:
// -62.69 dBm / 0.138 rad against -63.90 / 0.250, paired +1.21 +- 0.07 dB; 200: +1.19 +- 0.04; before the
// opening lobes of the learning phase +0.36 +- 0.17 and +0.46 +- 0.08).
TEST(TableTwo, LearnedRssiOnlyBeatsGpsAlignmentOnAOneKilometreLink) {
  sim::Scenario scenario;
  scenario.uavs[1].initial_state[0] = 1000.0;
  sim::ExperimentOptions options;
  options.realizations = kRealisations;
  const sim::ExperimentResult r = sim::run_experiment(scenario, table2_arms(ControlSettings{}), options);
  const sim::ArmSummary &rssi_only = r.summaries[r.arm_index("learned-rssi")],
                        &gps = r.summaries[r.arm_index("gps-alignment")];
  EXPECT_GT(rssi_only.rssi_true_dbm.mean, gps.rssi_true_dbm.mean);
  EXPECT_LT(rssi_only.antenna_error_both_rad.mean, gps.antenna_error_both_rad.mean);
}

}  // namespace
}  // namespace acda::app
