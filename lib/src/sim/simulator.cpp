#include "acda/sim/simulator.hpp"

#include <array>
#include <cmath>
#include <limits>

#include <boost/random/normal_distribution.hpp>

#include "acda/model/angles.hpp"
#include "acda/require.hpp"

namespace acda::sim {

namespace {

Rng stream(std::uint64_t seed, RandomStream purpose) {
  return make_stream(seed, static_cast<std::uint64_t>(purpose));
}

// Every quantity of step k is finite, named as in a trajectory's columns ("uav2_x_m", "rssi_true_dbm"): a
// model driven out of its range would otherwise write inf or NaN into every output. The UAVs' own state is
// checked before what is derived from both (gamma, GPS, RSSI, rates), so the first name is the cause. Throws
// NonFiniteResult.
void require_finite_step(const StepRecord& record, int k) {
  const auto require = [&](const std::string& quantity, double value) {
    if (!std::isfinite(value))  // the message is built only then: this runs on every step
      throw NonFiniteResult("step " + std::to_string(k) + " (t = " + to_text(record.time_s) + " s)", quantity,
                            to_text(value));
  };
  const auto check = [&](std::size_t uav, const char* quantity, double value) {
    if (!std::isfinite(value))
      require(uav_key(static_cast<int>(uav)) + "_" + quantity, value);
  };
  for (std::size_t i = 0; i < kUavCount; ++i) {
    check(i, "x_m", record.true_state[i][model::kStateX]);
    check(i, "y_m", record.true_state[i][model::kStateY]);
    check(i, "heading_rad", record.true_state[i][model::kStateHeading]);
    check(i, "speed_mps", record.maneuver[i].speed_mps);
    check(i, "curvature_per_m", record.maneuver[i].curvature_per_m);
    check(i, "antenna_heading_rad", record.antenna_heading_rad[i]);
  }
  for (std::size_t i = 0; i < kUavCount; ++i) {
    check(i, "optimal_heading_rad", record.optimal_heading_rad[i]);
    if (record.gps_m[i]) {
      check(i, "gps_x_m", record.gps_m[i]->x());
      check(i, "gps_y_m", record.gps_m[i]->y());
    }
  }
  require("rssi_true_dbm", record.rssi_true_dbm);
  for (std::size_t i = 0; i < kUavCount; ++i) {
    check(i, "rssi_measured_dbm", record.rssi_measured_dbm[i]);
    check(i, "control_rate_radps", record.control_rate_radps[i]);
  }
}

}  // namespace

Realization simulate(const Scenario& scenario, std::uint64_t seed,
                     const std::array<control::AntennaController*, kUavCount>& controllers) {
  const int steps = scenario.step_count();
  const double dt = scenario.step_s;
  Rng maneuver_rng[kUavCount] = {stream(seed, RandomStream::kUav1Maneuvers),
                                 stream(seed, RandomStream::kUav2Maneuvers)};
  Rng gps_rng[kUavCount] = {stream(seed, RandomStream::kUav1Gps), stream(seed, RandomStream::kUav2Gps)};
  Rng rssi_rng[kUavCount] = {stream(seed, RandomStream::kRssiAtUav1),
                             stream(seed, RandomStream::kRssiAtUav2)};
  boost::random::normal_distribution<double> rssi_noise(0.0, scenario.rssi_noise_std_db);

  std::array<model::ManeuverSchedule, kUavCount> schedules;
  std::array<model::UavState, kUavCount> state;
  std::array<double, kUavCount> antenna_heading{};
  for (int i = 0; i < kUavCount; ++i) {
    const UavConfig& uav = scenario.uavs[static_cast<std::size_t>(i)];
    schedules[static_cast<std::size_t>(i)] =
        uav.maneuver_process->sample(uav.mobility, steps, dt, maneuver_rng[i]);
    state[static_cast<std::size_t>(i)] = uav.initial_state;
    state[static_cast<std::size_t>(i)][model::kStateHeading] =
        model::wrap_angle(uav.initial_state[model::kStateHeading]);
    antenna_heading[static_cast<std::size_t>(i)] = model::wrap_angle(uav.antenna_initial_heading_rad);
    if (controllers[static_cast<std::size_t>(i)] != nullptr)
      controllers[static_cast<std::size_t>(i)]->reset();
  }

  // The reference controllers (the oracle) are given the truth of each step; no other controller sees it.
  std::array<control::TruthfulController*, kUavCount> truthful{};
  for (std::size_t i = 0; i < kUavCount; ++i)
    truthful[i] = dynamic_cast<control::TruthfulController*>(controllers[i]);

  Realization realization;
  realization.seed = seed;
  realization.steps.resize(static_cast<std::size_t>(steps));
  for (int k = 0; k < steps; ++k) {
    StepRecord& record = realization.steps[static_cast<std::size_t>(k)];
    record.time_s = k * dt;
    std::array<model::LinkEnd, kUavCount> ends;
    for (std::size_t i = 0; i < kUavCount; ++i) {
      record.true_state[i] = state[i];
      record.maneuver[i] = schedules[i].maneuvers[static_cast<std::size_t>(k)];
      record.antenna_heading_rad[i] = antenna_heading[i];
      ends[i] = {state[i].head<2>(), antenna_heading[i], &scenario.uavs[i].antenna};
      record.gps_m[i] = model::measure_gps(state[i], scenario.uavs[i].gps, record.time_s, gps_rng[i]);
    }
    for (std::size_t i = 0; i < kUavCount; ++i) {
      const std::size_t other = 1 - i;
      record.optimal_heading_rad[i] = model::optimal_antenna_heading(
          ends[i].position_m, ends[other].position_m, scenario.uavs[i].antenna.environment_shift_rad);
    }
    record.rssi_true_dbm = model::rssi_dbm(scenario.link, ends[0], ends[1], record.optimal_heading_rad[0],
                                           record.optimal_heading_rad[1]);
    for (std::size_t i = 0; i < kUavCount; ++i)
      record.rssi_measured_dbm[i] = record.rssi_true_dbm + rssi_noise(rssi_rng[i]);

    // What each UAV sends over the link this step, taken before either commands (neither sees the other's
    // update of this step).
    std::array<double, kUavCount> aim_rad{};
    for (std::size_t i = 0; i < kUavCount; ++i)
      aim_rad[i] = controllers[i] != nullptr ? controllers[i]->antenna_aim_rad(antenna_heading[i])
                                             : std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < kUavCount; ++i) {
      const std::size_t other = 1 - i;
      double command = 0.0;
      if (controllers[i] != nullptr) {
        control::ControllerInput input;
        input.step = k;
        input.time_s = record.time_s;
        input.step_s = dt;
        input.own_gps_m = record.gps_m[i];
        input.remote_gps_m = record.gps_m[other];
        input.rssi_measured_dbm = record.rssi_measured_dbm[i];
        input.own_maneuver = record.maneuver[i];
        input.antenna_heading_rad = antenna_heading[i];
        input.remote_antenna_aim_rad = aim_rad[other];
        if (truthful[i] != nullptr)
          command = truthful[i]->command_with_truth(input, {state[i], state[other], record.maneuver[other]});
        else
          command = controllers[i]->command(input);
      }
      record.control_rate_radps[i] =
          model::clamp_control_rate(command, scenario.uavs[i].antenna_max_rate_radps);
    }
    require_finite_step(record, k);
    for (std::size_t i = 0; i < kUavCount; ++i) {
      const model::Maneuver& maneuver = record.maneuver[i];
      state[i] = model::step_smooth_turn(state[i], maneuver, dt);
      antenna_heading[i] = model::step_antenna_heading(antenna_heading[i], record.control_rate_radps[i],
                                                       maneuver.turn_rate_radps(), dt);
    }
  }
  return realization;
}

}  // namespace acda::sim
