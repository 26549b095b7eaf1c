// The swarm: pair indices; a 3-UAV network whose every assignment is valid and every link's RSSI is the
// pairwise 3-D model's; the pan-tilt motors' limits honoured; the oracle with one antenna each holds both
// ends' best gain (a closed form); level flight stays in its horizontal plane and is the 2-D model's
// horizontal cut; GPS alignment's scan; a predictor that knows nothing; the metrics of a realisation
// written by hand; bad values refused, and the particle predictors' names and options.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "../support/rejected_field.hpp"
#include "acda/error.hpp"
#include "acda/model/angles.hpp"
#include "acda/sim/learned_network_predictor.hpp"
#include "acda/sim/link_assignment.hpp"
#include "acda/sim/network_metrics.hpp"
#include "acda/sim/network_simulator.hpp"

namespace acda::sim {
namespace {

using testing_support::rejected_field;

NetworkPredictorFactory registered(const std::string& name) {
  return network_predictor_registry().factory("predictor", name);
}

TEST(Network, PairIndicesCoverThePairsOnceEach) {
  for (int n = 2; n <= kMaxNetworkUavs; ++n) {
    std::set<int> seen;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        ASSERT_EQ(pair_index(n, i, j), pair_index(n, j, i));
        seen.insert(pair_index(n, i, j));
      }
    ASSERT_EQ(static_cast<int>(seen.size()), n * (n - 1) / 2);
    ASSERT_EQ(*seen.begin(), 0);
    ASSERT_EQ(*seen.rbegin(), n * (n - 1) / 2 - 1);
  }
}

TEST(Network, ThreeUavsEveryAssignmentValidEveryLinkThePairwiseModel) {
  NetworkScenario scenario;
  scenario.uav_count = 3;
  scenario.antennas_per_uav = 2;
  for (const std::string predictor : {"tracking", "gps-alignment", "oracle"}) {
    const NetworkRealization r = simulate_network(scenario, 7, registered(predictor));
    ASSERT_EQ(r.steps, 45);
    for (int k = 0; k < r.steps; ++k) {
      for (int u = 0; u < 3; ++u) {
        // Two antennas, two neighbours: each antenna serves a different neighbour, never itself.
        const int first = r.assignment[(k * 3 + u) * 2], second = r.assignment[(k * 3 + u) * 2 + 1];
        ASSERT_NE(first, second) << predictor << " step " << k;
        for (int target : {first, second})
          ASSERT_TRUE(target >= 0 && target < 3 && target != u) << predictor << " step " << k;
      }
      for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j) {
          // The pairwise model (pan_tilt.hpp's 3-D RSSI) with each end's antenna of the best gain.
          const auto best_end = [&](int own, int other) {
            const Eigen::Vector3d here = model::position_of(r.states[k * 3 + own]);
            const Eigen::Vector3d there = model::position_of(r.states[k * 3 + other]);
            int best = 0;
            double best_gain = -INFINITY;
            for (int a = 0; a < 2; ++a) {
              const double gain = model::pan_tilt_gain_dbi(r.antennas[own * 2 + a],
                                                           r.axes[(k * 3 + own) * 2 + a], here, there);
              if (gain > best_gain) {
                best_gain = gain;
                best = a;
              }
            }
            return model::LinkEnd3d{here, r.axes[(k * 3 + own) * 2 + best], &r.antennas[own * 2 + best]};
          };
          const double pairwise = model::rssi_dbm(scenario.link, best_end(i, j), best_end(j, i));
          ASSERT_NEAR(r.rssi_true_dbm[k * 3 + pair_index(3, i, j)], pairwise, 1e-9)
              << predictor << " step " << k;
          ASSERT_TRUE(r.served[k * 3 + pair_index(3, i, j)]);
        }
    }
  }
}

