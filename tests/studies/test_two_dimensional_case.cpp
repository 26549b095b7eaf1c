// The 2-D special case of Tables I and II through the swarm's 3-D code path: two UAVs of the swarm's
// simulator set up as the 2-D study's (level flight, the same start, pdfs, GPS, antenna and environment
// shifts, one antenna each, pan only) against the 2-D studies' own rows, realisation means on independent
// draws.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "acda/control/antenna_controller.hpp"
#include "acda/model/angles.hpp"
#include "acda/sim/estimation_study.hpp"
#include "acda/sim/network_simulator.hpp"
#include "acda/sim/tracking_network_predictor.hpp"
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
  std::printf("%-30s 2-D %8.3f +- %.3f, swarm %8.3f +- %.3f: %+.3f +- %.3f\n", what, a.mean, a.error, b.mean,
              b.error, b.mean - a.mean, error);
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

TEST(TwoDimensionalCase, TableOnesMpcmUkfAndLocalRowsComeOutOfTheSwarmsTracking) {
  // Table I's moment-matched MPCM-UKF on GPS and its local UKF with its own GPS (the 2-D study's
  // run_estimation_realization: UAV 1 tracking UAV 2, and itself) against the swarm's tracking predictor of
  // UAV 1 tracking UAV 0, and itself: the same filters on the same kind of fixes. The mean horizontal error
  // over steps 10-43 (past the two starts: the 2-D study draws the initial error, the swarm starts on the
  // truth), within 4 standard errors of the difference, 300 realisations each; the raw fixes' against
  // their closed form.
  const sim::Scenario flat;
  sim::EstimationStudyOptions options;
  options.remote_estimators = {"mpcm-ukf moment-matched"};
  const std::vector<sim::EstimationRowKey> rows = sim::estimation_rows(options);
  const auto row_of = [&](const sim::EstimationRowKey& key) {
    return static_cast<std::size_t>(std::find(rows.begin(), rows.end(), key) - rows.begin());
  };
  const std::size_t remote_row = row_of({"mpcm-ukf moment-matched", estimation::MeasurementMode::kGps});
  const std::size_t local_row = row_of({sim::kLocalFilterLabel, estimation::MeasurementMode::kGps});
  ASSERT_LT(local_row, rows.size());
  constexpr int kRealizations = 300, kFirst = 10, kLast = 43;
  std::vector<double> flat_remote, flat_local, flat_raw, swarm_remote, swarm_local;
  const auto mean_over_steps = [](const std::vector<double>& errors) {
    double sum = 0.0;
    for (int k = kFirst; k <= kLast; ++k)
      sum += errors[static_cast<std::size_t>(k)];
    return sum / (kLast - kFirst + 1);
  };
  for (int r = 0; r < kRealizations; ++r) {
    sim::Realization realization;
    const sim::RealizationEstimates estimates =
        sim::run_estimation_realization(flat, options, static_cast<std::uint64_t>(r + 1), true, &realization);
    std::vector<double> remote, local, raw;
    for (std::size_t k = 0; k < realization.steps.size(); ++k) {
      const sim::StepRecord& step = realization.steps[k];
      remote.push_back(
          (estimates.rows[remote_row].estimates[k].head<2>() - step.true_state[1].head<2>()).norm());
      local.push_back(
          (estimates.rows[local_row].estimates[k].head<2>() - step.true_state[0].head<2>()).norm());
      raw.push_back((*step.gps_m[1] - step.true_state[1].head<2>()).norm());
    }
    flat_remote.push_back(mean_over_steps(remote));
    flat_local.push_back(mean_over_steps(local));
    flat_raw.push_back(mean_over_steps(raw));
  }
  const sim::NetworkScenario swarm = as_the_two_dimensional_study(flat);
  for (int r = 0; r < kRealizations; ++r) {
    std::vector<const sim::TrackingNetworkPredictor*> predictors;
    sim::NetworkSimulation simulation(swarm, static_cast<std::uint64_t>(200001 + r), [&] {
      auto predictor = std::make_unique<sim::TrackingNetworkPredictor>();
      predictors.push_back(predictor.get());
      return predictor;
    });
    std::vector<double> remote, local;
    while (!simulation.done()) {
      const std::vector<model::UavState3d> truth = simulation.states();
      simulation.step();  // the predictors take step k's fixes and estimate step k
      const std::vector<Eigen::Vector3d>& estimated = predictors[1]->estimated_positions();
      remote.push_back((estimated[0].head<2>() - truth[0].head<2>()).norm());
      local.push_back((estimated[1].head<2>() - truth[1].head<2>()).norm());
    }
    swarm_remote.push_back(mean_over_steps(remote));
    swarm_local.push_back(mean_over_steps(local));
  }
  expect_the_same("MPCM-UKF mean error (m)", flat_remote, swarm_remote);
  expect_the_same("local UKF mean error (m)", flat_local, swarm_local);
  // The raw fixes' mean error is sigma sqrt(pi / 2) (Rayleigh): the 2-D study's against its closed form, and
  // both filters below it in the swarm too.
  const Estimate raw = estimate_of(flat_raw);
  EXPECT_NEAR(raw.mean, flat.uavs[1].gps.noise_std_m * std::sqrt(M_PI / 2.0), 4.0 * raw.error);
  EXPECT_LT(estimate_of(swarm_remote).mean, raw.mean);
  EXPECT_LT(estimate_of(swarm_local).mean, raw.mean);
}

