#pragma once
// Reference: the interacting-multiple-model estimator a tracking engineer would pick (Blom & Bar-Shalom),
// with two UKFs on the common state [x, y, heading, speed, turn_rate]:
//   constant velocity (CV): heading and speed held, turn rate forced to 0;
//   coordinated turn (CT):  heading advances by turn_rate * delta (eq. 4 with omega in the state);
// speed and turn rate follow random walks (the process noise below, our choice), their variances capped at
// the spread the mobility model allows (the speed's and turn rate's prior of initialize, the heading's at a
// uniform angle's): without measurements (a gap of minutes) a random walk's variance grows without bound,
// and sigma points at speeds of +-30 m/s keep the filter off the track long after the fixes return. Mixing
// and output are
// moment-matched, with the heading mixed on the circle (circular mean, wrapped spreads), unlike FilterPy's
// IMM.
#include <array>
#include <limits>
#include <string>

#include <Eigen/Core>

#include "acda/estimation/measurement_models.hpp"
#include "acda/estimation/remote_estimator.hpp"
#include "acda/estimation/ukf.hpp"

namespace acda::estimation {

/// The options of the IMM reference estimator (ImmEstimator).
struct ImmOptions {
  double step_s = 1.0;  ///< > 0
  /// How the state is advanced over a step.
  model::MotionIntegrator integrator = model::MotionIntegrator::kPaperEuler;
  /// Probability that each model stays in force over one step, in (0, 1): CV, then CT.
  std::array<double, 2> stay_probability{0.8, 0.8};
  std::array<double, 2> initial_model_probability{0.5, 0.5};  ///< sums to 1
  // Process noise, standard deviations per step (> 0).
  double position_std_m = 0.05;          ///< m per step.
  double heading_std_rad = 0.01;         ///< rad per step.
  double speed_std_mps = 0.5;            ///< m/s per step: the speed's random walk.
  double turn_rate_std_radps = 0.05;     ///< CT's random walk of the turn rate
  double cv_turn_rate_std_radps = 1e-4;  ///< keeps CV's covariance positive definite
  /// Prior of speed and turn rate at initialize: the mobility model's pdfs (speed U[min, max], turn rate
  /// speed * curvature).
  model::MobilityModel mobility;
  double gps_noise_std_m = 1.0;  ///< > 0
  RssiModel rssi;                ///< the RSSI measurement model (the radio, both antennas, the noise).
  /// Sigma points on 5 states: Julier's kappa = 3 - n would give the centre a negative weight, so kappa = 0.
  UkfOptions ukf = default_ukf();
  /// UkfOptions with kappa = 0 (see `ukf`).
  static UkfOptions default_ukf();
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix = "imm.") const;
};

/// The counts of an ImmEstimator.
struct ImmSummary {
  long steps = 0;                  ///< step() calls.
  long predict_only_steps = 0;     ///< steps with no usable measurement: the prediction alone.
  long rejected_measurements = 0;  ///< non-finite GPS fixes or RSSI values, dropped.
  long screened_rssi = 0;          ///< RSSI values dropped by the outlier screen (rssi_screen.hpp)
  std::array<double, 2> mean_model_probability{0.0, 0.0};  ///< CV, CT, averaged over steps
  UkfSummary ukf;  ///< the counts of the UKF steps (repairs, gated parts, recoveries).
  /// Every count, on one line.
  std::string report() const;
};

/// Reference: the interacting-multiple-model estimator (Blom & Bar-Shalom) of two UKFs, constant velocity
/// and coordinated turn, on the state [x, y, heading, speed, turn_rate].
class ImmEstimator final : public RemoteEstimator {
 public:
  /// [x, y, heading, speed, turn_rate].
  using State = Vector<5>;
  /// Validates `options` (throws acda::InvalidArgument naming the field).
  explicit ImmEstimator(const ImmOptions& options = {});

  std::string name() const override { return "imm (cv + ct ukf)"; }
  void initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance) override;
  void step(const RemoteObservation& observation) override;
  model::UavState state() const override { return combined_.mean.head<3>(); }
  Eigen::Matrix3d covariance() const override { return combined_.covariance.topLeftCorner<3, 3>(); }
  std::string report() const override { return summary().report(); }

  /// The models' probabilities: CV, CT.
  const std::array<double, 2>& model_probability() const { return probability_; }
  /// The moment-matched combination of the two models (5 states).
  const Gaussian<5>& combined() const { return combined_; }
  /// The counts so far.
  ImmSummary summary() const;

 private:
  template <class Model>
  void advance(const Model* model, const Vector<Model::kSize>* z);

  ImmOptions options_;
  UnscentedKalmanFilter<5> ukf_;
  std::array<Matrix<5>, 2> process_noise_;
  /// The largest variance of each state component (+inf for the positions), set at initialize.
  Vector<5> variance_cap_ = Vector<5>::Constant(std::numeric_limits<double>::infinity());
  std::array<Gaussian<5>, 2> models_;
  std::array<double, 2> probability_{0.5, 0.5};
  Gaussian<5> combined_;
  std::array<double, 2> probability_sum_{0.0, 0.0};
  long steps_ = 0, predict_only_steps_ = 0, rejected_measurements_ = 0;
  RssiScreen rssi_screen_{options_.rssi.screen};
};

}  // namespace acda::estimation
