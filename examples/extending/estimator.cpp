// A remote estimator of your own: the remote's last GPS fix carried on at the velocity of its last two
// fixes (dead reckoning while GPS is denied). Registered by name, it gets rows of Table I (the library's
// estimation study) beside the library's estimators, on the same realisations.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "acda/estimation/remote_estimator.hpp"
#include "acda/sim/estimation_study.hpp"

namespace {

class GpsDeadReckoning final : public acda::estimation::RemoteEstimator {
 public:
  GpsDeadReckoning(double gps_noise_std_m, double step_s)
      : gps_noise_std_m_(gps_noise_std_m), step_s_(step_s) {}
  std::string name() const override { return "gps dead reckoning"; }
  void initialize(const acda::model::UavState& mean, const Eigen::Matrix3d& covariance) override {
    state_ = mean;
    covariance_ = covariance;
    last_fix_.reset();
    steps_since_fix_ = 0;
    velocity_mps_.setZero();
  }
  void step(const acda::estimation::RemoteObservation& observation) override {
    const bool fix = observation.gps_m && observation.gps_m->allFinite();  // a NaN fix is no fix
    ++steps_since_fix_;
    if (!fix) {  // predict only: carry on at the last velocity, the position spread growing with it
      state_.head<2>() += step_s_ * velocity_mps_;
      covariance_.topLeftCorner<2, 2>() += Eigen::Matrix2d::Identity() * (4.0 * step_s_ * step_s_);
      return;
    }
    if (last_fix_)  // over the steps since the last fix: a whole GPS-denied window after one
      velocity_mps_ = (*observation.gps_m - *last_fix_) / (steps_since_fix_ * step_s_);
    last_fix_ = *observation.gps_m;
    steps_since_fix_ = 0;
    state_.head<2>() = *observation.gps_m;
    if (velocity_mps_.squaredNorm() > 0.0)
      state_[2] = std::atan2(velocity_mps_.y(), velocity_mps_.x());
    covariance_ =
        Eigen::Vector3d(gps_noise_std_m_ * gps_noise_std_m_, gps_noise_std_m_ * gps_noise_std_m_, 0.1)
            .asDiagonal();
  }
  acda::model::UavState state() const override { return state_; }
  Eigen::Matrix3d covariance() const override { return covariance_; }
  std::string report() const override { return "velocity: from the last two fixes"; }

 private:
  double gps_noise_std_m_, step_s_;
  acda::model::UavState state_ = acda::model::UavState::Zero();
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Identity();
  std::optional<Eigen::Vector2d> last_fix_;
  int steps_since_fix_ = 0;
  Eigen::Vector2d velocity_mps_ = Eigen::Vector2d::Zero();
};

}  // namespace

int main() {
  using namespace acda;
  sim::RemoteEstimatorFactory factory;
  factory.make = [](const sim::RemoteEstimatorRequest& request) {
    const sim::UavConfig& remote = request.scenario.uavs[1];  // the remote UAV: its GPS noise
    return std::make_unique<GpsDeadReckoning>(remote.gps.noise_std_m, request.scenario.step_s);
  };
  factory.modes = {estimation::MeasurementMode::kGps};  // it uses no RSSI: one row, with GPS
  sim::remote_estimator_registry().add("gps dead reckoning", "the last fix, carried on at its velocity",
                                       factory);

  // Table I's study (acda estimate) with it beside the raw GPS and the paper's MPCM-UKF, with GPS denied
  // between 20 s and 30 s so that the dead reckoning has something to do.
  sim::Scenario scenario;
  scenario.uavs[1].gps.denied_windows = {{20.0, 30.0}};
  sim::EstimationStudyOptions study;
  study.realizations = 4;
  study.remote_estimators = {"raw gps", "mpcm-ukf paper", "gps dead reckoning"};
  const sim::EstimationStudyResult result = sim::run_estimation_study(scenario, study);
  for (const sim::EstimationRow& row : result.rows)
    std::printf("estimator %s (%s): mean error %.2f +- %.2f m\n", row.key.estimator.c_str(),
                sim::mode_label(row.key).c_str(), row.error_m.mean, row.error_m.standard_error);
  return 0;
}
