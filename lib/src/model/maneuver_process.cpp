#include "acda/model/maneuver_process.hpp"

#include <algorithm>
#include <cmath>

#include <boost/random/normal_distribution.hpp>

namespace acda::model {

ManeuverSchedule SmoothTurnProcess::sample(const MobilityModel& mobility, int steps, double step_s,
                                           Rng& rng) const {
  return sample_maneuver_schedule(mobility, steps, step_s, rng);
}

ManeuverSchedule GaussMarkovProcess::sample(const MobilityModel& mobility, int steps, double step_s,
                                            Rng& rng) const {
  ManeuverSchedule schedule;
  schedule.maneuvers.resize(static_cast<std::size_t>(std::max(steps, 0)));
  schedule.switched.assign(schedule.maneuvers.size(), 0);
  // x[k+1] = a x[k] + sqrt(1 - a^2) w[k], x[0] and w standard normal: stationary N(0, 1), lag-1
  // correlation a; the maneuver is mean + std * x.
  const double a = std::exp(-mobility.switch_rate_per_s * step_s);
  const double innovation = std::sqrt(std::max(1.0 - a * a, 0.0));
  boost::random::normal_distribution<double> normal(0.0, 1.0);
  const uq::Support speed_support = mobility.speed_support();
  const double speed_mean = mobility.mean_speed_mps(), speed_std = std::sqrt(mobility.speed_variance());
  const double curvature_mean = mobility.mean_curvature_per_m(),
               curvature_std = mobility.curvature_spread_per_m();
  const uq::Support curvature_support = mobility.maneuver_distribution().marginal(1).support();
  double speed = normal(rng), curvature = normal(rng);
  for (Maneuver& maneuver : schedule.maneuvers) {
    maneuver.speed_mps = std::clamp(speed_mean + speed_std * speed, speed_support.lower, speed_support.upper);
    maneuver.curvature_per_m = std::clamp(curvature_mean + curvature_std * curvature, curvature_support.lower,
                                          curvature_support.upper);
    speed = a * speed + innovation * normal(rng);
    curvature = a * curvature + innovation * normal(rng);
  }
  return schedule;
}

ManeuverProcessRegistry& maneuver_process_registry() {
  static ManeuverProcessRegistry registry("maneuver process", [](ManeuverProcessRegistry& r) {
    r.add("smooth-turn", "the paper's random switching: Exp(lambda) durations, new maneuvers from the pdfs",
          [] { return std::make_shared<const SmoothTurnProcess>(); });
    r.add("gauss-markov",
          "speed and curvature Gauss-Markov with the pdfs' means and variances, correlation exp(-lambda dt)",
          [] { return std::make_shared<const GaussMarkovProcess>(); });
  });
  return registry;
}

std::shared_ptr<const ManeuverProcess> make_maneuver_process(const std::string& field,
                                                             const std::string& name) {
  std::shared_ptr<const ManeuverProcess> process = maneuver_process_registry().factory(field, name)();
  if (!process)
    throw InvalidArgument(field, "\"" + name + "\"", "its factory made no maneuver process");
  return process;
}

}  // namespace acda::model
