#pragma once
// A bootstrap particle filter (Gordon, Salmond, Smith 1993) of one neighbour of a swarm in 3-D flight (beyond
// the paper: its particle filter of the remote UAV, in 3-D), on the swarm's own model. The horizontal track
// is the cloud, each particle [x, y, heading, speed, curvature]; the altitude is a climb filter's
// (climb_filter.hpp), since the horizontal and vertical processes and the GPS's errors are independent and
// a joint cloud would spend its particles on both. From step k-1 to k every particle
//   - keeps its maneuver or, with probability 1 - exp(-lambda delta), draws a new one from the horizontal
//     pdfs (eqs. 1-3); step 0's is drawn at initialize and kept over the first step;
//   - moves by eq. (4) as printed (step_smooth_turn), plus the roughening below;
//   - is weighted by the likelihood of the step's measurements: a GPS fix's horizontal part N(z; p, h^2 I)
//     (its altitude goes to the climb filter); an RSSI reading N(z; r(p), s^2) with r the 3-D link's RSSI
//     (pan_tilt.hpp, eq. 10) at the particle's x, y and the climb filter's altitude, through the own
//     antenna's axis and believed shift and the neighbour's aim where it sent one (else its best gain: it
//     points back), and s^2 the receiver's noise plus a model allowance (the neighbour's shift error). A
//     residual beyond `outlier_sigmas` counts as that many: a sidelobe, or the neighbour looking away,
//     cannot carry the cloud off.
// Systematic resampling when the effective sample size falls below a fraction of the count. When the
// updated estimate lies farther from a GPS fix than the cloud can reach (after a long gap), the cloud is
// drawn again around the fix. The switches and the roughening are drawn in blocks over the cloud
// (uq/block_draws.hpp, streams 1 and 2 of the seed); the initial cloud, fresh maneuvers, the resampling
// offset and a regeneration from the filter's generator (stream 0). All are re-seeded from the options at
// initialize: a run depends on its options (seed included) and its data alone.
#include <cstdint>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "acda/estimation/climb_filter.hpp"
#include "acda/model/gps_3d.hpp"
#include "acda/model/mobility.hpp"
#include "acda/model/pan_tilt.hpp"
#include "acda/model/vertical_mobility.hpp"
#include "acda/random.hpp"
#include "acda/uq/block_draws.hpp"

namespace acda::estimation {

/// The options of a NeighbourParticleFilter.
struct NeighbourParticleFilterOptions {
  model::MobilityModel mobility;     ///< the neighbour's horizontal maneuver pdfs and switch rate
  model::VerticalMobility vertical;  ///< its climb-rate process (a pdf, or a fixed climb rate)
  double step_s = 1.0;               ///< delta, > 0
  int particle_count = 2000;         ///< >= 1
  double resample_threshold = 0.5;   ///< resample when ESS < threshold * count; in [0, 1] (0: never)
  model::GpsModel3d gps;             ///< the fixes' noise (its denied windows are not used)
  double rssi_noise_std_db = 2.0;    ///< the receiver's noise (dB), > 0
  /// Added in quadrature to the receiver's noise (dB, >= 0): what the model leaves out, the neighbour's
  /// pointing error and probing and its antenna's shift (our choice; papers/liu2020/FINDINGS.md).
  double rssi_model_std_db = 1.0;
  /// A whitened residual beyond this counts as this (> 0): a bounded log-likelihood, robust to outliers.
  double outlier_sigmas = 3.0;
  /// After a fix, an updated estimate farther from it than this many horizontal GPS standard deviations
  /// regenerates the cloud around it (>= 0; 0: never), as the 2-D filter's.
  double regeneration_distance_sigmas = 6.0;
  /// Roughening per step (>= 0 each): keeps resampled copies apart (as the 2-D filter's).
  double position_std_m = 0.05;        ///< x and y (m)
  double heading_std_rad = 0.005;      ///< heading (rad)
  double speed_std_mps = 0.2;          ///< speed (m/s)
  double curvature_std_per_m = 0.002;  ///< curvature (1/m)
  std::uint64_t seed = 1;              ///< the generator's, re-seeded at every initialize
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix = "neighbour_filter.") const;
};

/// Where one RSSI reading was measured: the own UAV's position (its estimate), its antenna's axis and the
/// antenna with the shifts it believes in, the neighbour's antenna pattern and the aim it sent, the radio.
struct RssiGeometry3d {
  Eigen::Vector3d own_position_m;                            ///< (m)
  model::Pointing own_axis;                                  ///< the receiving antenna's axis
  const model::PanTiltAntenna* own_antenna = nullptr;        ///< pattern and believed shifts; not null
  const model::AntennaPattern* neighbour_pattern = nullptr;  ///< not null
  const model::LinkBudget* link = nullptr;                   ///< not null
  /// Where the neighbour's best gain points (its aim, sent over the link): its gain towards the own UAV is
  /// the pattern at the angle between it and each particle's line of sight to the own UAV. Empty (or not
  /// finite): the pattern's best gain (it points back).
  std::optional<model::Pointing> neighbour_aim;
};