TEST(Network, ThePanTiltMotorsStayWithinTheirLimits) {
  NetworkScenario scenario;
  scenario.uav_count = 6;
  scenario.antennas_per_uav = 2;
  scenario.antenna.limits.max_pan_rate_radps = 0.2;
  scenario.antenna.limits.max_tilt_rate_radps = 0.05;
  scenario.antenna.limits.tilt_min_rad = 0.01;  // above the start's line of sight: the start is clamped
  scenario.antenna.limits.tilt_max_rad = 0.3;
  scenario.vertical.climb_rate_std_mps = 5.0;
  const NetworkRealization r = simulate_network(scenario, 3, registered("oracle"));
  for (int k = 0; k + 1 < r.steps; ++k)
    for (int u = 0; u < 6; ++u) {
      // The pan turns by its rate plus the UAV's turn (eq. 8): the part the motor turned within its limit.
      const model::UavState3d& before = r.states[k * 6 + u];
      const double uav_turn = model::wrap_angle(r.states[(k + 1) * 6 + u][2] - before[2]);
      for (int a = 0; a < 2; ++a) {
        const model::Pointing& axis = r.axes[(k * 6 + u) * 2 + a];
        const model::Pointing& next = r.axes[((k + 1) * 6 + u) * 2 + a];
        const double pan = model::wrap_angle(next.azimuth_rad - axis.azimuth_rad - uav_turn);
        ASSERT_LE(std::abs(pan), 0.2 + 1e-12) << "step " << k;
        ASSERT_LE(std::abs(next.elevation_rad - axis.elevation_rad), 0.05 + 1e-12) << "step " << k;
        ASSERT_GE(next.elevation_rad, 0.01 - 1e-15);
        ASSERT_LE(next.elevation_rad, 0.3 + 1e-15);
      }
    }
}

TEST(Network, TheOracleWithOneAntennaEachHoldsBothBestGains) {
  NetworkScenario scenario;
  scenario.uav_count = 2;
  scenario.antennas_per_uav = 1;
  const NetworkRealization r = simulate_network(scenario, 11, registered("oracle"));
  const double g_max = scenario.antenna.pattern.gain_max_dbi;
  for (int k = 1; k < r.steps; ++k) {
    const double distance =
        (model::position_of(r.states[2 * k]) - model::position_of(r.states[2 * k + 1])).norm();
    // eq. (10) with both antennas on their best axes: P_t + 20 log10(lambda / (4 pi d)) + 2 G_max.
    const double closed_form = scenario.link.tx_power_dbm +
                               20.0 * std::log10(scenario.link.wavelength_m() / (4.0 * M_PI * distance)) +
                               2.0 * g_max;
    ASSERT_NEAR(r.rssi_true_dbm[k], closed_form, 1e-9) << "step " << k;
  }
}

TEST(Network, LevelFlightStaysInItsHorizontalPlane) {
  NetworkScenario scenario;
  scenario.vertical = model::VerticalMobility{};  // level
  scenario.max_elevation_shift_rad = 0.0;
  for (const std::string predictor : {"oracle", "gps-alignment"}) {
    const NetworkRealization r = simulate_network(scenario, 5, registered(predictor));
    for (const model::UavState3d& state : r.states)
      ASSERT_EQ(state[model::kStateAltitude], scenario.initial_altitude_m);
    if (predictor == "oracle") {  // (GPS's altitude errors tilt the other's antennas)
      for (const model::Pointing& axis : r.axes)
        ASSERT_EQ(axis.elevation_rad, 0.0);
    }
  }
}

TEST(Network, GpsAlignmentScansForAUavWhoseFixIsLost) {
  NetworkScenario scenario;
  scenario.uav_count = 2;
  scenario.antennas_per_uav = 1;
  scenario.gps.horizontal.denied_windows = {{10.0, 30.0}};  // every UAV's GPS
  const NetworkRealization r = simulate_network(scenario, 2, registered("gps-alignment"));
  const double limit = scenario.antenna.limits.max_pan_rate_radps;
  bool quadrant[4] = {false, false, false, false};
  for (int k = 0; k + 1 < r.steps; ++k) {
    // The pan motor's own turn (eq. 8: the world azimuth less the UAV's turn) over the step k -> k+1.
    const double uav_turn = model::wrap_angle(r.states[2 * (k + 1)][2] - r.states[2 * k][2]);
    const double pan =
        model::wrap_angle(r.axes[2 * (k + 1)].azimuth_rad - r.axes[2 * k].azimuth_rad - uav_turn);
    const double world = model::wrap_angle(r.axes[2 * (k + 1)].azimuth_rad - r.axes[2 * k].azimuth_rad);
    // Fixes missing from step 10; the scan from the fourth step without one (scan_after_steps = 3) to the
    // last step without, 29: the azimuth sweeps one way, by at least the motor's rate a step less what the
    // UAV's own turn takes from it.
    if (k >= 13 && k < 29) {
      EXPECT_GE(world, limit * scenario.step_s - std::abs(uav_turn) - 1e-9)
          << "step " << k << ": world " << world << ", pan " << pan;
      quadrant[static_cast<int>(std::floor((r.axes[2 * (k + 1)].azimuth_rad + M_PI) / (M_PI / 2))) % 4] =
          true;
    } else if (k < 10) {
      EXPECT_LT(std::abs(pan), 0.5 * limit) << "step " << k;  // tracking the fixes, far from the limit
    }
  }
  EXPECT_TRUE(quadrant[0] && quadrant[1] && quadrant[2] && quadrant[3]);  // a full circle
  // "gps-alignment-hold" holds the last fix's line of sight instead: the motor only follows the UAV's turn.
  const NetworkRealization held = simulate_network(scenario, 2, registered("gps-alignment-hold"));
  for (int k = 13; k < 29; ++k) {
    const double uav_turn = model::wrap_angle(held.states[2 * (k + 1)][2] - held.states[2 * k][2]);
    const double pan =
        model::wrap_angle(held.axes[2 * (k + 1)].azimuth_rad - held.axes[2 * k].azimuth_rad - uav_turn);
    EXPECT_NEAR(pan, -uav_turn, 1e-9) << "step " << k;  // both fixes stale: the world azimuth held
  }
  EXPECT_THROW(GpsAlignmentNetworkPredictor(-1), InvalidArgument);
}

