// An outside project on acda: one simulated flight of the paper's scenario, an MPCM expectation, the local
// UAV's filter on that flight's GPS, and a Ceres fit of the antenna's environment from noisy RSSI.
#include <cmath>
#include <cstdio>
#include <memory>

#include "acda/control/antenna_controller.hpp"
#include "acda/estimation/local_filter.hpp"
#include "acda/learning/synthetic_samples.hpp"
#include "acda/model/paper_mappings.hpp"
#include "acda/sim/simulator.hpp"
#include "acda/solvers/ceres/ceres_fitter.hpp"
#include "acda/uq/distributions.hpp"
#include "acda/uq/mpcm.hpp"

int main() {
  using namespace acda;
  // A scenario (the paper's defaults, 45 steps) and one realisation, both antennas on the oracle controller.
  sim::Scenario scenario;
  scenario.validate();
  control::OracleController uav1(scenario.uavs[0].antenna.environment_shift_rad);
  control::OracleController uav2(scenario.uavs[1].antenna.environment_shift_rad);
  const sim::Realization flight = sim::simulate(scenario, /*seed=*/1, {&uav1, &uav2});
  std::printf("flight: %zu steps, final RSSI %.3f dBm\n", flight.steps.size(),
              flight.steps.back().rssi_true_dbm);

  // MPCM 5x5: the mean state of the remote UAV one step after a switch to speed ~ U[10, 15] m/s and
  // curvature ~ N(0, 0.01^2) 1/m (eq. 18), from 25 evaluations.
  const uq::JointDistribution maneuver(
      {std::make_shared<uq::Uniform>(10.0, 15.0), std::make_shared<uq::Normal>(0.0, 0.01)},
      {"speed", "curvature"});
  const uq::WeightedPoints points = uq::MpcmBackend({{5, 5}}).generate(maneuver);
  const auto mean = uq::expectation(model::OneStepPrediction{model::UavState(40.0, 0.0, 0.5), 1.0}, points);
  std::printf("mpcm: mean x %.6f m, y %.6f m from %ld evaluations\n", mean.mean[0], mean.mean[1],
              static_cast<long>(mean.evaluations));

  // UAV 1's own UKF on its GPS fixes along the flight.
  estimation::LocalUavFilter filter;
  const Eigen::Vector2d first_fix = flight.steps[0].gps_m[0].value();
  filter.initialize(model::UavState(first_fix.x(), first_fix.y(), scenario.uavs[0].initial_state[2]),
                    Eigen::Vector3d(1.0, 1.0, 0.01).asDiagonal());
  for (std::size_t k = 1; k < flight.steps.size(); ++k)
    filter.step(flight.steps[k - 1].maneuver[0], flight.steps[k].gps_m[0]);
  const double error_m = (filter.state().head<2>() - flight.steps.back().true_state[0].head<2>()).norm();
  const estimation::LocalFilterSummary summary = filter.summary();
  std::printf("filter: final position error %.3f m after %ld steps (%ld without GPS)\n", error_m,
              summary.steps, summary.predict_only_steps);

  // Ceres least squares on 40 samples of a swept link with 2 dB RSSI noise; the truth is theta_env = 0.3 rad.
  learning::SyntheticLinkOptions link = learning::same_type_link({13.0, -10.0, 0.3});
  link.rssi_noise_sigma_db = 2.0;
  solvers::ceres::CeresFitterOptions options;
  options.setup.model = learning::rssi_model_of(link, learning::RemoteAntennaModel::same_type);
  solvers::ceres::CeresFitter fitter(options);
  Rng rng = make_stream(/*seed=*/1, /*stream=*/0);
  learning::FitSummary fit;
  for (const learning::RssiSample& sample : learning::synthetic_samples(link, 40, rng))
    fit = fitter.update(sample);
  std::printf("fit: %s; theta_env off by %.3f rad\n", fit.brief_report().c_str(),
              std::abs(fit.parameters.environment_shift_rad - 0.3));
  return 0;
}
