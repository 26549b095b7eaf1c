#include "acda/estimation/imm_estimator.hpp"

#include <cmath>
#include <span>
#include <sstream>
#include <vector>

#include "acda/estimation/gaussian_mixture.hpp"
#include "acda/require.hpp"

namespace acda::estimation {

namespace {

/// Scales row and column i of `covariance` so that its variance is at most cap[i] (D P D, D diagonal and
/// positive: the matrix stays positive definite and the correlations are kept).
void cap_variances(Matrix<5>& covariance, const Vector<5>& cap) {
  Vector<5> scale = Vector<5>::Ones();
  for (int i = 0; i < 5; ++i)
    if (covariance(i, i) > cap[i])
      scale[i] = std::sqrt(cap[i] / covariance(i, i));
  covariance = scale.asDiagonal() * covariance * scale.asDiagonal();
}

constexpr int kSpeed = 3;
constexpr int kTurnRate = 4;
constexpr int kConstantVelocity = 0;

AngleComponents<5> imm_state_angles() {
  return AngleComponents<5>::only(model::kStateHeading);
}

/// eq. (4) with speed and turn rate taken from the state; CV holds the turn rate at 0.
struct TurnProcess {
  bool constant_velocity;
  double step_s;
  model::MotionIntegrator integrator;
  Vector<5> operator()(const Vector<5>& x) const {
    const double speed = x[kSpeed];
    const double turn_rate = constant_velocity ? 0.0 : x[kTurnRate];
    const model::Maneuver maneuver{speed, speed != 0.0 ? turn_rate / speed : 0.0};
    Vector<5> next;
    next.head<3>() = model::step_smooth_turn(x.head<3>(), maneuver, step_s, integrator);
    next[kSpeed] = speed;
    next[kTurnRate] = turn_rate;
    return next;
  }
};

}  // namespace

UkfOptions ImmOptions::default_ukf() {
  UkfOptions options;
  options.sigma_points.kappa = 0.0;
  return options;
}

void ImmOptions::validate(const std::string& prefix) const {
  require_positive(prefix + "step_s", step_s);
  for (int m = 0; m < 2; ++m) {
    const std::string index = "[" + std::to_string(m) + "]";
    const double stay = stay_probability[static_cast<std::size_t>(m)];
    if (!(stay > 0.0 && stay < 1.0))
      throw InvalidArgument(prefix + "stay_probability" + index, to_text(stay), "must be in (0, 1)");
    require_in_range(prefix + "initial_model_probability" + index,
                     initial_model_probability[static_cast<std::size_t>(m)], 0.0, 1.0);
  }
  const double total = initial_model_probability[0] + initial_model_probability[1];
  if (std::abs(total - 1.0) > 1e-9)
    throw InvalidArgument(prefix + "initial_model_probability", to_text(total), "must sum to 1");
  require_positive(prefix + "position_std_m", position_std_m);
  require_positive(prefix + "heading_std_rad", heading_std_rad);
  require_positive(prefix + "speed_std_mps", speed_std_mps);
  require_positive(prefix + "turn_rate_std_radps", turn_rate_std_radps);
  require_positive(prefix + "cv_turn_rate_std_radps", cv_turn_rate_std_radps);
  mobility.validate(prefix + "mobility.");
  require_positive(prefix + "gps_noise_std_m", gps_noise_std_m);
  rssi.validate(prefix + "rssi.");
  ukf.validate(5, prefix + "ukf.");
}

std::string ImmSummary::report() const {
  std::ostringstream out;
  out << "steps: " << steps << "\npredict-only steps: " << predict_only_steps
      << "\nrejected measurements (NaN/Inf): " << rejected_measurements
      << "\nscreened RSSI values: " << screened_rssi
      << "\nmean model probability (cv, ct): " << mean_model_probability[0] << ", "
      << mean_model_probability[1] << "\n"
      << ukf.report();
  return out.str();
}

ImmEstimator::ImmEstimator(const ImmOptions& options)
    : options_((options.validate(), options)), ukf_(options.ukf, imm_state_angles()) {
  for (int m = 0; m < 2; ++m) {
    const double turn_std =
        m == kConstantVelocity ? options_.cv_turn_rate_std_radps : options_.turn_rate_std_radps;
    process_noise_[static_cast<std::size_t>(m)] =
        Vector<5>(options_.position_std_m * options_.position_std_m,
                  options_.position_std_m * options_.position_std_m,
                  options_.heading_std_rad * options_.heading_std_rad,
                  options_.speed_std_mps * options_.speed_std_mps, turn_std * turn_std)
            .asDiagonal();
  }
}

void ImmEstimator::initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance) {
  const model::MobilityModel& m = options_.mobility;
  const double speed = m.mean_speed_mps();
  const double speed_variance = m.speed_variance();
  const double turn_rate = speed * m.mean_curvature_per_m();
  const double turn_rate_variance = std::pow(speed * m.curvature_spread_per_m(), 2) + 1e-6;
  Gaussian<5> start;
  start.mean << add<3>(mean, Vector<3>::Zero(), AngleComponents<3>::only(model::kStateHeading)), speed,
      turn_rate;
  start.covariance = Matrix<5>::Zero();
  start.covariance.topLeftCorner<3, 3>() = covariance;
  start.covariance(kSpeed, kSpeed) = speed_variance;
  start.covariance(kTurnRate, kTurnRate) = turn_rate_variance;
  constexpr double kUniformAngleVariance = 3.289868133696453;  // pi^2 / 3
  variance_cap_ << std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
      kUniformAngleVariance, speed_variance, turn_rate_variance;
  models_ = {start, start};
  models_[kConstantVelocity].mean[kTurnRate] = 0.0;
  probability_ = options_.initial_model_probability;
  combined_ = start;
  rssi_screen_.reset();
}

