#include "acda/sim/simulator.hpp"

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../support/rejected_field.hpp"
#include "acda/error.hpp"
#include "acda/model/angles.hpp"

namespace acda::sim {
namespace {

Realization run(const Scenario& scenario, std::uint64_t seed, control::AntennaController& a,
                control::AntennaController& b) {
  return simulate(scenario, seed, {&a, &b});
}

TEST(Simulator, SameSeedGivesTheSameRealisationBitForBit) {
  Scenario scenario;
  control::OracleController a(0.3), b(-0.2);
  const Realization first = run(scenario, 42, a, b);
  const Realization second = run(scenario, 42, a, b);
  ASSERT_EQ(first.steps.size(), 45u);
  for (std::size_t k = 0; k < first.steps.size(); ++k) {
    for (int i = 0; i < kUavCount; ++i) {
      EXPECT_EQ(first.steps[k].true_state[i], second.steps[k].true_state[i]);
      EXPECT_EQ(first.steps[k].antenna_heading_rad[i], second.steps[k].antenna_heading_rad[i]);
      EXPECT_EQ(first.steps[k].rssi_measured_dbm[i], second.steps[k].rssi_measured_dbm[i]);
    }
  }
  const Realization other = run(scenario, 43, a, b);
  EXPECT_NE(first.steps.back().true_state[0], other.steps.back().true_state[0]);
}

/// A process of the user's own: straight flight at 20 m/s throughout.
class StraightAt20 final : public model::ManeuverProcess {
 public:
  std::string name() const override { return "straight-20"; }
  model::ManeuverSchedule sample(const model::MobilityModel&, int steps, double, Rng&) const override {
    model::ManeuverSchedule schedule;
    schedule.maneuvers.assign(static_cast<std::size_t>(steps), model::Maneuver{20.0, 0.0});
    schedule.switched.assign(static_cast<std::size_t>(steps), 0);
    return schedule;
  }
};

TEST(Simulator, EachUavFliesItsOwnManeuverProcess) {
  Scenario scenario;
  scenario.uavs[1].maneuver_process = std::make_shared<const StraightAt20>();
  control::OracleController a(0.3), b(-0.2);
  const Realization flight = run(scenario, 42, a, b);
  for (std::size_t k = 0; k < flight.steps.size(); ++k) {
    // UAV 2 from (40, 0) heading +x, 20 m a step; UAV 1 keeps the paper's random switching.
    EXPECT_DOUBLE_EQ(flight.steps[k].true_state[1].x(), 40.0 + 20.0 * static_cast<double>(k)) << k;
    EXPECT_EQ(flight.steps[k].true_state[1].y(), 0.0) << k;
    EXPECT_EQ(flight.steps[k].maneuver[1].speed_mps, 20.0) << k;
  }
  Scenario paper;
  const Realization reference = run(paper, 42, a, b);
  for (std::size_t k = 0; k < flight.steps.size(); ++k)
    EXPECT_EQ(flight.steps[k].true_state[0], reference.steps[k].true_state[0]) << k;  // its own stream
}

TEST(Simulator, ControllersOnTheSameSeedSeeTheSameFlightAndNoise) {
  Scenario scenario;
  control::OracleController a(0.3), b(-0.2);
  control::HoldHeadingController hold_a, hold_b;
  const Realization oracle = run(scenario, 5, a, b);
  const Realization hold = run(scenario, 5, hold_a, hold_b);
  for (std::size_t k = 0; k < oracle.steps.size(); ++k) {
    const StepRecord& o = oracle.steps[k];
    const StepRecord& h = hold.steps[k];
    for (int i = 0; i < kUavCount; ++i) {
      EXPECT_EQ(o.true_state[i], h.true_state[i]);
      EXPECT_EQ(o.gps_m[i].has_value(), h.gps_m[i].has_value());
      if (o.gps_m[i]) {
        EXPECT_EQ(*o.gps_m[i], *h.gps_m[i]);
      }
      // The RSSI noise draws are paired: measured minus true is the same noise sample.
      EXPECT_NEAR(o.rssi_measured_dbm[i] - o.rssi_true_dbm, h.rssi_measured_dbm[i] - h.rssi_true_dbm, 1e-9);
    }
  }
}

TEST(Simulator, OracleKeepsBothAntennasOnTheirOptimalHeadings) {
  Scenario scenario;
  control::OracleController a(0.3), b(-0.2);
  control::HoldHeadingController hold_a, hold_b;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const Realization oracle = run(scenario, seed, a, b);
    const Realization hold = run(scenario, seed, hold_a, hold_b);
    // Step 0 starts from the configured headings; from step 1 on the oracle is on gamma unless the motor
    // saturated.
    for (std::size_t k = 1; k < oracle.steps.size(); ++k) {
      const StepRecord& o = oracle.steps[k];
      for (int i = 0; i < kUavCount; ++i) {
        const bool saturated =
            std::abs(oracle.steps[k - 1].control_rate_radps[i]) >= scenario.uavs[i].antenna_max_rate_radps;
        if (!saturated) {
          EXPECT_NEAR(model::angle_difference(o.antenna_heading_rad[i], o.optimal_heading_rad[i]), 0.0, 1e-9);
        }
      }
      EXPECT_GE(o.rssi_true_dbm, hold.steps[k].rssi_true_dbm - 1e-9);
    }
  }
}

// Sends its antenna heading plus a fixed offset as its aim, and keeps the aims it receives.
class AimRecorder final : public control::AntennaController {
 public:
  explicit AimRecorder(double offset_rad) : offset_rad_(offset_rad) {}
  std::string name() const override { return "aim recorder"; }
  double command(const control::ControllerInput& input) override {
    received.push_back(input.remote_antenna_aim_rad);
    ++commands_;
    return 0.1 * offset_rad_;
  }
  double antenna_aim_rad(double antenna_heading_rad) const override {
    return antenna_heading_rad + offset_rad_ + 1e-3 * commands_;  // changes once this UAV has commanded
  }
  std::vector<double> received;

