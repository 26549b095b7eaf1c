#include "acda/sim/position_bound.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/LU>

#include "acda/error.hpp"
#include "acda/estimation/rssi_information.hpp"

namespace acda::sim {

namespace {

using estimation::MeasurementMode;
using BoundState = Eigen::Matrix<double, 5, 1>;  // x, y, heading, speed, curvature
using BoundMatrix = Eigen::Matrix<double, 5, 5>;

constexpr int kRemoteUav = 1;

/// F of the bound's model at the true state and maneuver: eq. (4) (the simulator's Euler step) linearised,
/// and the maneuver's AR(1) coefficient a.
BoundMatrix transition_jacobian(const model::UavState& state, const model::Maneuver& maneuver, double step_s,
                                double a) {
  const double v = maneuver.speed_mps, c = std::cos(state[model::kStateHeading]),
               s = std::sin(state[model::kStateHeading]);
  BoundMatrix f = BoundMatrix::Identity();
  f(0, 2) = -v * step_s * s;
  f(0, 3) = step_s * c;
  f(1, 2) = v * step_s * c;
  f(1, 3) = step_s * s;
  f(2, 3) = maneuver.curvature_per_m * step_s;
  f(2, 4) = v * step_s;
  f(3, 3) = a;
  f(4, 4) = a;
  return f;
}

/// The Kalman update of the bound's covariance by a measurement of Jacobian `h` and noise covariance `r`
/// (the information form J + H^T R^-1 H, written so that no covariance is inverted).
template <int M>
void update(BoundMatrix& p, const Eigen::Matrix<double, M, 5>& h, const Eigen::Matrix<double, M, M>& r) {
  const Eigen::Matrix<double, M, M> innovation = h * p * h.transpose() + r;
  const Eigen::Matrix<double, 5, M> gain = p * h.transpose() * innovation.inverse();
  p -= gain * innovation * gain.transpose();
  p = 0.5 * (p + p.transpose());
}

double position_rms(const BoundMatrix& p) {
  return std::sqrt(std::max(p(0, 0) + p(1, 1), 0.0));
}

/// sqrt(mean over steps 1..K-1 of |estimate - truth|^2) of the position.
double track_rms(const std::vector<model::UavState>& track, const std::vector<model::UavState>& truth) {
  std::vector<double> errors;
  for (std::size_t k = 1; k < truth.size(); ++k)
    errors.push_back((track[k].head<2>() - truth[k].head<2>()).norm());
  return root_mean_square(errors);
}

}  // namespace

double root_mean_square(const std::vector<double>& values) {
  if (values.empty())
    return 0.0;
  double squares = 0.0;
  for (double v : values)
    squares += v * v;
  return std::sqrt(squares / static_cast<double>(values.size()));
}

PositionBoundTrack position_bound(const Scenario& scenario, const EstimationInputs& inputs,
                                  double fixed_separation_m) {
  const model::MobilityModel& mobility = scenario.uavs[kRemoteUav].mobility;
  const double a = std::exp(-mobility.switch_rate_per_s * scenario.step_s);
  BoundMatrix q = BoundMatrix::Zero();
  q(3, 3) = (1.0 - a * a) * mobility.speed_variance();
  q(4, 4) = (1.0 - a * a) * mobility.curvature_variance();
  BoundMatrix prior = BoundMatrix::Zero();
  prior.topLeftCorner<3, 3>() = inputs.initial_covariance;
  prior(3, 3) = mobility.speed_variance();
  prior(4, 4) = mobility.curvature_variance();
  const double gps_std = scenario.uavs[kRemoteUav].gps.noise_std_m;
  const Eigen::Matrix2d gps_noise = gps_std * gps_std * Eigen::Matrix2d::Identity();
  Eigen::Matrix<double, 2, 5> gps_jacobian = Eigen::Matrix<double, 2, 5>::Zero();
  gps_jacobian(0, 0) = gps_jacobian(1, 1) = 1.0;
  const estimation::RssiModel rssi = scenario_rssi(scenario);
  const Eigen::Matrix<double, 1, 1> rssi_noise(rssi.noise_std_db * rssi.noise_std_db);

  PositionBoundTrack bound;
  BoundMatrix gps_only = prior, fused = prior;
  const std::vector<StepRecord>& steps = inputs.realization.steps;
  const std::vector<estimation::RemoteObservation>& observations = inputs.observations[1];
  for (std::size_t k = 1; k < steps.size(); ++k) {
    const StepRecord& before = steps[k - 1];
    const BoundMatrix f =
        transition_jacobian(before.true_state[kRemoteUav], before.maneuver[kRemoteUav], scenario.step_s, a);
    gps_only = f * gps_only * f.transpose() + q;
    fused = f * fused * f.transpose() + q;
    const estimation::RemoteObservation& observation = observations[k - 1];
    if (observation.gps_m) {
      update<2>(gps_only, gps_jacobian, gps_noise);
      update<2>(fused, gps_jacobian, gps_noise);
    }
    if (observation.rssi_dbm) {
      // The RSSI's information at the truth: the true local position and both antennas' true headings.
      const StepRecord& now = steps[k];
      estimation::LinkGeometry geometry;
      geometry.local_position_m = now.true_state[0].head<2>();
      geometry.local_antenna_heading_rad = now.antenna_heading_rad[0];
      geometry.remote_antenna_heading_rad = now.antenna_heading_rad[kRemoteUav];
      Eigen::Matrix<double, 1, 5> rssi_jacobian = Eigen::Matrix<double, 1, 5>::Zero();
      Eigen::Vector2d remote = now.true_state[kRemoteUav].head<2>();
      const Eigen::Vector2d towards = remote - geometry.local_position_m;
      if (fixed_separation_m > 0.0 && towards.norm() > 0.0)
        remote = geometry.local_position_m + fixed_separation_m / towards.norm() * towards;
      rssi_jacobian.head<2>() = estimation::rssi_position_gradient(rssi, geometry, remote);
      update<1>(fused, rssi_jacobian, rssi_noise);
    }
    bound.gps_only_m.push_back(position_rms(gps_only));
    bound.fused_m.push_back(position_rms(fused));
  }
  return bound;
}

void PositionBoundOptions::validate(const std::string& prefix) const {
  estimation.validate(prefix);
  if (!(fixed_separation_m >= 0.0) || !std::isfinite(fixed_separation_m))
    throw InvalidArgument(prefix + "fixed_separation_m", std::to_string(fixed_separation_m),
                          "must be finite and >= 0");
  if (fixed_separation_m > 0.0 && !estimation.remote_estimators.empty())
    throw InvalidArgument(prefix + "remote_estimators", std::to_string(estimation.remote_estimators.size()),
                          "must be empty with a fixed separation (the estimators fly the real geometry)");
  for (const std::string& name : estimation.remote_estimators) {
    const std::vector<MeasurementMode>& modes =
        remote_estimator_registry().factory(prefix + "remote_estimators", name).modes;
    for (MeasurementMode mode : {MeasurementMode::kGps, MeasurementMode::kFused})
      if (std::find(modes.begin(), modes.end(), mode) == modes.end())
        throw InvalidArgument(prefix + "remote_estimators", "\"" + name + "\"",
                              "must run in GPS-only and in fused mode (the bound's two rows)");
  }
}

PositionBoundResult run_position_bound_study(const Scenario& scenario, const PositionBoundOptions& options,
                                             const IndexProgress& progress) {
  scenario.validate();
  options.validate();
  validate_estimation_scenario(scenario, options.estimation);
  const EstimationStudyOptions& study = options.estimation;
  const std::size_t realizations = static_cast<std::size_t>(study.realizations);
  const std::size_t estimators = study.remote_estimators.size();
  PositionBoundResult result;
  result.bound_gps_only_m.resize(realizations);
  result.bound_fused_m.resize(realizations);
  std::vector<double> separations(realizations);
  result.measured.resize(estimators);
  for (std::size_t e = 0; e < estimators; ++e) {
    result.measured[e].estimator = study.remote_estimators[e];
    result.measured[e].gps_only_m.resize(realizations);
    result.measured[e].fused_m.resize(realizations);
  }
  for (std::size_t r = 0; r < realizations; ++r)
    result.seeds.push_back(study.first_seed + r);
  for_each_index(
      study.realizations, study.jobs,
      [&](int index) {
        const std::size_t r = static_cast<std::size_t>(index);
        const EstimationInputs inputs = make_estimation_inputs(scenario, study, result.seeds[r]);
        const PositionBoundTrack bound = position_bound(scenario, inputs, options.fixed_separation_m);
        separations[r] = inputs.mean_separation_m;
        result.bound_gps_only_m[r] = root_mean_square(bound.gps_only_m);
        result.bound_fused_m[r] = root_mean_square(bound.fused_m);
        for (std::size_t e = 0; e < estimators; ++e)
          for (MeasurementMode mode : {MeasurementMode::kGps, MeasurementMode::kFused}) {
            const auto estimator =
                make_study_estimator(study.remote_estimators[e], scenario, study, result.seeds[r]);
            const std::vector<model::UavState> track = estimation::estimate_track(
                *estimator, inputs.initial_mean, inputs.initial_covariance, inputs.observations[1], mode);
            (mode == MeasurementMode::kGps ? result.measured[e].gps_only_m : result.measured[e].fused_m)[r] =
                track_rms(track, inputs.remote_truth);
          }
      },
      progress);
  result.bound_gps_only = mean_with_error(result.bound_gps_only_m);
  result.bound_fused = mean_with_error(result.bound_fused_m);
  result.bound_ratio = result.bound_fused.mean / result.bound_gps_only.mean;
  result.mean_separation_m = mean_with_error(separations);
  for (MeasuredRmsRow& row : result.measured) {
    row.gps_only = mean_with_error(row.gps_only_m);
    row.fused = mean_with_error(row.fused_m);
    row.ratio = row.fused.mean / row.gps_only.mean;
  }
  return result;
}

}  // namespace acda::sim
