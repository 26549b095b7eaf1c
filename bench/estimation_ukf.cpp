// Issue 4's figures: a predict + update of the local 3-state GPS UKF (goal < 0.3 us), and one step of the
// random-switching MPCM-UKF with the paper's 3x3 MPCM points (goal < 4 us), beside the IMM reference.
#include <benchmark/benchmark.h>

#include "acda/estimation/imm_estimator.hpp"
#include "acda/estimation/measurement_models.hpp"
#include "acda/estimation/smooth_turn_process.hpp"
#include "acda/estimation/switching_estimator.hpp"
#include "acda/estimation/ukf.hpp"

namespace {

using namespace acda::estimation;

Eigen::Vector2d circle_point(int k) {
  return {40.0 + 12.0 * k, 3.0 * std::sin(0.1 * k)};
}

/// range(0): 0 = circular mean of the sigma points' headings (default), 1 = tangent mean.
void BM_LocalUkfPredictUpdate(benchmark::State& state) {
  UkfOptions options;
  options.angle_mean = state.range(0) == 0 ? AngleMean::kCircular : AngleMean::kTangent;
  UnscentedKalmanFilter<3> filter(options, uav_state_angles());
  filter.initialize(Vector<3>(40.0, 0.0, 0.0), Eigen::Vector3d(1.0, 1.0, 0.01).asDiagonal());
  const SmoothTurnProcess process{{12.0, 0.0}, 1.0, acda::model::MotionIntegrator::kPaperEuler};
  const Matrix<3> q = ProcessNoise{}.covariance();
  const GpsMeasurement<3> gps{1.0};
  int k = 0;
  for (auto _ : state) {
    filter.predict(process, q);
    benchmark::DoNotOptimize(filter.update(gps, circle_point(++k)));
  }
}
BENCHMARK(BM_LocalUkfPredictUpdate)->Arg(0)->Arg(1);

RemoteObservation observation_at(int k, bool gps, bool rssi) {
  RemoteObservation o;
  if (gps)
    o.gps_m = circle_point(k);
  if (rssi)
    o.rssi_dbm = -60.0;
  o.geometry = {Eigen::Vector2d(0.0, 0.0), 0.3, 3.0};
  return o;
}

void run_remote(benchmark::State& state, RemoteEstimator& estimator, bool gps, bool rssi) {
  estimator.initialize(acda::model::UavState(40.0, 0.0, 0.0), Eigen::Vector3d(1.0, 1.0, 0.01).asDiagonal());
  int k = 0;
  for (auto _ : state) {
    estimator.step(observation_at(++k, gps, rssi));
    benchmark::DoNotOptimize(estimator.state());
  }
}

/// The paper's MPCM-UKF (eq. 24, prior weights), as these benchmarks have always measured it.
SwitchingEstimatorOptions paper_switching_options() {
  SwitchingEstimatorOptions options;
  options.covariance_mixing = acda::estimation::CovarianceMixing::kPaper;
  options.branch_weighting = acda::estimation::BranchWeighting::kPrior;
  return options;
}

/// range(0) as above.
void BM_SwitchingStepMpcm3x3Gps(benchmark::State& state) {
  SwitchingEstimatorOptions options = paper_switching_options();
  options.ukf.angle_mean = state.range(0) == 0 ? AngleMean::kCircular : AngleMean::kTangent;
  RandomSwitchingEstimator estimator(options);
  run_remote(state, estimator, true, false);
}
BENCHMARK(BM_SwitchingStepMpcm3x3Gps)->Arg(0)->Arg(1);

void BM_SwitchingStepMpcm3x3Fused(benchmark::State& state) {
  RandomSwitchingEstimator estimator(paper_switching_options());
  run_remote(state, estimator, true, true);
}
BENCHMARK(BM_SwitchingStepMpcm3x3Fused);

void BM_ImmStepGps(benchmark::State& state) {
  ImmEstimator estimator;
  run_remote(state, estimator, true, false);
}
BENCHMARK(BM_ImmStepGps);

}  // namespace
