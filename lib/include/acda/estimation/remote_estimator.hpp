#pragma once
// The interface of every estimator of the remote UAV's state [x, y, heading] (the paper's MPCM-UKF, the
// particle filter, the IMM and raw GPS references, a user's own), so that all run on the same data.
//
// At each step the local UAV has the remote GPS fix (over the link, absent when denied) and its RSSI. The
// measurement mode says which of the two an estimator may use (Table I's columns); an estimator uses what
// its observation holds: both -> the fused update, one -> that update, none -> a predict-only step.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "acda/choice.hpp"
#include "acda/estimation/measurement_models.hpp"
#include "acda/model/mobility.hpp"

namespace acda::estimation {

/// Which of the remote's measurements an estimator may use (Table I's columns): kGps, the GPS fix only;
/// kRssi, the RSSI only (GPS-denied); kFused, both.
enum class MeasurementMode { kGps, kRssi, kFused };
/// "gps", "rssi", "fused" (the names of its ChoiceNames below).
std::string to_string(MeasurementMode mode);

}  // namespace acda::estimation

template <>
/// The names of MeasurementMode's values, as tables and the Python module write them.
struct acda::ChoiceNames<acda::estimation::MeasurementMode> {
  /// The enum.
  using MeasurementMode = acda::estimation::MeasurementMode;
  /// Each mode with its name.
  static constexpr std::pair<MeasurementMode, std::string_view> entries[] = {
      {MeasurementMode::kGps, "gps"}, {MeasurementMode::kRssi, "rssi"}, {MeasurementMode::kFused, "fused"}};
};

namespace acda::estimation {

/// What the local UAV has at one step about the remote UAV.
struct RemoteObservation {
  std::optional<Eigen::Vector2d> gps_m;  ///< the remote UAV's GPS fix
  std::optional<double> rssi_dbm;        ///< RSSI measured at the local UAV
  LinkGeometry geometry;                 ///< what the RSSI depends on besides the remote position
};

/// The observation with only what `mode` allows.
RemoteObservation restrict_to(const RemoteObservation& observation, MeasurementMode mode);

/// The interface of every estimator of the remote UAV's state [x, y, heading] (m, m, rad).
class RemoteEstimator {
 public:
  virtual ~RemoteEstimator() = default;
  /// The estimator's name as tables print it.
  virtual std::string name() const = 0;
  /// Step 1: the estimate at step 0 (before any measurement).
  virtual void initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance) = 0;
  /// From step k-1 to k with the step-k observation.
  virtual void step(const RemoteObservation& observation) = 0;
  /// The estimate [x, y, heading] (m, m, rad) after the last step.
  virtual model::UavState state() const = 0;
  /// Its covariance (m^2, rad^2).
  virtual Eigen::Matrix3d covariance() const = 0;
  /// What the estimator did, one "name: value" per line.
  virtual std::string report() const = 0;
  /// The remote's maneuver the estimator takes to be in force over the coming step (a controller's
  /// look-ahead input); nullopt (the default) when it tracks no maneuver.
  virtual std::optional<model::Maneuver> maneuver_estimate() const { return std::nullopt; }
  /// Replaces the RSSI model of the updates from the next step on (a learned model in place of the
  /// first), keeping the estimate. The default ignores it: for an estimator that uses no RSSI. Throws
  /// acda::InvalidArgument naming the field when `rssi` is out of range.
  virtual void set_rssi_model(const RssiModel& rssi) { static_cast<void>(rssi); }
};

/// Runs `estimator` from `initial` over `observations` (steps 1..K; step 0 is the initial estimate), each
/// restricted to `mode`; returns the K + 1 estimates.
std::vector<model::UavState> estimate_track(RemoteEstimator& estimator, const model::UavState& initial_mean,
                                            const Eigen::Matrix3d& initial_covariance,
                                            const std::vector<RemoteObservation>& observations,
                                            MeasurementMode mode);

/// One step of an estimator on state size N: calls `advance(&model, &z)` with the GPS, RSSI or fused model
/// the observation calls for, or `advance(nullptr, nullptr)` (typed as the GPS model) when no usable
/// measurement is left, counted in `predict_only`. Non-finite GPS or RSSI values are dropped and counted in
/// `rejected`; finite RSSI values go through `screen` (rssi_screen.hpp), which counts those it drops.
template <int N, class Advance>
void advance_with(const RemoteObservation& observation, const RssiModel& rssi, double gps_noise_std_m,
                  RssiScreen& screen, long& rejected, long& predict_only, Advance&& advance) {
  const bool gps = observation.gps_m.has_value() && observation.gps_m->allFinite();
  const bool rssi_finite = observation.rssi_dbm.has_value() && std::isfinite(*observation.rssi_dbm);
  rejected += (observation.gps_m && !gps ? 1 : 0) + (observation.rssi_dbm && !rssi_finite ? 1 : 0);
  const bool rssi_usable = rssi_finite && screen.admit(*observation.rssi_dbm);
  const GpsMeasurement<N> gps_model{gps_noise_std_m};
  const RssiMeasurement<N> rssi_model{&rssi, observation.geometry};
  if (gps && rssi_usable) {
    const FusedMeasurement<N> fused{gps_model, rssi_model};
    const Vector<3> z(observation.gps_m->x(), observation.gps_m->y(), *observation.rssi_dbm);
    advance(&fused, &z);
  } else if (gps) {
    const Vector<2> z = *observation.gps_m;
    advance(&gps_model, &z);
  } else if (rssi_usable) {
    const Vector<1> z(*observation.rssi_dbm);
    advance(&rssi_model, &z);
  } else {
    ++predict_only;
    advance(static_cast<const GpsMeasurement<N>*>(nullptr), static_cast<const Vector<2>*>(nullptr));
  }
}

}  // namespace acda::estimation
