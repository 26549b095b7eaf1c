// The 2-D special case of Tables I and II through the swarm's 3-D code path: two UAVs of the swarm's
// simulator set up as the 2-D study's (level flight, the same start, pdfs, GPS, antenna and environment
// shifts, one antenna each, pan only) against the 2-D studies' own rows, realisation means on independent
// draws.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "acda/control/antenna_controller.hpp"
#include "acda/model/angles.hpp"
#include "acda/sim/estimation_study.hpp"
#include "acda/sim/network_simulator.hpp"
#include "acda/sim/parallel.hpp"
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

/// The swarm's oracle pointing every antenna (so the RSSI is that of a well-aligned link, as Table I's
/// realisations are flown), and beside it tracking predictors that only watch: each told the true shifts of
/// its UAV's antennas (Table I's RSSI model has the true environment), their predictions unused.
class WatchingOracle final : public sim::NetworkPredictor {
 public:
  explicit WatchingOracle(const std::vector<sim::NeighbourTracking>& trackings) {
    for (const sim::NeighbourTracking& tracking : trackings)
      trackers_.push_back(std::make_unique<sim::TrackingNetworkPredictor>(tracking));
  }
  std::string name() const override { return "oracle watched"; }
  bool uses_truth() const override { return true; }
  void reset(const sim::NetworkScenario& scenario, int uav,
             std::span<const model::UavState3d> initial_states) override {
    oracle_.reset(scenario, uav, initial_states);
    for (const auto& tracker : trackers_)
      tracker->reset(scenario, uav, initial_states);
  }
  void predict(const sim::NetworkObservation& observation, const sim::NetworkTruth* truth,
               sim::NetworkPrediction& prediction) override {
    for (const auto& tracker : trackers_) {
      tracker->set_antenna_shifts(truth->own_antenna_shifts);
      sim::NetworkPrediction unused = prediction;
      tracker->predict(observation, nullptr, unused);
    }
    oracle_.predict(observation, truth, prediction);
  }
  const sim::TrackingNetworkPredictor& tracker(std::size_t i) const { return *trackers_[i]; }

 private:
  sim::OracleNetworkPredictor oracle_;
  std::vector<std::unique_ptr<sim::TrackingNetworkPredictor>> trackers_;
};

