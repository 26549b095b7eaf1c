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
#include <vector>

#include "acda/estimation/pointing_shift_filter.hpp"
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

/// Tracking's positions, each antenna's shift learned while it probes (see the header's comment).
class LearnedNetworkPredictor final : public NetworkPredictor {
 public:
  /// Validates `probing` (throws acda::InvalidArgument naming the field); the neighbours tracked as
  /// `tracking` says ("learned-pf" with the particle filters, each weighing the RSSI through the shift
  /// learned so far; "learned-rssi" on the RSSI alone).
  explicit LearnedNetworkPredictor(const ShiftProbing& probing = {}, const NeighbourTracking& tracking = {});
  std::string name() const override { return "learned" + tracking_name_suffix(tracking_.tracking()); }
  /// The tracking filters, and a shift filter per antenna at the scenario's prior.
  void reset(const NetworkScenario& scenario, int uav,
             std::span<const model::UavState3d> initial_states) override;
  void predict(const NetworkObservation& observation, const NetworkTruth* truth,
               NetworkPrediction& prediction) override;
  /// Each antenna's shift filter.
  const std::vector<estimation::PointingShiftFilter>& shift_filters() const { return filters_; }

 private:
  ShiftProbing probing_;
  TrackingNetworkPredictor tracking_;
  std::vector<model::Pointing> shifts_;  // scratch: each filter's shift, for the particle filters
  std::vector<estimation::PointingShiftFilter> filters_;
  std::vector<int> last_neighbour_;  // per antenna: the neighbour its filter's samples came from
  model::LinkBudget link_;
  int uav_ = 0;
};

}  // namespace acda::sim
