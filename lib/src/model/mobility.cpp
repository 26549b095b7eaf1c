#include "acda/model/mobility.hpp"

#include <cmath>

#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_real_distribution.hpp>

#include "acda/model/angles.hpp"
#include "acda/parameter_ranges.hpp"
#include "acda/require.hpp"
#include "acda/uq/distributions.hpp"
#include "switching_draws.hpp"

namespace acda::model {

namespace {

// sin(x)/x and (1 - cos x)/x, stable near x = 0 (series to the order where the remainder is below 1e-17).
double sinc(double x) {
  if (std::abs(x) < 1e-4)
    return 1.0 - x * x / 6.0;
  return std::sin(x) / x;
}
double versinc(double x) {
  if (std::abs(x) < 1e-4)
    return x / 2.0 - x * x * x / 24.0;
  return (1.0 - std::cos(x)) / x;
}

// A pdf given in place of a parameter pair: its mean in `mean`, its standard deviation at most `spread_max`.
void require_moments_in(const std::string& field, const uq::Distribution& pdf, const ValueRange& mean,
                        double spread_max) {
  const double mean_value = pdf.mean(), spread_value = std::sqrt(pdf.variance());
  if (!mean.contains(mean_value))
    throw InvalidArgument(field, pdf.describe(),
                          "its mean " + to_text(mean_value) + " must be in " + mean.text());
  if (!(spread_value <= spread_max))
    throw InvalidArgument(
        field, pdf.describe(),
        "its standard deviation " + to_text(spread_value) + " must be at most " + to_text(spread_max));
}

}  // namespace

UavState step_smooth_turn(const UavState& state, const Maneuver& maneuver, double step_s,
                          MotionIntegrator integrator) {
  const double heading = state[kStateHeading];
  return step_smooth_turn(state, std::cos(heading), std::sin(heading), maneuver, step_s, integrator);
}

void detail::exact_arc_offsets(double distance_m, double turn_rad, double& along_m, double& across_m) {
  along_m = distance_m * sinc(turn_rad);
  across_m = distance_m * versinc(turn_rad);
}

const char* to_string(SwitchProbabilityForm form) {
  return form == SwitchProbabilityForm::kPaper ? "paper" : "exact";
}

void MobilityModel::validate(const std::string& prefix) const {
  require_in(prefix + "speed_min_mps", speed_min_mps, ranges::kSpeedMps);
  require_in(prefix + "speed_max_mps", speed_max_mps, ranges::kSpeedMps);
  if (!(speed_min_mps <= speed_max_mps))
    throw InvalidArgument(prefix + "speed_min_mps", to_text(speed_min_mps),
                          "must be <= speed_max_mps (" + to_text(speed_max_mps) + ")");
  require_in(prefix + "curvature_mean_per_m", curvature_mean_per_m, ranges::kCurvatureMeanPerM);
  require_in(prefix + "curvature_std_per_m", curvature_std_per_m, ranges::kCurvatureStdPerM);
  require_in(prefix + "switch_rate_per_s", switch_rate_per_s, ranges::kSwitchRatePerS);
  if (speed_pdf && !(speed_pdf->support().lower >= 0.0))
    throw InvalidArgument(prefix + "speed_pdf", speed_pdf->describe(),
                          "must have its support in [0, inf): a speed is not negative");
  if (speed_pdf)
    require_moments_in(prefix + "speed_pdf", *speed_pdf, ranges::kSpeedMps, ranges::kSpeedMps.hi);
  if (curvature_pdf)
    require_moments_in(prefix + "curvature_pdf", *curvature_pdf, ranges::kCurvatureMeanPerM,
                       ranges::kCurvatureStdPerM.hi);
}

uq::JointDistribution MobilityModel::maneuver_distribution() const {
  std::shared_ptr<const uq::Distribution> speed = speed_pdf, curvature = curvature_pdf;
  if (!speed)
    speed = std::make_shared<uq::Uniform>(speed_min_mps, speed_max_mps);
  if (!curvature)
    curvature = std::make_shared<uq::Normal>(curvature_mean_per_m, curvature_std_per_m);
  return uq::JointDistribution({speed, curvature}, {"speed_mps", "curvature_per_m"});
}

double MobilityModel::mean_speed_mps() const {
  return speed_pdf ? speed_pdf->mean() : 0.5 * (speed_min_mps + speed_max_mps);
}

double MobilityModel::speed_variance() const {
  return speed_pdf ? speed_pdf->variance() : std::pow(speed_max_mps - speed_min_mps, 2) / 12.0;
}

uq::Support MobilityModel::speed_support() const {
  return speed_pdf ? speed_pdf->support() : uq::Support{speed_min_mps, speed_max_mps};
}

double MobilityModel::mean_curvature_per_m() const {
  return curvature_pdf ? curvature_pdf->mean() : curvature_mean_per_m;
}

double MobilityModel::curvature_spread_per_m() const {
  return curvature_pdf ? std::sqrt(curvature_pdf->variance()) : curvature_std_per_m;
}

double MobilityModel::curvature_variance() const {
  return curvature_pdf ? curvature_pdf->variance() : curvature_std_per_m * curvature_std_per_m;
}

Maneuver draw_maneuver(const MobilityModel& model, Rng& rng) {
  Maneuver maneuver;
  if (model.speed_pdf) {
    maneuver.speed_mps = detail::draw_one(*model.speed_pdf, rng);
  } else {
    // Boost's draw on [a, b) never returns when a == b: a fixed speed is taken as it is.
    boost::random::uniform_real_distribution<double> speed(model.speed_min_mps, model.speed_max_mps);
    maneuver.speed_mps = model.speed_min_mps < model.speed_max_mps ? speed(rng) : model.speed_min_mps;
  }
  if (model.curvature_pdf) {
    maneuver.curvature_per_m = detail::draw_one(*model.curvature_pdf, rng);
  } else {
    boost::random::normal_distribution<double> curvature(model.curvature_mean_per_m,
                                                         model.curvature_std_per_m);
    maneuver.curvature_per_m = model.curvature_std_per_m > 0.0 ? curvature(rng) : model.curvature_mean_per_m;
  }
  return maneuver;
}

ManeuverSchedule sample_maneuver_schedule(const MobilityModel& model, int steps, double step_s, Rng& rng) {
  ManeuverSchedule schedule;
  detail::sample_switching(
      model.switch_rate_per_s, steps, step_s, rng,
      [&model](Rng& engine) { return draw_maneuver(model, engine); }, schedule.maneuvers, schedule.switched);
  return schedule;
}

}  // namespace acda::model
