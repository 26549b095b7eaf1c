#pragma once
// The interface of every 3-D environment fitter (beyond the paper): from a batch of a pan-tilt antenna's
// RSSI samples, the least-squares (G_max, G_min, d_az, d_el) of the 3-D RSSI model (pan_tilt_rssi_model.hpp)
// inside its bounds, warm-started from a given estimate. The back-ends live in solvers/ (Ceres) and add
// themselves to pan_tilt_fitter_registry() with acda::solvers::register_solvers(); a user's fitter derives
// from PanTiltFitter and is added by name.
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "acda/learning/fit_summary.hpp"
#include "acda/learning/pan_tilt_rssi_model.hpp"
#include "acda/registry.hpp"

namespace acda::learning {

/// What every 3-D fitter needs, whatever its back-end.
struct PanTiltFitSetup {
  PanTiltRssiModel model;            ///< the model whose own-antenna parameters are fitted
  PanTiltBounds bounds;              ///< the box the estimate stays in
  double rssi_noise_sigma_db = 2.0;  ///< the RSSI noise assumed for the covariance (dB, > 0)
  /// > 0: a Gaussian prior on G_min of this standard deviation (dB) at prior_gain_min_dbi, as the 2-D
  /// Ceres fitter's (G_min shows little near the beam axis); 0: none.
  double gain_min_prior_sd_db = 0.0;
  double prior_gain_min_dbi = -10.0;  ///< the prior's mean (dBi), the datasheet pattern's
  /// > 0: a Gaussian prior on each shift, mean 0 and this standard deviation (rad), e.g. that of a shift
  /// uniform in +-max, max / sqrt(3); 0: none.
  double azimuth_shift_prior_sd_rad = 0.0;
  double elevation_shift_prior_sd_rad = 0.0;  ///< the same for d_el
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix) const;
};

/// What one 3-D fit did.
struct PanTiltFit {
  FitTermination termination = FitTermination::waiting_for_samples;  ///< how it ended
  std::string message;                                               ///< the back-end's own words
  PanTiltEnvironment parameters;       ///< the estimate (the clamped start where no fit ran)
  int iterations = 0;                  ///< the back-end's iterations
  int samples_used = 0;                ///< finite samples fitted
  int rejected_samples = 0;            ///< samples with a non-finite number, skipped
  double final_rms_residual_db = 0.0;  ///< over the samples used, at the estimate
  bool at_bound = false;               ///< a parameter ends on a bound
  /// smallest / largest eigenvalue of the information J^T J (+ the prior's) at the estimate (0: singular).
  double reciprocal_condition = 0.0;
  /// sigma^2 (J^T J + prior)^-1: the linearised covariance; empty where the information is singular
  /// (reciprocal condition below 1e-12).
  std::optional<Eigen::Matrix4d> covariance;
  /// A fit ran (converged or max_iterations) and its estimate was kept.
  bool updated() const;
};

/// The least-squares fit of a pan-tilt antenna's environment (see the header's comment).
class PanTiltFitter {
 public:
  /// The fewest finite samples a fit takes: the four unknowns.
  static constexpr int kMinSamples = 4;

  virtual ~PanTiltFitter() = default;
  /// The back-end's name as a config names it.
  virtual std::string name() const = 0;
  /// The setup, validated.
  const PanTiltFitSetup& setup() const { return setup_; }

  /// Fits `samples` from `start` (clamped into the bounds). A sample with a non-finite number is skipped and
  /// counted; with fewer than kMinSamples finite ones, no fit runs (waiting_for_samples, the start kept). A
  /// back-end's failure or a non-finite result keeps the start. Never throws on numeric trouble.
  PanTiltFit fit(std::span<const PanTiltRssiSample> samples, const PanTiltEnvironment& start);

 protected:
  /// Validates `setup` (throws acda::InvalidArgument naming the field).
  explicit PanTiltFitter(PanTiltFitSetup setup);
  /// One fit on `samples` (prepared, finite, at least kMinSamples) from `estimate` (inside the bounds),
  /// which it overwrites with its result. It sets termination, message and iterations of `fit`.
  virtual void solve(std::span<const PreparedPanTiltSample> samples, Eigen::Vector4d& estimate,
                     PanTiltFit& fit) = 0;

 private:
  PanTiltFitSetup setup_;
  std::vector<PreparedPanTiltSample> prepared_;  // scratch
};

/// Makes a 3-D fitter for a setup.
using PanTiltFitterFactory = std::function<std::unique_ptr<PanTiltFitter>(const PanTiltFitSetup&)>;
/// The registry of 3-D fitters.
using PanTiltFitterRegistry = Registry<PanTiltFitterFactory>;
/// The one registry of 3-D fitters (empty until the solver back-ends or a user register theirs).
PanTiltFitterRegistry& pan_tilt_fitter_registry();
/// The fitter registered as `name`, made for `setup`. Throws acda::InvalidArgument naming `field` for an
/// unknown or unavailable name, and whatever the setup's validation refuses.
std::unique_ptr<PanTiltFitter> make_pan_tilt_fitter(const std::string& name, const PanTiltFitSetup& setup,
                                                    const std::string& field = "fitter");

}  // namespace acda::learning