/// A predictor that knows nothing: every position and every offset NaN.
class NothingKnown final : public NetworkPredictor {
 public:
  std::string name() const override { return "nothing"; }
  void reset(const NetworkScenario&, int, std::span<const model::UavState3d>) override {}
  void predict(const NetworkObservation&, const NetworkTruth*, NetworkPrediction& prediction) override {
    for (Eigen::Vector3d& p : prediction.positions)
      p.setConstant(NAN);
    for (model::Pointing& o : prediction.antenna_offsets)
      o = {NAN, NAN};
  }
};

TEST(Network, APredictorThatKnowsNothingLeavesTheAntennasHolding) {
  NetworkScenario scenario;
  const NetworkRealization r = simulate_network(scenario, 3, [] { return std::make_unique<NothingKnown>(); });
  const int n = scenario.uav_count, k = scenario.antennas_per_uav;
  for (int step = 1; step < r.steps; ++step)
    for (int u = 0; u < n; ++u)
      for (int a = 0; a < k; ++a) {
        ASSERT_EQ(r.assignment[(step * n + u) * k + a], kNoNeighbour);
        // The world direction held: the motor takes out the UAV's turn (within its limit here).
        ASSERT_NEAR(model::wrap_angle(r.axes[(step * n + u) * k + a].azimuth_rad -
                                      r.axes[((step - 1) * n + u) * k + a].azimuth_rad),
                    0.0, 1e-12);
      }
  for (const double rssi : r.rssi_true_dbm)
    ASSERT_TRUE(std::isfinite(rssi));
}

TEST(Network, LevelFlightIsTheTwoDimensionalModelsHorizontalCut) {
  // With the vertical process off and no elevation shift, every link's RSSI is the 2-D model's (link.hpp,
  // eq. 10 with the headings of eq. 8 and theta_env of eqs. 12-13) at the UAVs' horizontal positions, each
  // end's best antenna taken as the 2-D antenna at its azimuth.
  NetworkScenario scenario;
  scenario.vertical = model::VerticalMobility{};
  scenario.max_elevation_shift_rad = 0.0;
  const NetworkRealization r = simulate_network(scenario, 9, registered("oracle"));
  const int n = scenario.uav_count, k = scenario.antennas_per_uav;
  for (int step = 0; step < r.steps; ++step)
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        std::vector<model::AntennaInEnvironment> flat(static_cast<std::size_t>(n * k));
        const auto end = [&](int own, int other) {
          const Eigen::Vector2d here = r.states[step * n + own].head<2>();
          const Eigen::Vector2d there = r.states[step * n + other].head<2>();
          double best = -INFINITY;
          model::LinkEnd chosen{here, 0.0, nullptr};
          for (int a = 0; a < k; ++a) {
            model::AntennaInEnvironment& antenna = flat[own * k + a];
            antenna.pattern = r.antennas[own * k + a].pattern;
            antenna.environment_shift_rad = r.antennas[own * k + a].azimuth_shift_rad;
            const double heading = r.axes[(step * n + own) * k + a].azimuth_rad;
            const double gain = antenna.pattern.gain_dbi(
                heading - model::optimal_antenna_heading(here, there, antenna.environment_shift_rad));
            if (gain > best) {
              best = gain;
              chosen = {here, heading, &antenna};
            }
          }
          return chosen;
        };
        const double flat_rssi = model::rssi_dbm(scenario.link, end(i, j), end(j, i));
        ASSERT_NEAR(r.rssi_true_dbm[step * scenario.pair_count() + pair_index(n, i, j)], flat_rssi, 1e-9)
            << "step " << step << ", link " << i << "-" << j;
      }
}

