#include "acda/model/vertical_mobility.hpp"

#include <algorithm>

#include <boost/random/normal_distribution.hpp>

#include "acda/error.hpp"
#include "acda/parameter_ranges.hpp"
#include "acda/require.hpp"
#include "acda/uq/distributions.hpp"
#include "switching_draws.hpp"

namespace acda::model {

std::shared_ptr<const uq::Distribution> VerticalMobility::climb_rate_distribution() const {
  if (climb_rate_pdf)
    return climb_rate_pdf;
  if (!(climb_rate_std_mps > 0.0))
    throw InvalidArgument("climb_rate_std_mps", to_text(climb_rate_std_mps),
                          "must be > 0 for a climb-rate pdf (a fixed climb rate has none)");
  return std::make_shared<uq::Normal>(climb_rate_mean_mps, climb_rate_std_mps);
}

bool VerticalMobility::level() const {
  return !climb_rate_pdf && climb_rate_mean_mps == 0.0 && climb_rate_std_mps == 0.0;
}

void VerticalMobility::validate(const std::string& prefix) const {
  require_in_range(prefix + "climb_rate_mean_mps", climb_rate_mean_mps, -50.0, 50.0);
  require_in_range(prefix + "climb_rate_std_mps", climb_rate_std_mps, 0.0, 50.0);
  require_in(prefix + "switch_rate_per_s", switch_rate_per_s, ranges::kSwitchRatePerS);
  require_in(prefix + "altitude_min_m", altitude_min_m, ranges::kPositionM);
  require_in(prefix + "altitude_max_m", altitude_max_m, ranges::kPositionM);
  if (!(altitude_min_m < altitude_max_m))
    throw InvalidArgument(prefix + "altitude_max_m", to_text(altitude_max_m),
                          "must be > altitude_min_m (" + to_text(altitude_min_m) + ")");
  if (climb_rate_pdf && !(std::abs(climb_rate_pdf->mean()) <= 50.0 && climb_rate_pdf->variance() <= 2500.0))
    throw InvalidArgument(prefix + "climb_rate_pdf", climb_rate_pdf->describe(),
                          "its mean must be in [-50, 50] m/s and its standard deviation at most 50 m/s");
}

double draw_climb_rate(const VerticalMobility& vertical, Rng& rng) {
  if (vertical.climb_rate_pdf)
    return detail::draw_one(*vertical.climb_rate_pdf, rng);
  if (!(vertical.climb_rate_std_mps > 0.0))
    return vertical.climb_rate_mean_mps;  // a fixed climb rate draws nothing
  boost::random::normal_distribution<double> climb(vertical.climb_rate_mean_mps, vertical.climb_rate_std_mps);
  return climb(rng);
}

ClimbSchedule sample_climb_schedule(const VerticalMobility& vertical, int steps, double step_s, Rng& rng) {
  ClimbSchedule schedule;
  detail::sample_switching(
      vertical.switch_rate_per_s, steps, step_s, rng,
      [&vertical](Rng& engine) { return draw_climb_rate(vertical, engine); }, schedule.climb_rates_mps,
      schedule.switched);
  return schedule;
}

uq::JointDistribution maneuver_distribution_3d(const MobilityModel& horizontal,
                                               const VerticalMobility& vertical) {
  const uq::JointDistribution plane = horizontal.maneuver_distribution();
  std::vector<std::shared_ptr<const uq::Distribution>> marginals = plane.marginals();
  std::vector<std::string> names = plane.names();
  marginals.push_back(vertical.climb_rate_distribution());
  names.emplace_back("climb_rate_mps");
  return uq::JointDistribution(std::move(marginals), std::move(names));
}

UavState3d step_flight_3d(const UavState3d& state, const Maneuver& maneuver, double climb_rate_mps,
                          const VerticalMobility& vertical, double step_s, MotionIntegrator integrator) {
  UavState3d next;
  next.head<3>() = step_smooth_turn(state.head<3>(), maneuver, step_s, integrator);
  next[kStateAltitude] = std::clamp(state[kStateAltitude] + climb_rate_mps * step_s, vertical.altitude_min_m,
                                    vertical.altitude_max_m);
  return next;
}

}  // namespace acda::model
