// The decentralised controllers never command NaN, whatever is missing or non-finite in their measurements.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "../support/straight_flight_input.hpp"
#include "acda/control/golden_section_optimizer.hpp"
#include "acda/control/gps_alignment_controller.hpp"
#include "acda/control/learned_controller.hpp"
#include "acda/estimation/raw_gps.hpp"
#include "acda/model/angles.hpp"
#include "acda/require.hpp"

namespace acda::control {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A fitter that keeps its first guess: the controller's plumbing without a solver back-end.
class KeepGuessFitter final : public learning::EnvironmentFitter {
 public:
  explicit KeepGuessFitter(const learning::FitSetup& setup = {}) : EnvironmentFitter(setup, 3, 3) {}
  std::string name() const override { return "keep-guess"; }

 private:
  void fit(std::span<const learning::PreparedSample>, Eigen::Vector3d&,
           learning::FitSummary& summary) override {
    summary.termination = learning::FitTermination::converged;
  }
};

ControllerInput input_at(int k) {
  // No truth: a decentralised controller's input has none (only a TruthfulController is handed it).
  return testing_support::straight_flight_input(k, -40.0);
}

std::unique_ptr<LearnedController> learned(estimation::MeasurementMode mode,
                                           bool keep_learning_with_gps = false,
                                           bool learn_environment = true) {
  LearnedControllerOptions options;
  options.mode_after_learning = mode;
  options.keep_learning_with_gps = keep_learning_with_gps;
  options.learn_environment = learn_environment;
  options.learning_duration_s = 5.0;
  options.probe_amplitude_rad = 0.2;
  return std::make_unique<LearnedController>(options, std::make_unique<KeepGuessFitter>(),
                                             std::make_unique<GoldenSectionOptimizer>());
}

TEST(Controllers, NeverCommandNaNUnderNaNOrMissingMeasurements) {
  auto rssi = learned(estimation::MeasurementMode::kRssi);
  auto fused = learned(estimation::MeasurementMode::kFused);
  GpsAlignmentController alignment;
  for (AntennaController* controller :
       std::initializer_list<AntennaController*>{rssi.get(), fused.get(), &alignment}) {
    controller->reset();
    for (int k = 0; k < 20; ++k) {
      ControllerInput in = input_at(k);
      switch (k % 5) {
        case 1:
          in.own_gps_m = Eigen::Vector2d(kNaN, 0.0);
          break;
        case 2:
          in.remote_gps_m.reset();
          break;
        case 3:
          in.rssi_measured_dbm = kNaN;
          break;
        case 4:
          in.own_gps_m.reset();
          in.remote_gps_m = Eigen::Vector2d(kNaN, kNaN);
          in.rssi_measured_dbm = kNaN;
          break;
        default:
          break;
      }
      const double command = controller->command(in);
      EXPECT_TRUE(std::isfinite(command)) << controller->name() << " step " << k;
    }
  }
  EXPECT_GT(fused->totals().held_steps, 0);
  EXPECT_EQ(fused->trace().size(), 20u);
}

TEST(Controllers, TheOracleAimsAtTheTrueOptimumOneStepOnAndWithoutTheTruthHoldsItsWorldHeading) {
  OracleController oracle(0.3);
  const ControllerInput in = testing_support::straight_flight_input(2, -40.0);
  const TruthView truth = testing_support::straight_flight_truth(2);
  // Both fly +x at 12 m/s: one step on the remote is (76, 5) from (36, 0); gamma = atan2(5, 40) + 0.3.
  const double gamma_next = std::atan2(5.0, 40.0) + 0.3;
  const double rate = oracle.command_with_truth(in, truth);
  EXPECT_NEAR(model::wrap_angle(in.antenna_heading_rad + rate * in.step_s), gamma_next, 1e-12);
  EXPECT_EQ(oracle.command(in), hold_world_heading_rate(in));  // no truth: nothing to aim with
}

TEST(Controllers, LearnedHoldsUntilItHasTwoConsecutiveFixes) {
  auto controller = learned(estimation::MeasurementMode::kFused);
  ControllerInput in = input_at(0);
  in.own_maneuver = {12.0, 0.01};
  EXPECT_DOUBLE_EQ(controller->command(in), -0.12);  // keeps its world heading
  EXPECT_FALSE(controller->trace().back().initialized);
  EXPECT_TRUE(std::isfinite(controller->command(input_at(1))));
  EXPECT_TRUE(controller->trace().back().initialized);
}

TEST(Controllers, KeepLearningWithGpsFeedsTheFitterOnControlStepsWithBothFixes) {
  // Learning phase 5 s: steps 1-4 give samples (step 0 is the first fix). Control steps 5-19: step 10 lacks
  // the remote's GPS, step 12 the own one.
  const auto samples_fed = [](estimation::MeasurementMode mode, bool keep) {
    auto controller = learned(mode, keep);
    for (int k = 0; k < 20; ++k) {
      ControllerInput in = input_at(k);
      if (k == 10)
        in.remote_gps_m.reset();
      if (k == 12)
        in.own_gps_m.reset();
      controller->command(in);
    }
    return controller->fitter().totals().samples;
  };
  EXPECT_EQ(samples_fed(estimation::MeasurementMode::kFused, false), 4);
  EXPECT_EQ(samples_fed(estimation::MeasurementMode::kFused, true), 4 + 13);
  EXPECT_EQ(samples_fed(estimation::MeasurementMode::kRssi, true), 4);  // GPS-denied: nothing to learn from
}

TEST(Controllers, WithoutLearningTheEnvironmentTheFitterIsNeverFedAndItsGuessIsTheModel) {
  auto controller = learned(estimation::MeasurementMode::kFused, true, false);
  const learning::EnvironmentParameters guess = controller->fitter().setup().initial_guess;
  for (int k = 0; k < 20; ++k)
    EXPECT_TRUE(std::isfinite(controller->command(input_at(k))));
  EXPECT_EQ(controller->fitter().totals().samples, 0);
  for (const LearnedControlStep& step : controller->trace())
    EXPECT_EQ(step.parameters.as_vector(), guess.as_vector()) << "step " << step.step;
}

// With lobing, each GPS-denied control step brings the antenna onto its lobe centre (the derived optimum
// predicted for the next step) plus the code's offset (the plant here: the UAV flies straight, so the
// heading moves by rate * dt); with both fixes the policy commands as before.
TEST(Controllers, LobingPointsEitherSideOfTheDerivedOptimumWithoutGps) {
  const auto run = [](estimation::MeasurementMode mode, LobeCode code, std::vector<double>& offsets) {
    LearnedControllerOptions options;
    options.mode_after_learning = mode;
    options.learning_duration_s = 5.0;
    options.lobing = {.amplitude_rad = 0.2, .code = code};
    LearnedController controller(options, std::make_unique<KeepGuessFitter>(),
                                 std::make_unique<GoldenSectionOptimizer>());
    double heading = 0.1;
    for (int k = 0; k < 20; ++k) {
      ControllerInput in = input_at(k);
      in.antenna_heading_rad = heading;
      const double rate = controller.command(in);
      const double next = heading + rate * in.step_s;
      if (k >= 5) {
        EXPECT_LT(std::abs(rate), options.rate_limit_radps) << "step " << k;  // no clamping by the motor
        const LearnedControlStep& step = controller.trace().back();
        if (!std::isnan(step.lobe_centre_rad))
          offsets.push_back(next - step.lobe_centre_rad);
      }
      heading = next;
    }
    return controller.totals().lobed_commands;
  };
  std::vector<double> alternate, pairs, fused;
  EXPECT_EQ(run(estimation::MeasurementMode::kRssi, LobeCode::kAlternate, alternate), 15);
  EXPECT_EQ(run(estimation::MeasurementMode::kRssi, LobeCode::kPairs, pairs), 15);
  ASSERT_EQ(alternate.size(), 15u);
  ASSERT_EQ(pairs.size(), 15u);
  for (std::size_t i = 0; i < alternate.size(); ++i) {
    EXPECT_NEAR(alternate[i], i % 2 == 0 ? 0.2 : -0.2, 1e-12) << i;
    EXPECT_NEAR(pairs[i], i % 4 < 2 ? 0.2 : -0.2, 1e-12) << i;
  }
  EXPECT_EQ(run(estimation::MeasurementMode::kFused, LobeCode::kAlternate, fused), 0);  // both fixes
}

// The opening lobes: the first commands of the learning phase (step 0 is the first fix, held) bring the
// antenna onto the lobe centre plus the code's offset; the policy commands from then on.
TEST(Controllers, OpeningLobesPointEitherSideOfTheDerivedOptimumOnTheFirstLearningCommands) {
  LearnedControllerOptions options;
  options.mode_after_learning = estimation::MeasurementMode::kFused;
  options.learning_duration_s = 5.0;
  options.opening_lobe_steps = 3;
  options.opening_lobe_amplitude_rad = 0.15;
  options.lobing.code = LobeCode::kPairs;  // + + - -
  LearnedController controller(options, std::make_unique<KeepGuessFitter>(),
                               std::make_unique<GoldenSectionOptimizer>());
  std::vector<double> offsets;
  double heading = 0.1;
  for (int k = 0; k < 10; ++k) {
    ControllerInput in = input_at(k);
    in.antenna_heading_rad = heading;
    const double next = heading + controller.command(in) * in.step_s;
    const LearnedControlStep& step = controller.trace().back();
    if (!std::isnan(step.lobe_centre_rad))
      offsets.push_back(next - step.lobe_centre_rad);
    heading = next;
  }
  ASSERT_EQ(offsets.size(), 3u);
  EXPECT_NEAR(offsets[0], 0.15, 1e-12);
  EXPECT_NEAR(offsets[1], 0.15, 1e-12);
  EXPECT_NEAR(offsets[2], -0.15, 1e-12);
  EXPECT_EQ(controller.totals().opening_lobed_commands, 3);
  EXPECT_EQ(controller.totals().lobed_commands, 0);
  for (int k = 4; k < 10; ++k)
    EXPECT_TRUE(std::isnan(controller.trace()[static_cast<std::size_t>(k)].lobe_centre_rad)) << k;
  controller.reset();
  EXPECT_EQ(controller.totals().opening_lobed_commands, 0);

  options.learn_environment = false;  // nothing to learn: no opening lobes
  LearnedController given(options, std::make_unique<KeepGuessFitter>(),
                          std::make_unique<GoldenSectionOptimizer>());
  for (int k = 0; k < 10; ++k)
    given.command(input_at(k));
  EXPECT_EQ(given.totals().opening_lobed_commands, 0);
}

TEST(Controllers, OpeningLobeOptionsAreChecked) {
  LearnedControllerOptions options;
  options.opening_lobe_steps = -1;
  EXPECT_THROW(options.validate(), InvalidArgument);
  options.opening_lobe_steps = 4;
  for (const double amplitude : {-0.1, 1.6, kNaN}) {
    options.opening_lobe_amplitude_rad = amplitude;
    EXPECT_THROW(options.validate(), InvalidArgument) << amplitude;
  }
  options.opening_lobe_amplitude_rad = 0.2;
  EXPECT_NO_THROW(options.validate());
}

// With particle_filter_particles > 0 the learning phase runs on the MPCM-UKF and the control phase on the
// particle filter run beside it from the first fix: the trace's remote estimate is then the filter's, and on
// GPS fixes exactly on the remote's straight path (1 m noise assumed) it stays on that path.
TEST(Controllers, ParticleFilterTracksTheRemoteFromTheControlPhaseOn) {
  LearnedControllerOptions options;
  options.mode_after_learning = estimation::MeasurementMode::kFused;
  options.learning_duration_s = 5.0;
  options.particle_filter_particles = 2000;
  LearnedController controller(options, std::make_unique<KeepGuessFitter>(),
                               std::make_unique<GoldenSectionOptimizer>());
  for (int k = 0; k < 15; ++k) {
    ControllerInput in = input_at(k);
    in.rssi_measured_dbm = NAN;  // GPS only: the path is the truth to check against
    EXPECT_TRUE(std::isfinite(controller.command(in))) << k;
    const bool on_ukf = &controller.tracking_estimator() == &controller.tracker().learning_phase_estimator();
    EXPECT_EQ(on_ukf, k < 5) << k;
    const model::UavState estimate = controller.tracking_estimator().state();
    EXPECT_EQ(controller.trace().back().remote_estimate, estimate) << k;
    if (k >= 5) {
      EXPECT_NEAR(estimate.x(), 40.0 + 12.0 * k, 1.5) << k;
      EXPECT_NEAR(estimate.y(), 5.0, 1.5) << k;
    }
  }
  controller.reset();
  EXPECT_EQ(&controller.tracking_estimator(), &controller.tracker().learning_phase_estimator());

  options.particle_filter_particles = -1;
  EXPECT_THROW(options.validate(), InvalidArgument);
}

// A tracker of the user's own: the raw GPS fix, which estimates no maneuver, so the value function is given
// the remote's mean maneuver. The controller reads it from the first fix on and commands finite rates.
TEST(Controllers, LearnedControllerRunsOnATrackerOfTheUsersOwn) {
  LearnedControllerOptions options;
  options.learning_duration_s = 5.0;
  RemoteTracker tracker([] { return std::make_unique<estimation::RawGpsReference>(); }, {},
                        model::Maneuver{12.0, 0.0});
  LearnedController controller(options, std::make_unique<KeepGuessFitter>(),
                               std::make_unique<GoldenSectionOptimizer>(), std::move(tracker));
  for (int k = 0; k < 10; ++k) {
    const ControllerInput in = input_at(k);
    EXPECT_TRUE(std::isfinite(controller.command(in))) << k;
    EXPECT_EQ(controller.tracking_estimator().name(), "raw gps");
    if (k >= 2) {  // initialised on the second fix; from then on the estimate is the fix itself
      EXPECT_EQ(controller.trace().back().remote_estimate.head<2>(), in.remote_gps_m.value()) << k;
    }
  }
}

// The aim a learned controller sends: its antenna heading less the theta_env it has learned (here the
// fitter's guess), wrapped.
TEST(Controllers, LearnedAimIsTheHeadingLessTheLearnedShift) {
  learning::FitSetup setup;
  setup.initial_guess.environment_shift_rad = 0.25;
  LearnedController controller(LearnedControllerOptions{}, std::make_unique<KeepGuessFitter>(setup),
                               std::make_unique<GoldenSectionOptimizer>());
  EXPECT_DOUBLE_EQ(controller.antenna_aim_rad(0.4), 0.4 - 0.25);
  EXPECT_NEAR(controller.antenna_aim_rad(3.2), model::wrap_angle(3.2 - 0.25), 1e-12);
  EXPECT_TRUE(std::isnan(GpsAlignmentController().antenna_aim_rad(0.4)));
}

// The remote's aim enters the RSSI update only when the option is on and an aim is sent: a remote antenna
// said to point away explains a low RSSI otherwise read as distance, so the estimates part.
TEST(Controllers, ReceivedAimMovesTheRssiOnlyEstimateOnlyWhenUsedAndSent) {
  const auto track = [](bool use, double aim_rad) {
    LearnedControllerOptions options;
    options.mode_after_learning = estimation::MeasurementMode::kRssi;
    options.learning_duration_s = 5.0;
    options.use_remote_antenna_aim = use;
    LearnedController controller(options, std::make_unique<KeepGuessFitter>(),
                                 std::make_unique<GoldenSectionOptimizer>());
    for (int k = 0; k < 9; ++k) {
      ControllerInput in = input_at(k);
      in.rssi_measured_dbm = -60.0;
      in.remote_antenna_aim_rad = aim_rad;
      controller.command(in);
    }
    return controller.tracking_estimator().state();
  };
  const model::UavState paper = track(false, 0.0), away = track(true, 0.0), unsent = track(true, NAN);
  EXPECT_EQ(track(false, 0.0), paper);
  EXPECT_EQ(unsent, paper);
  EXPECT_GT((away - paper).head<2>().norm(), 1.0);
}

TEST(Controllers, GpsAlignmentPointsAtTheRemoteGps) {
  GpsAlignmentController alignment;
  ControllerInput in = input_at(0);
  in.antenna_heading_rad = 0.0;
  in.remote_gps_m = Eigen::Vector2d(10.0, 10.0);
  in.own_gps_m = Eigen::Vector2d(0.0, 0.0);
  in.own_maneuver = {10.0, 0.0};
  EXPECT_NEAR(alignment.command(in), 0.25 * 3.14159265358979323846, 1e-12);
}

TEST(Controllers, NamesSayTheMeasurements) {
  EXPECT_EQ(learned(estimation::MeasurementMode::kRssi)->name(), "learned-rssi");
  EXPECT_EQ(learned(estimation::MeasurementMode::kFused)->name(), "learned-fused");
}

}  // namespace
}  // namespace acda::control