TEST(Network, TheMetricsOfARealisationWrittenByHand) {
  NetworkRealization r;
  r.uav_count = 3;
  r.steps = 3;
  // Pairs (0,1), (0,2), (1,2); step 0 is not scored.
  r.rssi_true_dbm = {0, 0, 0, /*1*/ -50, -70, -60, /*2*/ -40, -62, -80};
  r.served = {0, 0, 0, 1, 1, 0, 1, 0, 0};
  const NetworkMetrics m = network_metrics(r, -65.0);
  EXPECT_EQ(m.pair_mean_rssi_dbm, (std::vector<double>{-45.0, -66.0, -70.0}));
  EXPECT_DOUBLE_EQ(m.mean_rssi_dbm, -181.0 / 3.0);
  EXPECT_EQ(m.worst_pair_mean_rssi_dbm, -70.0);
  EXPECT_EQ(m.all_links_up_fraction, 0.0);  // step 1: (0,2) down; step 2: (1,2) down
  EXPECT_EQ(m.connected_fraction, 1.0);     // a path over the two links up each step
  EXPECT_EQ(m.served_fraction, 0.5);
  EXPECT_DOUBLE_EQ(m.served_mean_rssi_dbm, (-50.0 - 70.0 - 40.0) / 3.0);
  r.rssi_true_dbm[7] = -70.0;  // step 2: only (0,1) up: UAV 2 cut off
  EXPECT_EQ(network_metrics(r, -65.0).connected_fraction, 0.5);
  r.served.assign(r.served.size(), 0);
  EXPECT_TRUE(std::isnan(network_metrics(r, -65.0).served_mean_rssi_dbm));
  r.steps = 1;
  EXPECT_THROW(network_metrics(r, -65.0), InvalidArgument);
}

TEST(Network, BadValuesAreRefused) {
  const auto field = [](auto&& change) {
    NetworkScenario scenario;
    change(scenario);
    return rejected_field([&] { scenario.validate(); });
  };
  EXPECT_EQ(field([](NetworkScenario& s) { s.uav_count = 1; }), "network.uav_count");
  EXPECT_EQ(field([](NetworkScenario& s) { s.uav_count = 65; }), "network.uav_count");
  EXPECT_EQ(field([](NetworkScenario& s) { s.antennas_per_uav = 0; }), "network.antennas_per_uav");
  EXPECT_EQ(field([](NetworkScenario& s) { s.antennas_per_uav = 9; }), "network.antennas_per_uav");
  EXPECT_EQ(field([](NetworkScenario& s) { s.duration_s = 1.0; }), "network.duration_s");
  EXPECT_EQ(field([](NetworkScenario& s) { s.formation_spacing_m = NAN; }), "network.formation_spacing_m");
  EXPECT_EQ(field([](NetworkScenario& s) { s.initial_altitude_m = 500.0; }), "network.initial_altitude_m");
  EXPECT_EQ(field([](NetworkScenario& s) { s.max_elevation_shift_rad = M_PI / 2; }),
            "network.max_elevation_shift_rad");
  EXPECT_EQ(field([](NetworkScenario& s) { s.vertical.altitude_min_m = 1e4; }),
            "network.vertical.altitude_max_m");
  EXPECT_EQ(field([](NetworkScenario& s) { s.fixed_shifts.resize(3); }), "network.fixed_shifts");
  EXPECT_EQ(field([](NetworkScenario& s) {
              s.fixed_shifts.resize(12);
              s.fixed_shifts[5].azimuth_rad = 0.31;
            }),
            "network.fixed_shifts[5].azimuth_rad");
  EXPECT_EQ(field([](NetworkScenario& s) {
              s.fixed_shifts.resize(12);
              s.fixed_shifts[11].elevation_rad = NAN;
            }),
            "network.fixed_shifts[11].elevation_rad");
  EXPECT_THROW(NetworkSimulation(NetworkScenario{}, 1, [] { return std::unique_ptr<NetworkPredictor>(); }),
               InvalidArgument);
}

TEST(Network, FixedShiftsAreTheAntennasAndChangeNoOtherDraw) {
  NetworkScenario drawn;
  NetworkScenario fixed = drawn;
  for (int i = 0; i < drawn.uav_count * drawn.antennas_per_uav; ++i)
    fixed.fixed_shifts.push_back({0.01 * i - 0.05, -0.005 * i + 0.02});
  const NetworkRealization a = simulate_network(drawn, 4, registered("gps-alignment"));
  const NetworkRealization b = simulate_network(fixed, 4, registered("gps-alignment"));
  for (std::size_t i = 0; i < fixed.fixed_shifts.size(); ++i) {
    EXPECT_EQ(b.antennas[i].azimuth_shift_rad, fixed.fixed_shifts[i].azimuth_rad);
    EXPECT_EQ(b.antennas[i].elevation_shift_rad, fixed.fixed_shifts[i].elevation_rad);
  }
  EXPECT_EQ(a.states, b.states);  // the flights and the fixes the same: so is GPS alignment's pointing
  EXPECT_EQ(a.axes.size(), b.axes.size());
  for (std::size_t i = 0; i < a.axes.size(); ++i)
    ASSERT_EQ(a.axes[i].azimuth_rad, b.axes[i].azimuth_rad);
}