TEST(TwoDimensionalCase, TableOnesRowsComeOutOfTheSwarmsTracking) {
  // Every row of Table I: each registered remote estimator in each of its modes, run by the 2-D study's
  // pieces on its realisations (UAV 1 tracking UAV 2, and itself), against the same estimator as the
  // swarm's tracking predictor of UAV 1 tracking UAV 0, and itself, on the swarm's own (the RSSI mode with
  // every GPS denied, as Table I's RSSI mode denies the local UAV's too). Both start on the truth with the
  // study's initial covariance (the swarm has no initial draw). The mean horizontal error over steps 1-43,
  // within 4 standard errors of the difference, 100 realisations each (500 particles, 30 Monte Carlo points:
  // a test's cost); the raw fixes' against their closed form.
  const sim::Scenario flat;
  sim::EstimationStudyOptions options;
  options.particle_count = 500;  // both sides', as the cost of a test allows
  options.monte_carlo_points = 30;
  const std::vector<sim::EstimationRowKey> rows = sim::estimation_rows(options);
  constexpr int kRealizations = 100, kFirst = 1, kLast = 43;
  const auto mean_over_steps = [](const std::vector<double>& errors) {
    double sum = 0.0;
    for (int k = kFirst; k <= kLast; ++k)
      sum += errors[static_cast<std::size_t>(k)];
    return sum / (kLast - kFirst + 1);
  };
  using estimation::MeasurementMode;
  std::vector<std::vector<double>> flat_errors(rows.size(), std::vector<double>(kRealizations));
  std::vector<double> flat_raw(kRealizations);
  sim::for_each_index(kRealizations, 2, [&](int r) {
    const auto seed = static_cast<std::uint64_t>(r + 1);
    const sim::EstimationInputs inputs = sim::make_estimation_inputs(flat, options, seed);
    const auto mean_error = [&](const std::vector<model::UavState>& track,
                                const std::vector<model::UavState>& truth) {
      std::vector<double> errors;
      for (std::size_t k = 0; k < truth.size(); ++k)
        errors.push_back((track[k].head<2>() - truth[k].head<2>()).norm());
      return mean_over_steps(errors);
    };
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const std::size_t with_gps = rows[i].mode != MeasurementMode::kRssi ? 1 : 0;
      if (rows[i].estimator == sim::kLocalFilterLabel) {
        flat_errors[i][r] = mean_error(inputs.local_track[with_gps], inputs.local_truth);
        continue;
      }
      const auto estimator = sim::make_study_estimator(rows[i].estimator, flat, options, seed);
      flat_errors[i][r] =
          mean_error(estimation::estimate_track(*estimator, inputs.remote_truth[0], inputs.initial_covariance,
                                                inputs.observations[with_gps], rows[i].mode),
                     inputs.remote_truth);
    }
    std::vector<double> raw;
    for (const sim::StepRecord& step : inputs.realization.steps)
      raw.push_back((*step.gps_m[1] - step.true_state[1].head<2>()).norm());
    flat_raw[r] = mean_over_steps(raw);
  });
  // The swarm's trackers: one per remote row, in the flight its mode calls for (every GPS denied in the
  // RSSI mode); the local rows from the first tracker of each flight.
  sim::NetworkScenario with_gps = as_the_two_dimensional_study(flat), denied = with_gps;
  denied.gps.horizontal.denied_windows = {{0.0, 2.0 * flat.duration_s}};
  std::array<std::vector<sim::NeighbourTracking>, 2> trackings;     // [0] denied, [1] with GPS
  std::vector<std::pair<std::size_t, std::size_t>> tracker_of_row;  // (flight, tracker)
  for (const sim::EstimationRowKey& row : rows) {
    const std::size_t flight = row.mode != MeasurementMode::kRssi ? 1 : 0;
    if (row.estimator == sim::kLocalFilterLabel) {
      tracker_of_row.emplace_back(flight, 0);
      continue;
    }
    sim::NeighbourTracking tracking;
    tracking.estimator = row.estimator;
    tracking.estimator_options = options;
    tracking.estimator_weighs_rssi = row.mode != MeasurementMode::kGps;
    tracking.rssi_with_fix = row.mode == MeasurementMode::kFused;
    tracker_of_row.emplace_back(flight, trackings[flight].size());
    trackings[flight].push_back(tracking);
  }
  // And in the GPS-denied flight the default MPCM-UKF without the RSSI: predicting on the pdfs alone.
  const std::size_t blind = trackings[0].size();
  trackings[0].emplace_back();
  std::vector<double> blind_errors(kRealizations);
  std::vector<std::vector<double>> swarm_errors(rows.size(), std::vector<double>(kRealizations));
  sim::for_each_index(kRealizations, 2, [&](int r) {
    for (std::size_t flight = 0; flight < 2; ++flight) {
      std::vector<const WatchingOracle*> uavs;
      sim::NetworkSimulation simulation(
          flight ? with_gps : denied, static_cast<std::uint64_t>(200001 + r), [&] {
            auto predictor = std::make_unique<WatchingOracle>(trackings[flight]);
            uavs.push_back(predictor.get());
            return predictor;
          });
      std::vector<std::vector<double>> errors(rows.size());
      std::vector<double> blind_track;
      while (!simulation.done()) {
        const std::vector<model::UavState3d> truth = simulation.states();
        simulation.step();  // the trackers take step k's observation and estimate step k
        if (flight == 0)
          blind_track.push_back(
              (uavs[1]->tracker(blind).estimated_positions()[0].head<2>() - truth[0].head<2>()).norm());
        for (std::size_t i = 0; i < rows.size(); ++i) {
          if (tracker_of_row[i].first != flight)
            continue;
          const bool local = rows[i].estimator == sim::kLocalFilterLabel;
          const std::size_t tracked = local ? 1 : 0;
          const Eigen::Vector3d& estimated =
              uavs[1]->tracker(tracker_of_row[i].second).estimated_positions()[tracked];
          errors[i].push_back((estimated.head<2>() - truth[tracked].head<2>()).norm());
        }
      }
      for (std::size_t i = 0; i < rows.size(); ++i)
        if (tracker_of_row[i].first == flight)
          swarm_errors[i][r] = mean_over_steps(errors[i]);
      if (flight == 0)
        blind_errors[r] = mean_over_steps(blind_track);
    }
  });
  for (std::size_t i = 0; i < rows.size(); ++i)
    expect_the_same((rows[i].estimator + " " + sim::mode_label(rows[i])).c_str(), flat_errors[i],
                    swarm_errors[i]);
  // With the antennas on the oracle the RSSI is worth much to the MPCM-UKF: its RSSI row far below the same
  // filter predicting on the pdfs alone (paired on the same flights, by more than 4 standard errors).
  const auto weighing = static_cast<std::size_t>(
      std::find(rows.begin(), rows.end(),
                sim::EstimationRowKey{"mpcm-ukf moment-matched", MeasurementMode::kRssi}) -
      rows.begin());
  ASSERT_LT(weighing, rows.size());
  std::vector<double> gain;
  for (int r = 0; r < kRealizations; ++r)
    gain.push_back(blind_errors[static_cast<std::size_t>(r)] -
                   swarm_errors[weighing][static_cast<std::size_t>(r)]);
  const Estimate blind_estimate = estimate_of(blind_errors), rssi_gain = estimate_of(gain);
  std::printf("pdfs alone, no gps (m)         swarm %8.3f +- %.3f: the RSSI takes off %.3f +- %.3f\n",
              blind_estimate.mean, blind_estimate.error, rssi_gain.mean, rssi_gain.error);
  EXPECT_GT(rssi_gain.mean, 4.0 * rssi_gain.error);
  // The raw fixes' mean error is sigma sqrt(pi / 2) (Rayleigh): the 2-D study's against its closed form.
  const Estimate raw = estimate_of(flat_raw);
  EXPECT_NEAR(raw.mean, flat.uavs[1].gps.noise_std_m * std::sqrt(M_PI / 2.0), 4.0 * raw.error);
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
