#pragma once
// The "tracking" network predictor (network_predictor.hpp): a filter per UAV of the swarm. Its own track:
// the local UKF on [x, y, heading] under its known maneuver with its own GPS (local_filter.hpp) and the
// climb filter under its known climb rate (climb_filter.hpp). Each neighbour's: the paper's MPCM-UKF on the
// neighbour's horizontal GPS fixes (switching_estimator.hpp) and the climb filter on its altitudes; the two
// halves are apart because the model's horizontal and vertical processes and the GPS errors are independent.
// Each track is stepped on by its maneuver (the neighbour's: Remark 1's estimate) to the next step.
#include <memory>
#include <vector>

#include "acda/estimation/climb_filter.hpp"
#include "acda/estimation/local_filter.hpp"
#include "acda/estimation/switching_estimator.hpp"
#include "acda/sim/network_predictor.hpp"

namespace acda::sim {

/// A filter per UAV, stepped on to the next step; no environment shift (see the header's comment).
class TrackingNetworkPredictor final : public NetworkPredictor {
 public:
  std::string name() const override { return "tracking"; }
  /// Builds the filters, each started at the formation's state with the GPS's variances (the heading's:
  /// 0.1 rad standard deviation; the climb rate's: its pdf's).
  void reset(const NetworkScenario& scenario, int uav,
             std::span<const model::UavState3d> initial_states) override;
  void predict(const NetworkObservation& observation, const NetworkTruth* truth,
               NetworkPrediction& prediction) override;
  /// Every UAV's position as its filter has it after the last predict's measurements, at that step (m).
  const std::vector<Eigen::Vector3d>& estimated_positions() const { return estimated_; }

 private:
  int own_ = 0;
  double step_s_ = 1.0;
  std::optional<estimation::LocalUavFilter> own_track_;
  model::Maneuver own_last_maneuver_;
  double own_last_climb_mps_ = 0.0;
  std::vector<std::unique_ptr<estimation::RandomSwitchingEstimator>> horizontal_;  // null at own_
  std::vector<estimation::ClimbFilter> vertical_;                                  // own_'s: its own
  std::vector<Eigen::Vector3d> estimated_;
};

}  // namespace acda::sim
