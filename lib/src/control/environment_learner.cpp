#include "acda/control/environment_learner.hpp"

#include <cmath>
#include <utility>

#include "acda/error.hpp"

namespace acda::control {

EnvironmentLearner::EnvironmentLearner(std::unique_ptr<learning::EnvironmentFitter> fitter,
                                       const EnvironmentLearning& when)
    : fitter_(fitter ? std::move(fitter) : throw InvalidArgument("fitter", "null", "must be given")),
      when_(when) {}

void EnvironmentLearner::reset() {
  fitter_->reset(fitter_->setup().initial_guess);
}

bool EnvironmentLearner::fits_on(bool learning, bool both_gps) const {
  return when_.learn_environment && (learning || (when_.keep_learning_with_gps && both_gps));
}

learning::FitTermination EnvironmentLearner::observe(bool learning, bool both_gps,
                                                     const Eigen::Vector2d& own_m,
                                                     const Eigen::Vector2d& remote_m,
                                                     double antenna_heading_rad, double rssi_dbm) {
  if (!fits_on(learning, both_gps) || !std::isfinite(rssi_dbm))
    return learning::FitTermination::waiting_for_samples;
  learning::RssiSample sample;
  sample.own_position_m = own_m;
  sample.remote_position_m = remote_m;
  sample.own_antenna_heading_rad = antenna_heading_rad;
  sample.rssi_dbm = rssi_dbm;
  return fitter_->update(sample).termination;
}

estimation::RssiModel EnvironmentLearner::estimator_model(double noise_std_db) const {
  const learning::RssiModel& model = fitter_->setup().model;
  const learning::EnvironmentParameters& parameters = fitter_->parameters();
  estimation::RssiModel rssi;
  rssi.link = model.link;
  rssi.local_antenna = model.own_antenna(parameters);
  // The remote antenna at its optimum: no shift, and the geometry points it along the line of sight.
  rssi.remote_antenna = model.remote_antenna;
  rssi.remote_antenna.environment_shift_rad = 0.0;
  if (model.remote_model == learning::RemoteAntennaModel::same_type) {
    rssi.remote_antenna.pattern.gain_max_dbi = parameters.gain_max_dbi;
    rssi.remote_antenna.pattern.gain_min_dbi = parameters.gain_min_dbi;
  }
  rssi.noise_std_db = noise_std_db;
  return rssi;
}

}  // namespace acda::control