/// A 2-D antenna controller flying in the swarm's simulator (two UAVs, one antenna each, level): its input
/// from the UAV's observation, its rate command turned into the axis it brings the antenna to, and the
/// offset of that axis from the aim the controller sends (its learned theta_env), which the swarm sends on.
class TwoDimensionalControllerPredictor final : public sim::NetworkPredictor {
 public:
  TwoDimensionalControllerPredictor(const sim::Scenario& flat, const std::string& controller)
      : flat_(flat), controller_(controller) {}
  std::string name() const override { return "2-d " + controller_; }
  void reset(const sim::NetworkScenario& scenario, int uav, std::span<const model::UavState3d>) override {
    uav_ = uav;
    step_s_ = scenario.step_s;
    max_rate_ = scenario.antenna.limits.max_pan_rate_radps;
    // The swarm's UAV 1 is the 2-D UAV 1 (index 0), its UAV 0 the 2-D UAV 2 (index 1). The request's
    // scenario and settings are members: a controller may keep references to them.
    made_ = controller_registry().factory("controller",
                                          controller_)(ControllerRequest{flat_, 1 - uav, settings_});
    made_->reset();  // as the 2-D simulator does before each realisation
  }
  void predict(const sim::NetworkObservation& observation, const sim::NetworkTruth*,
               sim::NetworkPrediction& prediction) override {
    const auto other = static_cast<std::size_t>(1 - uav_);
    const auto plane = [&](std::size_t u) -> std::optional<Eigen::Vector2d> {
      const std::optional<Eigen::Vector3d>& fix = observation.gps_m[u];
      return fix && fix->allFinite() ? std::optional<Eigen::Vector2d>(fix->head<2>()) : std::nullopt;
    };
    control::ControllerInput input;
    input.step = observation.step;
    input.time_s = observation.time_s;
    input.step_s = step_s_;
    input.own_gps_m = plane(static_cast<std::size_t>(uav_));
    input.remote_gps_m = plane(other);
    input.rssi_measured_dbm = observation.rssi_dbm[other];
    input.own_maneuver = observation.own_maneuver;
    input.antenna_heading_rad = observation.own_axes[0].azimuth_rad;
    input.remote_antenna_aim_rad = observation.neighbour_aims[other].azimuth_rad;
    const double rate = model::clamp_control_rate(made_->command(input), max_rate_);
    const double axis = model::step_antenna_heading(input.antenna_heading_rad, rate,
                                                    observation.own_maneuver.turn_rate_radps(), step_s_);
    const double aim = made_->antenna_aim_rad(axis);
    const double offset = std::isfinite(aim) ? model::angle_difference(axis, aim) : 0.0;
    // The neighbour put 100 m off along the axis less the offset: the swarm points the axis there.
    prediction.positions[static_cast<std::size_t>(uav_)] = Eigen::Vector3d::Zero();
    prediction.positions[other] =
        100.0 * Eigen::Vector3d(std::cos(axis - offset), std::sin(axis - offset), 0.0);
    prediction.antenna_offsets[0] = {offset, 0.0};
  }

