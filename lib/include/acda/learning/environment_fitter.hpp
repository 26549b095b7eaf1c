#pragma once
// The interface of every environment-parameter fitter (Section III-A2: each UAV learns its own antenna's
// G_max, G_min, theta_env from its RSSI). A fitter is fed a stream of samples, one per step; each sample
// triggers an update on the fitter's window of the latest samples, warm-started from the current estimate.
// The back-ends live in solvers/ (Newton's method on three samples, as the paper; Ceres least squares over a
// sliding window).
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "acda/learning/environment_parameters.hpp"
#include "acda/learning/fit_summary.hpp"
#include "acda/learning/rssi_model.hpp"
#include "acda/learning/rssi_sample.hpp"

namespace acda::learning {

/// What every fitter needs, whatever its back-end.
struct FitSetup {
  RssiModel model;         ///< the RSSI model whose own-antenna parameters are learned.
  ParameterBounds bounds;  ///< the box the estimate stays in.
  /// The starting estimate (clamped into the bounds); the default is the datasheet pattern, no shift.
  EnvironmentParameters initial_guess;
  /// The RSSI noise assumed for the reported covariance (dB, > 0); 2 dB by default
  /// (papers/liu2020/README.md).
  double rssi_noise_sigma_db = 2.0;
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix) const;
};

/// Counts over the fitter's life (since construction or reset).
struct FitterTotals {
  long samples = 0;                ///< fed to update().
  long rejected_samples = 0;       ///< non-finite, dropped.
  long fits = 0;                   ///< updates that ran the back-end.
  long ill_conditioned_steps = 0;  ///< steps on a (near) singular system, over all updates.
  long failures = 0;               ///< updates that ended ill_conditioned or failed.
};

/// The interface of every environment-parameter fitter (Section III-A2): fed one RssiSample per step, it
/// refits (G_max, G_min, theta_env) on its window of the latest samples, warm-started from its estimate.
class EnvironmentFitter {
 public:
  virtual ~EnvironmentFitter() = default;
  /// The back-end's name as a config names it.
  virtual std::string name() const = 0;

  /// Feeds one sample and refits once the window holds enough samples. Never throws on numeric trouble:
  /// a non-finite sample is rejected, a singular system handled; both are counted.
  FitSummary update(const RssiSample& sample);
  /// Forgets every sample and the totals; the next fit starts from `initial_guess` (clamped).
  void reset(const EnvironmentParameters& initial_guess);

  /// The current estimate (the clamped initial guess before any fit).
  const EnvironmentParameters& parameters() const { return parameters_; }
  /// The setup, validated.
  const FitSetup& setup() const { return setup_; }
  /// The counts since construction or reset().
  const FitterTotals& totals() const { return totals_; }
  /// The prepared samples the latest fit saw, or will see (chronological, at most the window's length; empty
  /// after construction or reset()).
  std::span<const PreparedSample> window() const { return window_; }
  /// The learned RSSI model's prediction for `sample` (eq. 10 with the current estimate).
  double predict_rssi_dbm(const RssiSample& sample) const;

 protected:
  /// `window_length`: how many of the latest samples a fit sees; `min_samples` (>= 3, <= window_length):
  /// how many it needs. `setup` is validated here.
  EnvironmentFitter(FitSetup setup, std::size_t window_length, std::size_t min_samples);

  /// One fit on `window` (prepared samples, chronological, size >= min_samples) from `estimate`, which it
  /// overwrites with the result (inside the bounds). It sets termination, message, iterations,
  /// ill_conditioned_steps; the base class fills in the rest of `summary`.
  virtual void fit(std::span<const PreparedSample> window, Eigen::Vector3d& estimate,
                   FitSummary& summary) = 0;

 private:
  FitSetup setup_;
  std::size_t window_length_;
  std::size_t min_samples_;
  std::vector<PreparedSample> window_;
  EnvironmentParameters parameters_;
  FitterTotals totals_;
};

/// sqrt(mean of (z - predicted)^2) over `samples`, in dB.
double rms_residual_db(const RssiModel& model, const EnvironmentParameters& parameters,
                       std::span<const PreparedSample> samples);

}  // namespace acda::learning