 private:
  double offset_rad_;
  int commands_ = 0;
};

// The link carries each UAV's aim of this step to the other, both taken before either commands: UAV 2's aim
// at step k is its antenna heading of step k with k commands behind it, though UAV 1 commands first.
TEST(Simulator, EachUavReceivesTheOthersAimOfTheSameStep) {
  Scenario scenario;
  AimRecorder a(0.5), b(-0.25);
  const Realization r = run(scenario, 7, a, b);
  ASSERT_EQ(a.received.size(), r.steps.size());
  for (std::size_t k = 0; k < r.steps.size(); ++k) {
    EXPECT_DOUBLE_EQ(a.received[k], r.steps[k].antenna_heading_rad[1] - 0.25 + 1e-3 * k) << k;
    EXPECT_DOUBLE_EQ(b.received[k], r.steps[k].antenna_heading_rad[0] + 0.5 + 1e-3 * k) << k;
  }
  control::HoldHeadingController hold;  // sends nothing
  AimRecorder c(0.5);
  run(scenario, 7, hold, c);
  for (const double aim : c.received)
    EXPECT_TRUE(std::isnan(aim));
}

TEST(Simulator, TheMotorLimitIsRespected) {
  Scenario scenario;
  scenario.uavs[0].antenna_initial_heading_rad =
      3.0;  // far from gamma: the oracle asks for more than the motor gives
  control::OracleController a(0.3), b(-0.2);
  const Realization r = run(scenario, 1, a, b);
  EXPECT_DOUBLE_EQ(std::abs(r.steps[0].control_rate_radps[0]), scenario.uavs[0].antenna_max_rate_radps);
  for (const StepRecord& s : r.steps)
    for (int i = 0; i < kUavCount; ++i)
      EXPECT_LE(std::abs(s.control_rate_radps[i]), scenario.uavs[i].antenna_max_rate_radps);
}

TEST(Simulator, GpsIsMissingInsideDeniedWindowsOnly) {
  Scenario scenario;
  scenario.uavs[1].gps.denied_windows = {{10.0, 20.0}};
  control::HoldHeadingController a, b;
  const Realization r = run(scenario, 3, a, b);
  for (const StepRecord& s : r.steps) {
    EXPECT_TRUE(s.gps_m[0].has_value());
    EXPECT_EQ(s.gps_m[1].has_value(), s.time_s < 10.0 || s.time_s >= 20.0);
  }
}

TEST(Scenario, DefaultIsValidAndHasThePaperValues) {
  Scenario scenario;
  EXPECT_NO_THROW(scenario.validate());
  EXPECT_EQ(scenario.step_count(), 45);
  EXPECT_DOUBLE_EQ((scenario.uavs[1].initial_state - scenario.uavs[0].initial_state).head<2>().norm(), 40.0);
  EXPECT_DOUBLE_EQ(scenario.uavs[0].antenna.environment_shift_rad, 0.3);
  EXPECT_DOUBLE_EQ(scenario.uavs[1].antenna.environment_shift_rad, -0.2);
}

TEST(Scenario, RejectsOutOfRangeValuesNamingTheField) {
  struct Case {
    std::function<void(Scenario&)> spoil;
    std::string field;
  };
  const std::vector<Case> cases = {
      {[](Scenario& s) { s.step_s = 0.0; }, "step_s"},
      {[](Scenario& s) { s.uavs[1].mobility.speed_min_mps = -3.0; }, "uav2.mobility.speed_min_mps"},
      {[](Scenario& s) { s.uavs[0].mobility.switch_rate_per_s = 2.0; }, "uav1.mobility.switch_rate_per_s"},
      {[](Scenario& s) { s.rssi_noise_std_db = 0.0; }, "rssi_noise_std_db"},
      {[](Scenario& s) { s.uavs[0].gps.noise_std_m = -1.0; }, "uav1.gps.noise_std_m"},
      {[](Scenario& s) { s.uavs[0].initial_state[2] = std::nan(""); }, "uav1.initial_state[2]"},
      {[](Scenario& s) { s.uavs[1].maneuver_process = nullptr; }, "uav2.mobility.process"},
      // Physically absurd magnitudes (acda/parameter_ranges.hpp).
      {[](Scenario& s) { s.link.tx_power_dbm = 1e308; }, "link.tx_power_dbm"},
      {[](Scenario& s) { s.uavs[0].initial_state[0] = 1e308; }, "uav1.initial_state[0]"},
      {[](Scenario& s) { s.uavs[1].initial_state[2] = 1e20; }, "uav2.initial_state[2]"},
      {[](Scenario& s) { s.uavs[1].antenna_initial_heading_rad = 1e20; }, "uav2.antenna_initial_heading_rad"},
      {[](Scenario& s) { s.uavs[0].antenna_max_rate_radps = 1e6; }, "uav1.antenna_max_rate_radps"},
      {[](Scenario& s) { s.uavs[1].antenna.pattern.element_count = 1000000000; },
       "uav2.antenna.element_count"},
      {[](Scenario& s) { s.duration_s = 1e8; }, "duration_s"},
      {[](Scenario& s) { s.rssi_noise_std_db = 1e308; }, "rssi_noise_std_db"},
  };
  for (const Case& c : cases) {
    Scenario scenario;
    c.spoil(scenario);
    EXPECT_EQ(testing_support::rejected_field([&] { scenario.validate(); }), c.field);
  }
}

TEST(Scenario, TheEndsOfEveryRangeAreValid) {
  Scenario scenario;
  scenario.link.tx_power_dbm = 60.0;
  scenario.uavs[0].initial_state = model::UavState(-1e5, 1e5, -4.0 * model::kPi);
  scenario.uavs[1].antenna_initial_heading_rad = 4.0 * model::kPi;
  scenario.uavs[1].antenna.pattern.element_count = 256;
  scenario.uavs[0].mobility.speed_max_mps = 300.0;
  EXPECT_NO_THROW(scenario.validate());
}

/// A process whose speed overflows the position: 1e308 m/s, past any range (a user's process is not checked).
class Overflowing final : public model::ManeuverProcess {
 public:
  std::string name() const override { return "overflowing"; }
  model::ManeuverSchedule sample(const model::MobilityModel&, int steps, double, Rng&) const override {
    model::ManeuverSchedule schedule;
    schedule.maneuvers.assign(static_cast<std::size_t>(steps), model::Maneuver{1e308, 0.0});
    schedule.switched.assign(static_cast<std::size_t>(steps), 0);
    return schedule;
  }
};

// A non-finite truth is an error naming the step and the quantity where it first appears, not a NaN passed on
// to every output: at step 1 UAV 2 is 1e308 m away, so 4 pi d overflows and the Friis term is -inf.
TEST(Simulator, ANonFiniteQuantityThrowsNamingTheStepAndTheQuantity) {
  Scenario scenario;
  scenario.uavs[1].maneuver_process = std::make_shared<const Overflowing>();
  control::OracleController a(0.3), b(-0.2);
  try {
    run(scenario, 42, a, b);
    FAIL() << "no NonFiniteResult";
  } catch (const NonFiniteResult& e) {
    EXPECT_EQ(e.where(), "step 1 (t = 1 s)");
    EXPECT_EQ(e.quantity(), "rssi_true_dbm");
    EXPECT_EQ(std::string(e.what()), "step 1 (t = 1 s): rssi_true_dbm = -inf: not a finite number");
  }
}

}  // namespace
}  // namespace acda::sim
