#include "acda/estimation/remote_estimator.hpp"

#include "acda/estimation/gaussian_mixture.hpp"

namespace acda::estimation {

std::string to_string(MeasurementMode mode) {
  return std::string(choice_text(mode));
}

std::string to_string(CovarianceMixing mixing) {
  return std::string(choice_text(mixing));
}

RemoteObservation restrict_to(const RemoteObservation& observation, MeasurementMode mode) {
  RemoteObservation restricted = observation;
  if (mode == MeasurementMode::kRssi)
    restricted.gps_m.reset();
  if (mode == MeasurementMode::kGps)
    restricted.rssi_dbm.reset();
  return restricted;
}

std::vector<model::UavState> estimate_track(RemoteEstimator& estimator, const model::UavState& initial_mean,
                                            const Eigen::Matrix3d& initial_covariance,
                                            const std::vector<RemoteObservation>& observations,
                                            MeasurementMode mode) {
  std::vector<model::UavState> track;
  track.reserve(observations.size() + 1);
  estimator.initialize(initial_mean, initial_covariance);
  track.push_back(estimator.state());
  for (const RemoteObservation& observation : observations) {
    estimator.step(restrict_to(observation, mode));
    track.push_back(estimator.state());
  }
  return track;
}

}  // namespace acda::estimation
