#pragma once
// Reference: a bootstrap particle filter (Gordon, Salmond, Smith 1993) of the remote UAV on the true
// random-switching model, the accuracy ceiling the MPCM-UKF is measured against. Each particle is
// [x, y, heading, speed, curvature]. From step k-1 to k every particle
//   - keeps its maneuver or, with the per-step switch probability (eq. 21's lambda delta, or the exact
//     1 - exp(-lambda delta) of the simulator's Exp(lambda) durations), draws a new one from the pdfs
//     (speed ~ U[min, max], eq. 2; curvature ~ N(mean, std^2), eq. 3); step 0's maneuver is drawn at
//     initialize and kept over the first step, as in the simulator;
//   - moves by the smooth turn of eq. (4) (plus the optional roughening below);
//   - is weighted by the Gaussian likelihood N(z; h(x), R) of the same GPS / RSSI / fused models as the UKF
//     (measurement_models.hpp), behind the same innovation gate (innovation_gate.hpp).
// Regeneration (below): when a GPS fix lands where the cloud cannot reach it (after a long gap, or a gate
// recovery onto a lasting offset), the cloud is drawn again around the fix. Roughening (below) is on by
// default. Systematic resampling when the effective sample size 1 / sum w^2 falls
// below a fraction of the count. The estimate is the weighted mean, the heading by the circular mean; its
// covariance uses wrapped heading residuals, plus the roughening's kernel (compute_estimate). A step's
// switches, fresh maneuvers (from the paper's pdfs) and roughening are drawn in blocks over the cloud
// (uq/block_draws.hpp, streams 1 and 2 of the seed); the initial cloud, a caller's maneuver pdfs, the
// resampling offset and a regeneration from the filter's own generator (stream 0). All are re-seeded from
// the options at initialize, so a run depends on its options (seed included) and its data alone.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "acda/estimation/innovation_gate.hpp"
#include "acda/estimation/measurement_models.hpp"
#include "acda/estimation/remote_estimator.hpp"
#include "acda/estimation/switching_estimator.hpp"
#include "acda/model/batch_link.hpp"
#include "acda/random.hpp"
#include "acda/uq/block_draws.hpp"

namespace acda::estimation {

/// The options of the particle filter (ParticleFilter).
struct ParticleFilterOptions {
  /// The remote UAV's maneuver pdfs and switch rate (speed_min <= speed_max; curvature std >= 0).
  model::MobilityModel mobility;
  double step_s = 1.0;  ///< delta, > 0
  /// How each particle is advanced over a step.
  model::MotionIntegrator integrator = model::MotionIntegrator::kPaperEuler;
  /// Default: exact, the probability of the simulated flight (the paper's form must have lambda delta <= 1).
  model::SwitchProbabilityForm switch_probability = model::SwitchProbabilityForm::kExact;
  int particle_count = 10000;       ///< >= 1 (the default's reason: papers/liu2020/FINDINGS.md)
  double resample_threshold = 0.5;  ///< resample when ESS < threshold * count; in [0, 1] (0: never)
  /// Roughening (Gordon, Salmond, Smith 1993): Gaussian noise of these stds (>= 0) added to every particle
  /// each step, a random walk of each component; all 0 is the exact model, whose flight is noise-free. A
  /// little keeps copies made by resampling apart, and lets the survivors of a rare maneuver (a 3-sigma
  /// turn) adapt instead of losing the track (the defaults' measurements: papers/liu2020/FINDINGS.md).
  /// The roughening's standard deviations per step (>= 0).
  struct Roughening {
    double position_std_m = 0.05;        ///< m.
    double heading_std_rad = 0.005;      ///< rad.
    double speed_std_mps = 0.2;          ///< m/s.
    double curvature_std_per_m = 0.002;  ///< 1/m.
  } roughening;                          ///< the roughening.
  /// Regeneration: after an admitted GPS fix, when the fix is more than `distance_sigmas` GPS standard
  /// deviations from the updated estimate, or no particle explains it, every particle is drawn again:
  /// position ~ N(fix, gps_noise_std_m^2 I), heading uniform, maneuver from the pdfs (the filter's
  /// initialisation around the fix, with the heading unknown): after a long gap the cloud has spread too
  /// far for the few particles near the returning fixes to carry the track (papers/liu2020/FINDINGS.md).
  /// 0: off.
  double regeneration_distance_sigmas = 6.0;
  double gps_noise_std_m = 1.0;  ///< > 0
  RssiModel rssi;                ///< used when observations carry RSSI
  std::uint64_t seed = 1;        ///< of the filter's own generator, re-seeded at every initialize.
  /// The innovation gate, as the UKF's (innovation_gate.hpp), on the cloud's predicted measurement; a
  /// recovery uses the measurement whole (the cloud is not spread; a fix on a lasting offset, out of its
  /// reach, regenerates it there).
  GateOptions gate;
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix = "particle_filter.") const;
};

/// The counts of a ParticleFilter since its last initialize.
struct ParticleFilterSummary {
  long particle_count = 0;          ///< the options' particle count.
  double switch_probability = 0.0;  ///< P of a switch per step in the form used.
  long steps = 0;                   ///< step() calls.
  long predict_only_steps = 0;      ///< no usable measurement
  long rejected_measurements = 0;   ///< non-finite GPS/RSSI values dropped
  long screened_rssi = 0;           ///< RSSI values dropped by the outlier screen (rssi_screen.hpp)
  long resamples = 0;               ///< systematic resamplings.
  /// Updates where no particle of non-zero weight had a non-zero likelihood (all zero, or NaN predictions):
  /// the measurement was ignored and the weights kept. Weights are combined in logs, so no update underflows.
  long degenerate_updates = 0;
  long nonfinite_likelihoods = 0;          ///< particles whose likelihood was NaN (weighted zero)
  long gated_measurements = 0;             ///< GPS fixes / RSSI values beyond the gate: weights kept
  long gate_recoveries = 0;                ///< updates used whole after gate.recovery_after gated in a row
  long regenerations = 0;                  ///< clouds drawn again around a fix they could not reach
  double min_effective_sample_size = 0.0;  ///< over the updates, before resampling
  /// Every count, one "name: value" per line.
  std::string report() const;
};

