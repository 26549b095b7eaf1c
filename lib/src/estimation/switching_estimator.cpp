#include "acda/estimation/switching_estimator.hpp"

#include "acda/estimation/maneuver_uncertainty.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <sstream>
#include <type_traits>
#include <vector>

#include "acda/require.hpp"
#include "acda/uq/batch_math.hpp"
#include "acda/uq/distributions.hpp"
#include "acda/uq/mpcm.hpp"

namespace acda::estimation {

namespace {

/// log sum_j exp(a_j) without overflow.
double log_sum_exp(const Eigen::VectorXd& a) {
  const double top = a.maxCoeff();
  return top + std::log((a.array() - top).exp().sum());
}

}  // namespace

std::string to_string(BranchWeighting weighting) {
  return std::string(choice_text(weighting)) + " weights";
}

void SwitchingEstimatorOptions::validate(const std::string& prefix) const {
  validate_switching_model(prefix, mobility, step_s, switch_probability);
  process_noise.validate(prefix + "process_noise.");
  require_positive(prefix + "gps_noise_std_m", gps_noise_std_m);
  rssi.validate(prefix + "rssi.");
  ukf.validate(3, prefix + "ukf.");
}

std::string SwitchingEstimatorSummary::report() const {
  std::ostringstream out;
  out << "new-maneuver point set: " << point_set << " (" << new_maneuver_points << " points)"
      << "\nswitch probability: " << switch_probability << "\nsteps: " << steps
      << "\npredict-only steps: " << predict_only_steps << "\nbranch UKF steps: " << branch_steps
      << "\nrejected measurements (NaN/Inf): " << rejected_measurements
      << "\nscreened RSSI values: " << screened_rssi << "\n"
      << ukf.report();
  return out.str();
}

RandomSwitchingEstimator::RandomSwitchingEstimator(const SwitchingEstimatorOptions& options)
    : options_((options.validate(), options)),
      ukf_(options.ukf, uav_state_angles()),
      process_noise_(options.process_noise.covariance()) {
  const auto backend = maneuver_backend_or_default(options_.backend);
  new_maneuvers_ = backend->generate(options_.mobility.maneuver_distribution());  // Step 2, once
  point_set_name_ = backend->name();
  switched_branches_.resize(static_cast<std::size_t>(new_maneuvers_.size()));
  switched_log_likelihood_ = Eigen::VectorXd::Zero(new_maneuvers_.size());
  switch_probability_ = options_.mobility.switch_probability(options_.step_s, options_.switch_probability);
  estimate_.covariance = Matrix<3>::Identity();
}

std::string RandomSwitchingEstimator::name() const {
  return "mpcm-ukf (" + point_set_name_ + ", " + to_string(options_.covariance_mixing) + ", " +
         to_string(options_.branch_weighting) + ")";
}

void RandomSwitchingEstimator::initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance) {
  estimate_.mean = add<3>(mean, Vector<3>::Zero(), uav_state_angles());
  estimate_.covariance = covariance;
  earlier_mean_.reset();
  rssi_screen_.reset();
}

void RandomSwitchingEstimator::set_rssi_model(const RssiModel& rssi) {
  options_.rssi = keeping_screen(rssi, options_.rssi);
}

model::Maneuver RandomSwitchingEstimator::remark1_maneuver() const {
  if (!earlier_mean_) {  // no two estimates yet: the mean maneuver of the pdfs
    return {options_.mobility.mean_speed_mps(), options_.mobility.mean_curvature_per_m()};
  }
  const Vector<3>& earlier = *earlier_mean_;
  const double speed = (estimate_.mean.head<2>() - earlier.head<2>()).norm() / options_.step_s;
  const double turn_rate =
      model::angle_difference(estimate_.mean[model::kStateHeading], earlier[model::kStateHeading]) /
      options_.step_s;  // papers/liu2020/README.md: the heading phi, and the difference wrapped
  model::Maneuver maneuver{speed, speed > 0.0 ? turn_rate / speed : 0.0};
  if (options_.clamp_estimated_maneuver) {
    const model::MobilityModel& m = options_.mobility;
    const uq::Support speed = m.speed_support();
    maneuver.speed_mps = std::clamp(maneuver.speed_mps, speed.lower, speed.upper);
    maneuver.curvature_per_m =
        std::clamp(maneuver.curvature_per_m, m.mean_curvature_per_m() - 4.0 * m.curvature_spread_per_m(),
                   m.mean_curvature_per_m() + 4.0 * m.curvature_spread_per_m());
  }
  return maneuver;
}

void RandomSwitchingEstimator::branch_weights(const Eigen::VectorXd& prior,
                                              const Eigen::VectorXd& log_likelihood,
                                              Eigen::VectorXd& log_weight, Eigen::VectorXd& weights) const {
  if (options_.branch_weighting == BranchWeighting::kPrior || (prior.array() < 0.0).any()) {
    weights = prior / prior.sum();  // negative (unscented) weights are no probabilities: kept as they are
    return;
  }
  log_weight = prior.array().log().matrix() + log_likelihood;
  weights = (log_weight.array() - log_sum_exp(log_weight)).exp().matrix();
}

void RandomSwitchingEstimator::step(const RemoteObservation& observation) {
  advance_with<3>(observation, options_.rssi, options_.gps_noise_std_m, rssi_screen_, rejected_measurements_,
                  predict_only_steps_, [this](const auto* model, const auto* z) { advance(model, z); });
}