void ImmEstimator::step(const RemoteObservation& observation) {
  advance_with<5>(observation, options_.rssi, options_.gps_noise_std_m, rssi_screen_, rejected_measurements_,
                  predict_only_steps_, [this](const auto* model, const auto* z) { advance(model, z); });
}

template <class Model>
void ImmEstimator::advance(const Model* model, const Vector<Model::kSize>* z) {
  ++steps_;
  const AngleComponents<5> angles = imm_state_angles();
  const std::array<double, 2>& stay = options_.stay_probability;
  const double transition[2][2] = {{stay[0], 1.0 - stay[0]}, {1.0 - stay[1], stay[1]}};  // [from][to]
  const std::vector<Gaussian<5>> previous(models_.begin(), models_.end());
  std::array<double, 2> predicted_probability{};
  std::array<double, 2> log_likelihood{};
  for (int to = 0; to < 2; ++to) {
    Eigen::Vector2d mixing;
    for (int from = 0; from < 2; ++from)
      mixing[from] = transition[from][to] * probability_[static_cast<std::size_t>(from)];
    predicted_probability[static_cast<std::size_t>(to)] = mixing.sum();
    mixing /= mixing.sum();
    Gaussian<5> start = mix_gaussians<5>(previous, mixing, angles, CovarianceMixing::kMomentMatched);
    const auto points = ukf_.sigma_points_of(start);
    Gaussian<5>& estimate = models_[static_cast<std::size_t>(to)];
    estimate = ukf_.propagate(start, points,
                              TurnProcess{to == kConstantVelocity, options_.step_s, options_.integrator},
                              process_noise_[static_cast<std::size_t>(to)]);
    cap_variances(estimate.covariance, variance_cap_);
  }
  if (model != nullptr) {  // both models' updates, gated together
    const std::array<Gaussian<5>*, 2> hypotheses{&models_[0], &models_[1]};
    ukf_.correct_together(std::span<Gaussian<5>* const>(hypotheses), *model, *z,
                          std::span<double>(log_likelihood));
  }
  const double top = std::max(log_likelihood[0], log_likelihood[1]);
  double total = 0.0;
  for (int m = 0; m < 2; ++m) {
    probability_[static_cast<std::size_t>(m)] = predicted_probability[static_cast<std::size_t>(m)] *
                                                std::exp(log_likelihood[static_cast<std::size_t>(m)] - top);
    total += probability_[static_cast<std::size_t>(m)];
  }
  for (int m = 0; m < 2; ++m) {
    probability_[static_cast<std::size_t>(m)] /= total;
    probability_sum_[static_cast<std::size_t>(m)] += probability_[static_cast<std::size_t>(m)];
  }
  combined_ = mix_gaussians<5>(std::vector<Gaussian<5>>(models_.begin(), models_.end()),
                               Eigen::Vector2d(probability_[0], probability_[1]), angles,
                               CovarianceMixing::kMomentMatched);
}

ImmSummary ImmEstimator::summary() const {
  ImmSummary s;
  s.steps = steps_;
  s.predict_only_steps = predict_only_steps_;
  s.rejected_measurements = rejected_measurements_;
  s.screened_rssi = rssi_screen_.screened();
  if (steps_ > 0)
    s.mean_model_probability = {probability_sum_[0] / steps_, probability_sum_[1] / steps_};
  s.ukf = ukf_.summary();
  return s;
}

}  // namespace acda::estimation