/// Reference: a bootstrap particle filter of the remote UAV on the true random-switching model (eqs. 1-4),
/// weighted by the same measurement models and gate as the UKF; the accuracy ceiling of the estimators.
class ParticleFilter final : public RemoteEstimator {
 public:
  /// The roughening's standard deviations.
  using Roughening = ParticleFilterOptions::Roughening;
  /// The particles, one per column: x, y, heading, speed, curvature; stored row by row (each component of
  /// the cloud contiguous, for the batch arithmetic of a step).
  using Particles = Eigen::Matrix<double, 5, Eigen::Dynamic, Eigen::RowMajor>;
  /// The row of the particles' speed.
  static constexpr int kSpeedRow = 3;
  /// The row of the particles' curvature.
  static constexpr int kCurvatureRow = 4;
  /// What one particle holds, in doubles: its state and the resampling copy (5 + 5); its weight, log-weight,
  /// masked weight and log-likelihood (4); its residual and whitened residual (3 + 3); a block draw, its
  /// heading's cosine and sine, its predicted RSSI (1 + 2 + 1); the batch RSSI's working arrays (5 and a
  /// byte); its index when it switches (1) and a normal draw's pending bits (2).
  static constexpr double kBytesPerParticle = 32 * sizeof(double) + 1;

  /// Throws acda::InvalidArgument naming the field when the options are out of range.
  explicit ParticleFilter(const ParticleFilterOptions& options = {});

  /// "particle filter (<count> particles)".
  std::string name() const override;
  /// Draws [x, y, heading] from N(mean, covariance) (covariance positive semi-definite) and the maneuvers
  /// from the pdfs; equal weights; re-seeds the generator. Particle by particle from stream 0 of the seed: a
  /// vector of three standard normals, its last component drawn first whatever the compiler, times the
  /// covariance's eigen square root; then the particle's maneuver.
  void initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance) override;
  void step(const RemoteObservation& observation) override;
  model::UavState state() const override { return mean_; }
  Eigen::Matrix3d covariance() const override { return covariance_; }
  std::string report() const override { return summary().report(); }

  /// The particles after the last step.
  const Particles& particles() const { return particles_; }
  const Eigen::VectorXd& weights() const { return weights_; }  ///< normalised
  /// The weighted mean maneuver (speed, curvature) of the particles.
  model::Maneuver mean_maneuver() const;
  /// mean_maneuver().
  std::optional<model::Maneuver> maneuver_estimate() const override { return mean_maneuver(); }
  /// Replaces the RSSI model (e.g. by a learned one) from the next step on; the particles, the weights and
  /// the outlier screen (values and options) are kept. Throws acda::InvalidArgument naming the field when
  /// `rssi` is out of range.
  void set_rssi_model(const RssiModel& rssi) override;
  /// The counts since the last initialize.
  ParticleFilterSummary summary() const;

 private:
  void propagate();
  /// Draws which particles switch maneuver this step, and their fresh maneuvers.
  void switch_maneuvers();
  /// Weights 1 / count, log-weights -log(count).
  void set_equal_weights();
  /// residuals_'s top rows: z - h(x_i) for every particle (the RSSI over the whole cloud at once).
  template <class Model>
  void cloud_residuals(const Model& model, const Vector<Model::kSize>& z);
  template <class Model>
  void reweight(const Model& model, const Vector<Model::kSize>& z);
  void resample_if_needed(double effective_sample_size);
  /// Regenerates when `fix` is beyond options.regeneration_distance_sigmas of the estimate (or
  /// `unexplained`).
  bool regenerate_if_unreachable(const Eigen::Vector2d& fix, bool unexplained);
  void compute_estimate();
  void reset_summary();

  ParticleFilterOptions options_;
  double switch_probability_ = 0.0;
  Rng rng_;
  Particles particles_;
  Eigen::VectorXd weights_;
  Eigen::VectorXd log_likelihood_;                                       // scratch, one per particle
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> residuals_;  // scratch: z - h(x_i), top rows
  Particles resampled_;             // scratch: the resampling copy; the estimate's spread
  uq::BlockDraws draws_;            // a step's switches, maneuvers and roughening
  Eigen::VectorXd draws_row_;       // scratch: one block of draws
  Eigen::VectorXd log_weights_;     // log of weights_, kept beside them
  Eigen::VectorXd masked_weights_;  // scratch: weights_, 0 where a residual is not finite
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> whitened_;  // scratch: spread, whitened
  // The cosines and sines of the particles' headings as of the last compute_estimate, which ends every
  // change of the particles (initialize, step): the next step's motion uses them.
  Eigen::Matrix<double, 2, Eigen::Dynamic, Eigen::RowMajor> heading_cos_sin_;
  Eigen::VectorXd predicted_rssi_;       // scratch
  std::vector<Eigen::Index> switching_;  // scratch: the particles that switch maneuver this step
  model::UavState mean_ = model::UavState::Zero();
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Identity();
  ParticleFilterSummary summary_;
  InnovationGate gate_{options_.gate};
  RssiScreen rssi_screen_{options_.rssi.screen};
};

}  // namespace acda::estimation
