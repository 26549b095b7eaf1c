// A mobility model of your own: a zigzag maneuver process (the mean speed of the speed pdf, the curvature
// switching between +c and -c every `period_s`, c one standard deviation of the curvature pdf, the first
// sign drawn at random). Registered by name, a config names it (`uav2.mobility.process = "zigzag"`); here
// the scenario is given it directly, the simulator flies it, and Table II's controllers, which assume the
// paper's random switching, face the mismatch.
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include "acda/model/maneuver_process.hpp"
#include "acda/random.hpp"
#include "acda/sim/simulator.hpp"
#include "acda/solvers/register.hpp"
#include "acda/studies/table2.hpp"

namespace {

class ZigzagProcess final : public acda::model::ManeuverProcess {
 public:
  explicit ZigzagProcess(double period_s) : period_s_(period_s) {}
  std::string name() const override { return "zigzag"; }
  acda::model::ManeuverSchedule sample(const acda::model::MobilityModel& mobility, int steps, double step_s,
                                       acda::Rng& rng) const override {
    const double first_sign = std::bernoulli_distribution(0.5)(rng) ? 1.0 : -1.0;
    acda::model::ManeuverSchedule schedule;
    schedule.maneuvers.resize(static_cast<std::size_t>(steps));
    schedule.switched.assign(static_cast<std::size_t>(steps), 0);
    for (int k = 0; k < steps; ++k) {
      const auto leg = static_cast<long>(std::floor(k * step_s / period_s_));
      const double sign = leg % 2 == 0 ? first_sign : -first_sign;
      schedule.maneuvers[k] = {mobility.mean_speed_mps(), sign * mobility.curvature_spread_per_m()};
      schedule.switched[k] =
          k > 0 && schedule.maneuvers[k].curvature_per_m != schedule.maneuvers[k - 1].curvature_per_m;
    }
    return schedule;
  }

 private:
  double period_s_;
};

}  // namespace

int main() {
  using namespace acda;
  solvers::register_solvers();
  model::maneuver_process_registry().add("zigzag", "mean speed, curvature +-1 sd switching every 5 s",
                                         [] { return std::make_shared<const ZigzagProcess>(5.0); });

  sim::Scenario scenario;
  scenario.uavs[1].maneuver_process = model::make_maneuver_process("uav2.mobility.process", "zigzag");

  // The simulator flies it: the remote's speed is the pdf's mean (12.5 m/s) at every step, and its
  // curvature alternates between +-0.01 1/m.
  control::HoldHeadingController hold;  // the antennas do not matter here
  const sim::Realization flight = sim::simulate(scenario, 7, {&hold, &hold});
  int switches = 0;
  for (std::size_t k = 0; k < flight.steps.size(); ++k) {
    const model::Maneuver& maneuver = flight.steps[k].maneuver[1];
    if (maneuver.speed_mps != 12.5 || std::abs(std::abs(maneuver.curvature_per_m) - 0.01) > 1e-12)
      return 1;
    switches += k > 0 && maneuver.curvature_per_m != flight.steps[k - 1].maneuver[1].curvature_per_m;
  }
  std::printf("zigzag: %zu steps at 12.5 m/s, %d switches of curvature\n", flight.steps.size(), switches);

  studies::Table2Spec table;
  table.controllers = {"oracle", "learned-fused", "gps-alignment"};
  table.realizations = 4;
  for (const sim::ArmSummary& arm : studies::run_table2(scenario, table).summaries)
    std::printf("controller %s, remote zigzagging: mean RSSI %.2f dBm, antenna error %.3f rad\n",
                arm.name.c_str(), arm.rssi_true_dbm.mean, arm.antenna_error_both_rad.mean);
  return 0;
}
