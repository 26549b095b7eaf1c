// The presets of the learned controllers' settings, and the options built from them and the scenario: the
// step length, the motor limit and the remote's mobility come from the scenario alone.
#include <gtest/gtest.h>

#include "acda/studies/control_settings.hpp"

namespace acda::studies {
namespace {

using estimation::MeasurementMode;

TEST(ControlPresets, TheRecommendedPresetIsTheDefault) {
  const ControlSettings recommended = control_preset(ControlPreset::kRecommended);
  const ControlSettings defaults;
  EXPECT_EQ(recommended.preset, ControlPreset::kRecommended);
  EXPECT_EQ(recommended.fitter, defaults.fitter);
  EXPECT_EQ(recommended.particle_filter_particles, defaults.particle_filter_particles);
  EXPECT_EQ(recommended.covariance_mixing, estimation::CovarianceMixing::kMomentMatched);
}

TEST(ControlPresets, ThePapersPresetIsItsMethodAsPrinted) {
  const ControlSettings paper = control_preset(ControlPreset::kPaper);
  EXPECT_EQ(paper.preset, ControlPreset::kPaper);
  EXPECT_EQ(paper.fitter, "newton");                                         // three samples (III-A2)
  EXPECT_EQ(paper.window_policy, control::WindowPolicy::kHeld);              // eq. (25), u held
  EXPECT_EQ(paper.covariance_mixing, estimation::CovarianceMixing::kPaper);  // eq. (24)
  EXPECT_EQ(paper.branch_weighting, estimation::BranchWeighting::kPrior);    // Theorem 1
  EXPECT_EQ(paper.control_phase_fit, ControlPhaseFit::kFrozen);
  EXPECT_EQ(paper.remote_antenna, RemoteAntennaPlacement::kOptimum);
  EXPECT_EQ(paper.particle_filter_particles, 0);
  EXPECT_EQ(paper.opening_lobe_steps, 0);
  EXPECT_EQ(paper.lobe_amplitude_rad, 0.0);
  EXPECT_EQ(paper.search_spread_sigmas, 0.0);
  EXPECT_EQ(paper.gain_min_prior_sd_db, 0.0);
  const control::LearnedControllerOptions options =
      learned_options(paper, sim::Scenario{}, 0, MeasurementMode::kRssi);
  EXPECT_EQ(options.particle_filter_particles, 0);
  EXPECT_FALSE(options.use_remote_antenna_aim);
  EXPECT_FALSE(options.keep_learning_with_gps);
  EXPECT_EQ(options.remote_estimator.covariance_mixing, estimation::CovarianceMixing::kPaper);
}

TEST(ControlPresets, BothPresetsAreValidForTheDefaultScenario) {
  for (const ControlPreset preset : {ControlPreset::kRecommended, ControlPreset::kPaper})
    EXPECT_NO_THROW(control_preset(preset).validate(sim::Scenario{})) << choice_text(preset);
}

TEST(ControlPresets, TheStepTheMotorLimitAndTheRemotesMobilityComeFromTheScenarioAlone) {
  sim::Scenario scenario;
  scenario.step_s = 0.5;
  scenario.uavs[0].antenna_max_rate_radps = 1.0;
  scenario.uavs[1].antenna_max_rate_radps = 2.0;
  scenario.uavs[1].mobility.speed_min_mps = 20.0;  // the remote of UAV 1 flies faster than the default
  scenario.uavs[1].mobility.speed_max_mps = 30.0;
  scenario.uavs[1].gps.noise_std_m = 3.0;
  for (const ControlPreset preset : {ControlPreset::kRecommended, ControlPreset::kPaper})
    for (const MeasurementMode mode : {MeasurementMode::kRssi, MeasurementMode::kFused}) {
      const control::LearnedControllerOptions options =
          learned_options(control_preset(preset), scenario, 0, mode);
      EXPECT_EQ(options.value.window.step_s, 0.5);
      EXPECT_EQ(options.remote_estimator.step_s, 0.5);
      EXPECT_EQ(options.local_filter.step_s, 0.5);
      EXPECT_EQ(options.rate_limit_radps, 1.0);  // UAV 1's own motor, not the remote's
      EXPECT_EQ(options.value.motor_limit_radps, 1.0);
      EXPECT_EQ(options.remote_estimator.mobility.speed_min_mps, 20.0);
      EXPECT_EQ(options.remote_estimator.mobility.speed_max_mps, 30.0);
      EXPECT_EQ(options.remote_estimator.gps_noise_std_m, 3.0);
    }
}

}  // namespace
}  // namespace acda::studies
