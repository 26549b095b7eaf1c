// Table II on our defaults over 50 realisations, through the library with the registered solvers (Ceres
// fitter, NLopt LN_BOBYQA, MPCM 3x3, the particle filter after learning): the oracle is the upper limit on
// every seed; the learned controllers against GPS alignment.
#include <gtest/gtest.h>

#include <iostream>

#include "acda/sim/experiment.hpp"
#include "acda/studies/control_settings.hpp"
#include "acda/studies/table2.hpp"

namespace acda::studies {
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

// Table II's ordering for the RSSI-only controller on our defaults (a particle filter of 2000 tracking the
// remote after learning, each UAV's antenna aim sent over the link): 50 realisations -46.26 dBm / 0.207 rad
// against -46.49 / 0.255, paired +0.24 dB; 200: +0.61 +- 0.12; 1000 fresh seeds (5001-6000): +0.72 +- 0.04.
TEST(TableTwo, LearnedRssiOnlyBeatsGpsAlignment) {
  expect_beats_gps_alignment("learned-rssi");
}

// A finding, asserted so that a change which alters it is noticed: with the paper's tracker (the MPCM-UKF,
// the remote antenna taken on its optimum) the RSSI-only controller does NOT beat GPS alignment in mean
// RSSI at 40 m (50 realisations paired -0.76 +- 0.58 dB; 200: -0.66 +- 0.28; 10,000: -0.79 +- 0.04), though
// its median realisation wins (+0.8 dB). About one in nine loses the remote on a close pass: one UAV's
// estimate drifts, its antenna swings off, the RSSI falls at both ends, and the other's estimator, taking
// the remote antenna on its optimum, reads the fall as distance. Each addition alone, 200 paired: the
// particle filter (10^4) -0.20 +- 0.23 (1000 fresh seeds: -0.03 +- 0.10), the sent aim (UKF) -0.49 +- 0.25.
TEST(TableTwo, WithThePapersTrackerLearnedRssiOnlyLosesToGpsAlignment) {
  ControlSettings paper;
  paper.particle_filter_particles = 0;
  paper.remote_antenna = RemoteAntennaPlacement::kOptimum;
  sim::ExperimentOptions options;
  options.realizations = kRealisations;
  const sim::ExperimentResult r = sim::run_experiment(sim::Scenario{}, table2_arms(paper), options);
  EXPECT_LT(r.summaries[r.arm_index("learned-rssi")].rssi_true_dbm.mean,
            r.summaries[r.arm_index("gps-alignment")].rssi_true_dbm.mean);
}

// The defaults' particle filter goes to the controllers that may lack GPS after learning: learned-rssi, and
// learned-fused only when the scenario has GPS-denied windows; the sent aim goes to both.
TEST(TableTwo, TheParticleFilterGoesWhereGpsMayBeMissing) {
  using estimation::MeasurementMode;
  const ControlSettings settings;
  sim::Scenario scenario;
  EXPECT_EQ(learned_options(settings, scenario, 0, MeasurementMode::kRssi).particle_filter_particles,
            settings.particle_filter_particles);
  EXPECT_EQ(learned_options(settings, scenario, 0, MeasurementMode::kFused).particle_filter_particles, 0);
  EXPECT_TRUE(learned_options(settings, scenario, 1, MeasurementMode::kFused).use_remote_antenna_aim);
  scenario.uavs[1].gps.denied_windows = {{20.0, 30.0}};
  for (int uav = 0; uav < sim::kUavCount; ++uav)
    EXPECT_EQ(learned_options(settings, scenario, uav, MeasurementMode::kFused).particle_filter_particles,
              settings.particle_filter_particles);
}

// On a long link it wins by more: UAV 2 starting 1 km ahead instead of 40 m, the remote's bearing moves
// slowly, and the learned RSSI-only controller beats GPS alignment in mean RSSI and in angle error (200
// realisations: paired +1.14 +- 0.04 dB, 0.146 rad against 0.250; with the paper's tracker +1.19 +- 0.04,
// and before the opening lobes of the learning phase +0.46 +- 0.08).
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
}  // namespace acda::studies