/// The counts of a NeighbourParticleFilter since its last initialize.
struct NeighbourParticleFilterSummary {
  long steps = 0;                  ///< predict() calls
  long gps_updates = 0;            ///< fixes used
  long rssi_updates = 0;           ///< RSSI readings used
  long rejected_measurements = 0;  ///< non-finite fixes or readings dropped
  long resamples = 0;              ///< systematic resamplings
  long regenerations = 0;          ///< clouds drawn again around a fix they could not reach
};

/// The filter (see the header's comment).
class NeighbourParticleFilter {
 public:
  /// The particles, one per column, each component contiguous.
  using Particles = Eigen::Matrix<double, 5, Eigen::Dynamic, Eigen::RowMajor>;
  /// The rows of the particles.
  enum Row : int { kX = 0, kY, kHeading, kSpeed, kCurvature };

  /// Validates `options` (throws acda::InvalidArgument naming the field).
  explicit NeighbourParticleFilter(const NeighbourParticleFilterOptions& options);
  /// Draws [x, y, heading] from N(mean, covariance) (positive semi-definite; a non-finite entry throws
  /// acda::InvalidArgument) and the maneuvers from the pdfs, equal weights; the climb filter at
  /// (altitude_m, altitude_variance_m2) (ClimbFilter::initialize); re-seeds the generators.
  void initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance, double altitude_m,
                  double altitude_variance_m2);
  /// From step k-1 to k (see the header's comment).
  void predict();
  /// A GPS fix (m, [x, y, altitude]); a non-finite one is dropped and counted.
  void update_gps(const Eigen::Vector3d& fix_m);
  /// An RSSI reading (dBm) at `geometry`; a non-finite one is dropped and counted. Throws
  /// acda::InvalidArgument when a pointer of `geometry` is null.
  void update_rssi(double rssi_dbm, const RssiGeometry3d& geometry);
  /// The RSSI the model predicts of each particle (dBm, eq. 10 in 3-D at the particle's x, y and the climb
  /// filter's altitude; see the header's comment), over the cloud by model::batch_rssi_dbm_3d. Throws
  /// acda::InvalidArgument when a pointer of `geometry` is null.
  void predict_rssi_dbm(const RssiGeometry3d& geometry, Eigen::VectorXd& out) const;
  /// The weighted mean position and the climb filter's altitude (m).
  Eigen::Vector3d position() const;
  /// The weighted mean of every particle stepped on by its maneuver (no switch, no roughening) and the
  /// climb filter's altitude one step on: where the neighbour is expected one step on (m).
  Eigen::Vector3d predicted_position() const;
  /// The spread of the neighbour's bearing as seen from `from_m` (rad): the cloud's weighted circular
  /// standard deviation sqrt(-2 ln R) of the particles' azimuths, R the mean resultant length.
  double bearing_std_rad(const Eigen::Vector3d& from_m) const;
  /// The particles and their normalised weights.
  const Particles& particles() const { return particles_; }
  const Eigen::VectorXd& weights() const { return weights_; }  ///< normalised
  /// The counts since the last initialize.
  const NeighbourParticleFilterSummary& summary() const { return summary_; }

 private:
  void draw_maneuver(Eigen::Index i);
  /// An altitude within the vertical process's limits.
  double held(double altitude_m) const;
  /// Adds the log-likelihoods to the log-weights, normalises, resamples when needed; false when no particle
  /// had a finite log-weight (NaN likelihoods everywhere: the weights are then kept).
  bool reweight();
  void resample_if_needed();
  void set_equal_weights();

  NeighbourParticleFilterOptions options_;
  double switch_probability_ = 0.0;
  ClimbFilter climb_;
  Particles particles_;
  Particles resampled_;
  Eigen::VectorXd weights_;
  Eigen::VectorXd log_weights_;
  Eigen::VectorXd log_likelihood_;
  /// Block draws, headings' cosines and sines: scratch of a step.
  mutable Eigen::Matrix<double, 2, Eigen::Dynamic, Eigen::RowMajor> scratch_;
  Rng rng_;               // the initial cloud, fresh maneuvers, resampling, regeneration
  uq::BlockDraws draws_;  // the switches and the roughening, in blocks
  NeighbourParticleFilterSummary summary_;
};

}  // namespace acda::estimation
