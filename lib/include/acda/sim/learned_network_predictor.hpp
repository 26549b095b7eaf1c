#pragma once
// The "learned" network predictor (network_predictor.hpp; beyond the paper, the learned controller of the
// swarm): the tracking predictor's positions, and each antenna's environment shift learned online from the
// RSSI its UAV measures on the link the antenna serves (estimation/pointing_shift_filter.hpp), the line of
// sight and the distance taken from the tracking filters' estimates. A sample counts only while the axis is
// within model_range_rad of the believed best axis (the quadratic model's reach); a new neighbour is a new
// link (the filter forgets its offset c). To make the shift observable each
// serving antenna probes around the shift it believes in: a scan of four offsets, (+r, 0),
// (0, +r), (-r, 0), (0, -r) in azimuth and elevation, one of them each step as a hash of (UAV, antenna,
// step) picks it (the two ends' probes uncorrelated), its radius r the estimate's standard deviation (the
// larger of the two) times probe_sigmas, within [min, max]; where a particle filter tracks a neighbour
// without its fix, the azimuth probe widens to the neighbour's bearing spread (lobing). The defaults are
// our choice, from sweeps on seeds apart from those FINDINGS.md reports.
// With a batch fit (EnvironmentBatchFit, "learned-fit"), each antenna's whole environment
// (G_max, G_min, d_az, d_el) is also fitted each step by least squares to its latest RSSI samples
// (learning/pan_tilt_fitter.hpp), the remote taken at its optimum with the learned G_max; where a fit gives
// a covariance, its shifts and their spread replace the shift filter's (which runs on) in the pointing, the
// probing and the particle filters.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "acda/estimation/pointing_shift_filter.hpp"
#include "acda/learning/pan_tilt_fitter.hpp"
#include "acda/sim/tracking_network_predictor.hpp"

namespace acda::sim {

/// The probing of the learned predictor (see the header's comment).
struct ShiftProbing {
  double probe_sigmas = 0.5;          ///< r = this times the shift estimate's standard deviation, >= 0
  double min_radius_rad = 0.03;       ///< r's least, >= 0
  double max_radius_rad = 0.08;       ///< r's most, in [min_radius_rad, pi/4]
  double offset_drift_db = 0.2;       ///< PointingShiftFilterOptions::offset_drift_db
  double curvature_offset_rad = 0.2;  ///< where kappa is taken (quadratic_gain_curvature), > 0
  double model_range_rad = 0.35;      ///< samples off the believed best axis by more are not used, > 0
  double gate_sigmas = 4.0;           ///< PointingShiftFilterOptions::gate_sigmas
  /// Lobing (particle filters only): on a step whose neighbour went without a fix, the azimuth probe's
  /// radius is this many (>= 0) of the cloud's bearing spread, within [r, max(r, max_lobe_rad)]. The 2-D
  /// lobing's 3 and 0.2 rad (control/lobing.hpp).
  double lobe_sigmas = 3.0;
  double max_lobe_rad = 0.2;  ///< in [0, pi/4]
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix = "probing.") const;
};

/// The learned predictor's batch fit of each antenna's environment (see the header's comment).
struct EnvironmentBatchFit {
  /// A pan_tilt_fitter_registry() name ("ceres", registered by acda::solvers::register_solvers(), or
  /// "profile"); empty: no batch fit, the shift filter alone.
  std::string fitter;
  /// The latest samples of the antenna a fit sees, >= PanTiltFitter::kMinSamples (a fit's cost grows with
  /// it).
  int window_samples = 120;
  /// The fit's prior on G_min at the scenario pattern's (dB, >= 0; 0: none), as the 2-D Ceres fitter's.
  double gain_min_prior_sd_db = 1.0;
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix = "batch_fit.") const;
};

/// Tracking's positions, each antenna's shift learned while it probes (see the header's comment).
class LearnedNetworkPredictor final : public NetworkPredictor {
 public:
  /// Validates `probing` (throws acda::InvalidArgument naming the field); the neighbours tracked as
  /// `tracking` says ("learned-pf" with the particle filters, each weighing the RSSI through the shift
  /// learned so far; "learned-rssi" on the RSSI alone).
  /// With `batch_fit`'s fitter, each antenna's environment fitted too (the fitter made at reset(), which
  /// throws acda::InvalidArgument for a name not registered).
  explicit LearnedNetworkPredictor(const ShiftProbing& probing = {}, const NeighbourTracking& tracking = {},
                                   const EnvironmentBatchFit& batch_fit = {});
  std::string name() const override {
    return std::string(batch_fit_.fitter.empty() ? "learned" : "learned-fit") +
           tracking_name_suffix(tracking_.tracking());
  }
  /// The tracking filters, a shift filter per antenna at the scenario's prior, and the batch fitter.
  void reset(const NetworkScenario& scenario, int uav,
             std::span<const model::UavState3d> initial_states) override;
  void predict(const NetworkObservation& observation, const NetworkTruth* truth,
               NetworkPrediction& prediction) override;
  /// Each antenna's shift filter.
  const std::vector<estimation::PointingShiftFilter>& shift_filters() const { return filters_; }
  /// Each antenna's latest batch fit (empty before its first, or without a batch fit).
  const std::vector<std::optional<learning::PanTiltFit>>& batch_fits() const { return fits_; }

 private:
  /// The shift antenna `a` points by, and its spread (rad): the batch fit's where it has a covariance, else
  /// the shift filter's.
  model::Pointing believed_shift(std::size_t a) const;
  double shift_spread_rad(std::size_t a) const;
  bool fitted(std::size_t a) const;  ///< whether antenna a's latest fit gave a covariance
  /// Adds the step's sample of antenna `a` to its window and refits.
  void refit(std::size_t a, const learning::PanTiltRssiSample& sample);

  std::unique_ptr<learning::PanTiltFitter> fitter_;  // null without a batch fit; its scratch its own
  std::vector<std::vector<learning::PanTiltRssiSample>> windows_;  // per antenna, oldest first
  std::vector<std::optional<learning::PanTiltFit>> fits_;          // per antenna
  learning::PanTiltEnvironment start_;                             // the pattern's gains, no shift
  ShiftProbing probing_;
  TrackingNetworkPredictor tracking_;
  EnvironmentBatchFit batch_fit_;
  std::vector<model::Pointing> shifts_;  // scratch: each filter's shift, for the particle filters
  std::vector<estimation::PointingShiftFilter> filters_;
  std::vector<int> last_neighbour_;  // per antenna: the neighbour its filter's samples came from
  model::LinkBudget link_;
  int uav_ = 0;
};

}  // namespace acda::sim
