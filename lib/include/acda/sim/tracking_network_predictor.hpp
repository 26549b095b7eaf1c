#pragma once
// The "tracking" network predictor (network_predictor.hpp): a filter per UAV of the swarm. Its own track:
// the local UKF on [x, y, heading] under its known maneuver with its own GPS (local_filter.hpp) and the
// climb filter under its known climb rate (climb_filter.hpp). Each neighbour's: a remote estimator of the
// estimation study's registry on the neighbour's horizontal GPS fixes (by default the moment-matched
// MPCM-UKF, switching_estimator.hpp; any of Table I's, or a user's own) and the climb filter on its
// altitudes; the two halves are apart because the model's horizontal and vertical processes and the GPS
// errors are independent. Each track is stepped on by its maneuver (the neighbour's: Remark 1's estimate;
// an estimator that has none holds the neighbour where it is) to the next step.
// With NeighbourTracking::estimator_weighs_rssi, the estimator also weighs the RSSI the serving antenna
// measures from the neighbour, through the horizontal cut of the link (eq. 10 with the 2-D study's
// geometry: the gains by azimuth, the path loss by the horizontal distance; exact for a level link with
// level antennas, an approximation where the altitudes differ).
// With NeighbourTracking::particle_filter ("tracking-pf"), each neighbour is tracked instead by a 3-D
// particle filter on its GPS fixes and, without a fix, on the RSSI its serving antenna measures from it
// (neighbour_particle_filter.hpp), through the antenna's axis and the shift believed in (0, or what the
// learned predictor has learned: set_antenna_shifts); with NeighbourTracking::rssi_only_from_s, on the RSSI
// alone from then on.
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "acda/estimation/climb_filter.hpp"
#include "acda/estimation/local_filter.hpp"
#include "acda/estimation/neighbour_particle_filter.hpp"
#include "acda/estimation/remote_estimator.hpp"
#include "acda/sim/estimation_study.hpp"
#include "acda/sim/network_predictor.hpp"

namespace acda::sim {

/// How a tracking predictor tracks each neighbour.
struct NeighbourTracking {
  bool particle_filter = false;  ///< false: `estimator` and a climb filter; true: a 3-D particle filter
  /// Without the particle filter: the neighbour's horizontal estimator, a name in remote_estimator_registry()
  /// (estimation_study.hpp), made with the neighbour's believed pdfs, the scenario's step, horizontal GPS
  /// noise, link and RSSI noise, both antennas' patterns, and `estimator_options`; one per UAV and
  /// neighbour, each with its own seed. reset throws acda::InvalidArgument for an unknown name.
  std::string estimator = "mpcm-ukf moment-matched";
  /// What the registry's factories read besides the scenario (particle_count, particle_resample_threshold,
  /// monte_carlo_points; a user's factory may read more); its other fields are unused.
  EstimationStudyOptions estimator_options;
  /// Without the particle filter: whether `estimator` weighs the RSSI, as the particle filter does (where
  /// it took no fix; with rssi_with_fix, at every step). false: the fixes alone, predict-only without one.
  bool estimator_weighs_rssi = false;
  /// The particle filter's options but the pdfs, step, GPS and RSSI noise (the scenario's) and the seed:
  /// one per UAV and neighbour, the same in every realisation (a predictor is not told the realisation's
  /// seed; the realisations' data make their clouds differ).
  estimation::NeighbourParticleFilterOptions filter;
  bool rssi_with_fix = false;  ///< where the RSSI is weighed: also when a fix came (false: only without one)
  /// The neighbours' fixes unused from this time on (s, >= 0): each neighbour tracked by the RSSI alone
  /// from then (predicted on its pdfs alone by an estimator that does not weigh it), as Table II's
  /// learned-rssi tracks the remote UAV in 2-D after its 15 s of learning. Empty: every fix used.
  std::optional<double> rssi_only_from_s;
  /// Whether the RSSI is weighed (by the particle filter, or by `estimator`): the shifts believed in matter.
  bool weighs_rssi() const { return particle_filter || estimator_weighs_rssi; }
};

/// What a predictor's name gains from its tracking: "-pf" and "-rssi" (rssi_only_from_s) with the particle
/// filter. Without it: "" for the default estimator, " (E)" for another E; then, where it weighs the RSSI,
/// "-rssi" with rssi_only_from_s, else "+fused" with rssi_with_fix, else "+rssi"; where it does not, "-pdfs"
/// with rssi_only_from_s.
std::string tracking_name_suffix(const NeighbourTracking& tracking);

/// A filter per UAV, stepped on to the next step; no environment shift (see the header's comment).
class TrackingNetworkPredictor final : public NetworkPredictor {
 public:
  /// `tracking`'s estimator per neighbour, or its particle filter.
  explicit TrackingNetworkPredictor(const NeighbourTracking& tracking = {});
  std::string name() const override { return "tracking" + tracking_name_suffix(tracking_); }
  /// How it tracks each neighbour.
  const NeighbourTracking& tracking() const { return tracking_; }
  /// Builds the filters, each started at the formation's state with the GPS's variances (the heading's:
  /// 0.1 rad standard deviation; the climb rate's: its pdf's).
  void reset(const NetworkScenario& scenario, int uav,
             std::span<const model::UavState3d> initial_states) override;
  void predict(const NetworkObservation& observation, const NetworkTruth* truth,
               NetworkPrediction& prediction) override;
  /// Every UAV's position as its filter has it after the last predict's measurements, at that step (m).
  const std::vector<Eigen::Vector3d>& estimated_positions() const { return estimated_; }
  /// The shifts (azimuth, elevation; rad) of its antennas the particle filters' RSSI model takes from the
  /// next predict on, one per antenna (0 after reset). Throws acda::InvalidArgument for another count.
  void set_antenna_shifts(std::span<const model::Pointing> shifts);
  /// The spread of UAV u's bearing from its own estimated position (rad) where a particle filter tracks
  /// it and took no fix at the last predict (it went on the RSSI); empty otherwise.
  std::optional<double> unfixed_bearing_std_rad(int u) const;

 private:
  void track_neighbour_with_particles(std::size_t u, const NetworkObservation& observation,
                                      NetworkPrediction& prediction);
  void track_neighbour_with_estimator(std::size_t u, const NetworkObservation& observation,
                                      NetworkPrediction& prediction);
  /// Whether the fix of `u` at this step is there and used; the antenna that served `u` (-1: none).
  bool fix_used(std::size_t u, const NetworkObservation& observation) const;
  static int serving_antenna(std::size_t u, const NetworkObservation& observation);

  NeighbourTracking tracking_;
  std::vector<std::optional<estimation::NeighbourParticleFilter>> particles_;  // per UAV; own_'s empty
  std::vector<model::Pointing> antenna_shifts_;
  std::vector<char> without_fix_;  // per UAV: its particle filter took no fix at the last predict
  model::PanTiltAntenna antenna_;
  model::LinkBudget link_;
  int own_ = 0;
  double step_s_ = 1.0;
  std::optional<estimation::LocalUavFilter> own_track_;
  model::Maneuver own_last_maneuver_;
  double own_last_climb_mps_ = 0.0;
  std::vector<std::unique_ptr<estimation::RemoteEstimator>> horizontal_;  // null: own_, or particles
  std::vector<std::optional<estimation::ClimbFilter>> vertical_;          // own_'s: its own; empty: particles
  std::vector<Eigen::Vector3d> estimated_;
};

}  // namespace acda::sim
