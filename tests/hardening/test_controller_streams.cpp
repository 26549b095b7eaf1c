// Bad inputs through every controller (issue 7): NaN and Inf values, GPS jumps of 5 km, RSSI outliers of
// +-50 dB, duplicated and out-of-order timestamps (ControllerInput::time_s, the one API here that takes
// time). No controller may command a non-finite rate; what it refused is counted.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "../support/straight_flight_input.hpp"
#include "acda/control/antenna_controller.hpp"
#include "acda/control/golden_section_optimizer.hpp"
#include "acda/control/gps_alignment_controller.hpp"
#include "acda/control/learned_controller.hpp"
#include "acda/solvers/newton/newton_fitter.hpp"

namespace acda::control {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// A clean input of two UAVs flying +x, 40 m apart.
ControllerInput input_at(int k) {
  return testing_support::straight_flight_input(k, -45.0);
}

/// The bad inputs, one per step from step 8 on: each case once.
ControllerInput bad_input_at(int k) {
  ControllerInput in = input_at(k);
  switch (k) {
    case 8:
      in.remote_gps_m->x() = kNan;
      break;
    case 9:
      in.own_gps_m->y() = kInf;
      break;
    case 10:
      *in.remote_gps_m += Eigen::Vector2d(5000.0, 0.0);
      break;
    case 11:
      in.rssi_measured_dbm += 50.0;
      break;
    case 12:
      in.rssi_measured_dbm -= 50.0;
      break;
    case 13:
      in.rssi_measured_dbm = kNan;
      break;
    // Last: a held step does not advance the learned controller's filters (which then lag a step).
    case 28:
      in.antenna_heading_rad = kNan;
      break;
    default:
      break;
  }
  return in;
}

/// The truth of step k, for the oracle; NaN at step 29.
TruthView bad_truth_at(int k) {
  TruthView truth = testing_support::straight_flight_truth(k);
  if (k == 29)
    truth.own_state[0] = kNan;
  return truth;
}

/// The command of `controller` at step k of the bad stream, with the truth for a reference controller.
double bad_command(AntennaController& controller, int k) {
  if (auto* truthful = dynamic_cast<TruthfulController*>(&controller))
    return truthful->command_with_truth(bad_input_at(k), bad_truth_at(k));
  return controller.command(bad_input_at(k));
}

std::unique_ptr<LearnedController> learned(estimation::MeasurementMode mode) {
  LearnedControllerOptions options;
  options.mode_after_learning = mode;
  options.learning_duration_s = 10.0;
  return std::make_unique<LearnedController>(options, std::make_unique<solvers::newton::NewtonFitter>(),
                                             std::make_unique<GoldenSectionOptimizer>());
}

TEST(ControllerStreams, NoControllerCommandsANonFiniteRate) {
  GpsAlignmentController gps;
  OracleController oracle(0.3);
  auto fused = learned(estimation::MeasurementMode::kFused);
  auto rssi = learned(estimation::MeasurementMode::kRssi);
  for (AntennaController* controller :
       std::vector<AntennaController*>{&gps, &oracle, fused.get(), rssi.get()}) {
    controller->reset();
    for (int k = 0; k < 30; ++k)
      EXPECT_TRUE(std::isfinite(bad_command(*controller, k))) << controller->name() << " step " << k;
  }
  EXPECT_EQ(oracle.non_finite_inputs(), 2);  // the NaN antenna heading and the NaN truth
  for (const LearnedController* c : {fused.get(), rssi.get()})
    for (const LearnedControlStep& step : c->trace()) {
      EXPECT_TRUE(step.local_estimate.allFinite()) << c->name() << " step " << step.step;
      EXPECT_TRUE(step.remote_estimate.allFinite()) << c->name() << " step " << step.step;
      EXPECT_TRUE(step.parameters.as_vector().allFinite()) << c->name() << " step " << step.step;
    }
}

/// The default tracker's MPCM-UKF.
const estimation::RandomSwitchingEstimator& ukf_of(const LearnedController& controller) {
  return dynamic_cast<const estimation::RandomSwitchingEstimator&>(
      controller.tracker().learning_phase_estimator());
}

TEST(ControllerStreams, LearnedControllerGatesTheGpsJumpOfItsRemoteEstimate) {
  auto fused = learned(estimation::MeasurementMode::kFused);
  fused->reset();
  for (int k = 0; k < 30; ++k)
    fused->command(bad_input_at(k));
  // Step 10's remote fix 5 km off: gated in the learning phase's GPS update, never the estimate.
  EXPECT_GE(ukf_of(*fused).summary().ukf.gated_measurements, 1);
  for (const LearnedControlStep& step : fused->trace()) {
    if (step.initialized && step.step < 28) {
      EXPECT_LT((step.remote_estimate.head<2>() - input_at(step.step).remote_gps_m.value()).norm(), 20.0)
          << "step " << step.step;
    }
  }
}

TEST(ControllerStreams, DuplicatedAndOutOfOrderTimesAreHeldAndCounted) {
  auto fused = learned(estimation::MeasurementMode::kFused);
  fused->reset();
  const std::vector<int> times = {0, 1, 2, 3, 3, 4, 5, 2, 6, 7, 7, 8};  // 3 stale: a 3, the 2, a 7
  for (int t : times)
    EXPECT_TRUE(std::isfinite(fused->command(input_at(t))));
  EXPECT_EQ(fused->totals().stale_inputs, 3);
  // The filters advanced once per accepted time: 9 accepted inputs, the first two initialise them.
  EXPECT_EQ(ukf_of(*fused).summary().steps, 9 - 2);
}

}  // namespace
}  // namespace acda::control
