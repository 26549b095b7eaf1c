#include "acda/learning/environment_fitter.hpp"

#include <chrono>
#include <cmath>

#include "acda/learning/identifiability.hpp"
#include "acda/require.hpp"

namespace acda::learning {

void FitSetup::validate(const std::string& prefix) const {
  model.validate(prefix + "model.");
  bounds.validate(prefix + "bounds.");
  initial_guess.validate(prefix + "initial_guess.");
  require_positive(prefix + "rssi_noise_sigma_db", rssi_noise_sigma_db);
}

double rms_residual_db(const RssiModel& model, const EnvironmentParameters& parameters,
                       std::span<const PreparedSample> samples) {
  if (samples.empty())
    return 0.0;
  double sum = 0.0;
  for (const PreparedSample& sample : samples) {
    const double residual = sample.rssi_dbm - model.predict_rssi_dbm(parameters, sample);
    sum += residual * residual;
  }
  return std::sqrt(sum / static_cast<double>(samples.size()));
}

EnvironmentFitter::EnvironmentFitter(FitSetup setup, std::size_t window_length, std::size_t min_samples)
    : setup_(std::move(setup)), window_length_(window_length), min_samples_(min_samples) {
  setup_.validate("");
  if (min_samples_ < 3 || min_samples_ > window_length_)
    throw InvalidArgument("min_samples", std::to_string(min_samples_),
                          "must be in [3, window_length = " + std::to_string(window_length_) + "]");
  window_.reserve(window_length_);
  reset(setup_.initial_guess);
}

void EnvironmentFitter::reset(const EnvironmentParameters& initial_guess) {
  initial_guess.validate("initial_guess.");
  parameters_ = EnvironmentParameters::from_vector(setup_.bounds.clamp(initial_guess.as_vector()));
  window_.clear();
  totals_ = FitterTotals{};
}

double EnvironmentFitter::predict_rssi_dbm(const RssiSample& sample) const {
  return setup_.model.predict_rssi_dbm(parameters_, sample);
}

FitSummary EnvironmentFitter::update(const RssiSample& sample) {
  const auto start = std::chrono::steady_clock::now();
  FitSummary summary;
  ++totals_.samples;
  if (!sample.is_finite()) {
    ++totals_.rejected_samples;
    summary.termination = FitTermination::rejected_sample;
  } else {
    if (window_.size() == window_length_)
      window_.erase(window_.begin());
    window_.push_back(setup_.model.prepare(sample));
    summary.samples_used = static_cast<int>(window_.size());
    if (window_.size() < min_samples_) {
      summary.termination = FitTermination::waiting_for_samples;
    } else {
      const std::span<const PreparedSample> window(window_);
      summary.initial_rms_residual_db = rms_residual_db(setup_.model, parameters_, window);
      Eigen::Vector3d estimate = parameters_.as_vector();
      fit(window, estimate, summary);
      ++totals_.fits;
      totals_.ill_conditioned_steps += summary.ill_conditioned_steps;
      if (summary.updated() && estimate.allFinite())
        parameters_ = EnvironmentParameters::from_vector(setup_.bounds.clamp(estimate));
      else
        ++totals_.failures;
      summary.final_rms_residual_db = rms_residual_db(setup_.model, parameters_, window);
      summary.at_bound = setup_.bounds.on_bound(parameters_.as_vector());
      const Identifiability information =
          assess_identifiability(setup_.model, parameters_, window, setup_.rssi_noise_sigma_db);
      summary.reciprocal_condition = information.reciprocal_condition;
      if (information.rank == 3)
        summary.covariance = information.covariance_bound;
    }
  }
  summary.parameters = parameters_;
  summary.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace acda::learning