template <class Model>
void RandomSwitchingEstimator::advance(const Model* model, const Vector<Model::kSize>* z) {
  ++steps_;
  previous_maneuver_ = given_maneuver_ ? *given_maneuver_ : remark1_maneuver();
  Gaussian<3> prior = estimate_;
  const auto points = ukf_.sigma_points_of(prior);
  const bool switching = switch_probability_ > 0.0;
  // Every branch steps the same points: the trig of their headings is taken once, that of the branches'
  // turns in one call (the unchanged branch's first).
  constexpr Eigen::Index kCount = std::decay_t<decltype(points)>::ColsAtCompileTime;
  std::array<double, kCount> headings, heading_sines, heading_cosines;
  for (Eigen::Index j = 0; j < kCount; ++j)
    headings[static_cast<std::size_t>(j)] = points(model::kStateHeading, j);
  uq::batch_sincos(headings.data(), heading_sines.data(), heading_cosines.data(), kCount);
  const Eigen::Index branch_count = 1 + (switching ? new_maneuvers_.size() : 0);
  turns_.resize(branch_count);
  turns_[0] = previous_maneuver_.turn_rate_radps() * options_.step_s;
  for (Eigen::Index j = 1; j < branch_count; ++j)
    turns_[j] =
        model::Maneuver{new_maneuvers_.points(0, j - 1), new_maneuvers_.points(1, j - 1)}.turn_rate_radps() *
        options_.step_s;
  turn_sines_.resize(branch_count);
  turn_cosines_.resize(branch_count);
  uq::batch_sincos(turns_.data(), turn_sines_.data(), turn_cosines_.data(), branch_count);
  const auto predict = [&](const model::Maneuver& maneuver, Eigen::Index branch) {
    ++branch_steps_;
    const SmoothTurnTrig trig{heading_sines.data(), heading_cosines.data(), turn_sines_[branch],
                              turn_cosines_[branch]};
    return ukf_.propagate(prior, points,
                          SmoothTurnProcess{maneuver, options_.step_s, options_.integrator, &trig},
                          process_noise_);
  };
  Gaussian<3> unchanged = predict(previous_maneuver_, 0);  // Step 3
  if (switching)
    for (Eigen::Index j = 0; j < new_maneuvers_.size(); ++j)  // Step 4 (a)
      switched_branches_[static_cast<std::size_t>(j)] =
          predict({new_maneuvers_.points(0, j), new_maneuvers_.points(1, j)}, 1 + j);
  // The measurement update of every branch, gated together: log_likelihood[0] is the unchanged branch's.
  std::vector<Gaussian<3>*>& branches = branch_pointers_;  // a member: its capacity is kept
  branches.assign(1, &unchanged);
  if (switching)
    for (Gaussian<3>& branch : switched_branches_)
      branches.push_back(&branch);
  Eigen::VectorXd& log_likelihood = branch_log_likelihood_;
  log_likelihood.setZero(static_cast<Eigen::Index>(branches.size()));
  // Prior weights read no likelihood: none is computed (each takes a log).
  const bool likelihoods_read = options_.branch_weighting == BranchWeighting::kPosterior;
  if (model != nullptr)
    ukf_.correct_together(
        std::span<Gaussian<3>* const>(branches), *model, *z,
        likelihoods_read ? std::span<double>(log_likelihood.data(), branches.size()) : std::span<double>());
  const double unchanged_log_likelihood = log_likelihood[0];
  if (switching) {
    switched_log_likelihood_ = log_likelihood.tail(new_maneuvers_.size());
    const AngleComponents<3> angles = uav_state_angles();
    branch_weights(new_maneuvers_.weights, switched_log_likelihood_, log_weights_, point_weights_);
    const Gaussian<3> switched = mix_gaussians<3>(switched_branches_, point_weights_, angles,
                                                  options_.covariance_mixing);  // Step 4 (b)-(c)
    // The switched hypothesis' likelihood: the point set's mean of its branches' likelihoods (prior weights
    // do not read it).
    double switched_log_likelihood = 0.0;
    if (options_.branch_weighting == BranchWeighting::kPosterior) {
      prior_point_weights_ = new_maneuvers_.weights / new_maneuvers_.weights.sum();
      if ((prior_point_weights_.array() > 0.0).all()) {
        log_terms_ = prior_point_weights_.array().log().matrix() + switched_log_likelihood_;
        switched_log_likelihood = log_sum_exp(log_terms_);
      }
    }
    hypothesis_prior_.resize(2);
    hypothesis_prior_ << 1.0 - switch_probability_, switch_probability_;
    hypothesis_log_likelihood_.resize(2);
    hypothesis_log_likelihood_ << unchanged_log_likelihood, switched_log_likelihood;
    branch_weights(hypothesis_prior_, hypothesis_log_likelihood_, log_weights_, hypothesis_weights_);
    const std::array<Gaussian<3>, 2> hypotheses{unchanged, switched};
    estimate_ = mix_gaussians<3>(hypotheses, hypothesis_weights_, angles,
                                 options_.covariance_mixing);  // Step 5, eqs. (23)-(24)
  } else {
    estimate_ = unchanged;
  }
  earlier_mean_ = prior.mean;
}

SwitchingEstimatorSummary RandomSwitchingEstimator::summary() const {
  SwitchingEstimatorSummary s;
  s.point_set = point_set_name_;
  s.new_maneuver_points = new_maneuvers_.size();
  s.switch_probability = switch_probability_;
  s.steps = steps_;
  s.predict_only_steps = predict_only_steps_;
  s.branch_steps = branch_steps_;
  s.rejected_measurements = rejected_measurements_;
  s.screened_rssi = rssi_screen_.screened();
  s.ukf = ukf_.summary();
  return s;
}

}  // namespace acda::estimation