TEST(Network, TheParticlePredictorsNamesTheirShiftsAndTheirLobesAreChecked) {
  for (const char* name : {"tracking-pf", "learned-pf", "learned-rssi"})
    EXPECT_EQ(registered(name)()->name(), name);
  const auto probing = [](auto&& change) {
    ShiftProbing options;
    change(options);
    return rejected_field([&] { LearnedNetworkPredictor{options}; });
  };
  EXPECT_EQ(probing([](ShiftProbing& p) { p.lobe_sigmas = -1.0; }), "probing.lobe_sigmas");
  EXPECT_EQ(probing([](ShiftProbing& p) { p.max_lobe_rad = 1.0; }), "probing.max_lobe_rad");
  NeighbourTracking particles;
  particles.particle_filter = true;
  particles.filter.particle_count = 50;
  TrackingNetworkPredictor tracking(particles);
  const NetworkScenario scenario;  // three antennas each
  const std::vector<model::UavState3d> start(4, model::UavState3d(0.0, 0.0, 0.0, 100.0));
  tracking.reset(scenario, 0, start);
  const std::vector<model::Pointing> two(2);
  EXPECT_EQ(rejected_field([&] { tracking.set_antenna_shifts(two); }), "tracking.antenna_shifts");
  EXPECT_FALSE(tracking.unfixed_bearing_std_rad(1));  // no step without a fix yet
  EXPECT_FALSE(tracking.unfixed_bearing_std_rad(0));  // its own track is no particle filter's
}

TEST(Network, TheBatchFitIsNamedMadeAtResetAndChecked) {
  EXPECT_EQ(registered("learned-fit")()->name(), "learned-fit");
  EXPECT_EQ(registered("learned-fit-rssi")()->name(), "learned-fit-rssi");
  NetworkScenario scenario;
  scenario.uav_count = 2;
  scenario.antennas_per_uav = 1;
  const std::vector<model::UavState3d> start(2, model::UavState3d(0.0, 0.0, 0.0, 100.0));
  LearnedNetworkPredictor unknown(ShiftProbing{}, NeighbourTracking{}, EnvironmentBatchFit{"no-such-fitter"});
  EXPECT_EQ(rejected_field([&] { unknown.reset(scenario, 0, start); }), "batch_fit.fitter");
  EXPECT_EQ(rejected_field([&] {
              LearnedNetworkPredictor({}, {}, EnvironmentBatchFit{"profile", 3});
            }),
            "batch_fit.window_samples");
  EXPECT_EQ(rejected_field([&] {
              LearnedNetworkPredictor({}, {}, EnvironmentBatchFit{"profile", 30, -1.0});
            }),
            "batch_fit.gain_min_prior_sd_db");
  // The library's own derivative-free fitter behind it: every antenna fitted after a flight, each fit inside
  // the scenario's bounds; without a batch fit, none.
  scenario.duration_s = 12.0;
  for (const std::string fitter : {"profile", ""}) {
    std::vector<const LearnedNetworkPredictor*> predictors;
    NetworkSimulation simulation(scenario, 3, [&] {
      auto predictor = std::make_unique<LearnedNetworkPredictor>(ShiftProbing{}, NeighbourTracking{},
                                                                 EnvironmentBatchFit{fitter, 30});
      predictors.push_back(predictor.get());
      return predictor;
    });
    while (!simulation.done())
      simulation.step();
    for (const LearnedNetworkPredictor* predictor : predictors) {
      const std::optional<learning::PanTiltFit>& fit = predictor->batch_fits()[0];
      ASSERT_EQ(fit.has_value(), !fitter.empty());
      if (fit) {
        EXPECT_LE(std::abs(fit->parameters.azimuth_shift_rad), scenario.max_azimuth_shift_rad);
        EXPECT_LE(std::abs(fit->parameters.elevation_shift_rad), scenario.max_elevation_shift_rad);
        EXPECT_EQ(fit->samples_used, simulation.step_index());
      }
    }
  }
}

}  // namespace
}  // namespace acda::sim
