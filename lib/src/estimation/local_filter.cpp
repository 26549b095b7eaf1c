#include "acda/estimation/local_filter.hpp"

#include <sstream>

#include "acda/require.hpp"

namespace acda::estimation {

void LocalFilterOptions::validate(const std::string& prefix) const {
  require_positive(prefix + "step_s", step_s);
  process_noise.validate(prefix + "process_noise.");
  require_positive(prefix + "gps_noise_std_m", gps_noise_std_m);
  ukf.validate(3, prefix + "ukf.");
}

std::string LocalFilterSummary::report() const {
  std::ostringstream out;
  out << "steps: " << steps << "\npredict-only steps (no GPS): " << predict_only_steps << "\n"
      << ukf.report();
  return out.str();
}

LocalUavFilter::LocalUavFilter(const LocalFilterOptions& options)
    : options_((options.validate(), options)),
      filter_(options.ukf, uav_state_angles()),
      process_noise_(options.process_noise.covariance()) {}

void LocalUavFilter::initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance) {
  filter_.initialize(mean, covariance);
}

void LocalUavFilter::step(const model::Maneuver& maneuver, const std::optional<Eigen::Vector2d>& gps_m) {
  ++steps_;
  filter_.predict(SmoothTurnProcess{maneuver, options_.step_s, options_.integrator}, process_noise_);
  if (!gps_m || !filter_.update(GpsMeasurement<3>{options_.gps_noise_std_m}, *gps_m).accepted)
    ++predict_only_steps_;
}

void LocalUavFilter::update(const Eigen::Vector2d& gps_m) {
  filter_.update(GpsMeasurement<3>{options_.gps_noise_std_m}, gps_m);
}

LocalFilterSummary LocalUavFilter::summary() const {
  return {steps_, predict_only_steps_, filter_.summary()};
}

}  // namespace acda::estimation