 private:
  sim::Scenario flat_;
  ControlSettings settings_;  // the 2-D Table II's defaults
  std::string controller_;
  std::unique_ptr<control::AntennaController> made_;
  int uav_ = 0;
  double step_s_ = 1.0, max_rate_ = 1.0;
};

TEST(TwoDimensionalCase, TableTwosLearnedRowsComeOutOfTheSwarmsSimulator) {
  // The 2-D learned controllers (Table II's defaults) flown in the swarm's simulator by the predictor above:
  // each row's mean RSSI, and each learned row's paired lead over GPS alignment, within 4 standard errors
  // of the difference of the 2-D study's, 200 realisations each.
  const sim::Scenario flat;
  constexpr int kRealizations = 200;
  Table2Spec table;
  table.controllers = {"learned-fused", "learned-rssi", "gps-alignment"};
  table.realizations = kRealizations;
  table.jobs = 2;
  table.control.metrics_from_step = 1;  // as network_metrics
  const sim::ExperimentResult two_d = run_table2(flat, table);
  // The swarm's rows: each 2-D controller registered as a network predictor, on the swarm's own seeds.
  NetworkStudySpec spec;
  spec.predictors.clear();  // not the default rows
  for (const std::string& name : table.controllers) {
    const std::string predictor = "2-d " + name;
    if (!sim::network_predictor_registry().contains(predictor))
      sim::network_predictor_registry().add(
          predictor, "a test's: the 2-D controller in the swarm",
          [name, flat] { return std::make_unique<TwoDimensionalControllerPredictor>(flat, name); });
    spec.predictors.push_back(predictor);
  }
  spec.realizations = kRealizations;
  spec.first_seed = 300001;
  spec.jobs = 1;
  const NetworkStudyResult in_swarm = run_network_study(as_the_two_dimensional_study(flat), spec);
  const std::size_t rows = table.controllers.size();
  std::vector<std::vector<double>> flat_rssi(rows), swarm_rssi(rows);
  for (std::size_t c = 0; c < rows; ++c)
    for (int r = 0; r < kRealizations; ++r) {
      swarm_rssi[c].push_back(in_swarm.metrics[c][r].mean_rssi_dbm);
      flat_rssi[c].push_back(two_d.metrics[c][r].rssi_true_mean_dbm);
    }
  for (std::size_t c = 0; c < rows; ++c)
    expect_the_same((table.controllers[c] + ", mean RSSI (dBm)").c_str(), flat_rssi[c], swarm_rssi[c]);
  for (std::size_t c = 0; c + 1 < rows; ++c) {  // each learned row's lead over GPS alignment, paired
    std::vector<double> flat_lead, swarm_lead;
    for (int r = 0; r < kRealizations; ++r) {
      flat_lead.push_back(flat_rssi[c][r] - flat_rssi[rows - 1][r]);
      swarm_lead.push_back(swarm_rssi[c][r] - swarm_rssi[rows - 1][r]);
    }
    expect_the_same((table.controllers[c] + " - gps-alignment (dB)").c_str(), flat_lead, swarm_lead);
  }
}

}  // namespace
}  // namespace acda::studies
