#include "acda/studies/reproduce_protocol.hpp"

#include "acda/studies/table2.hpp"

namespace acda::studies {

std::vector<sim::ExperimentArm> learned_arms(const ControlSettings& settings, const std::string& suffix,
                                             const sim::Scenario* believed) {
  std::vector<sim::ExperimentArm> arms;
  for (sim::ExperimentArm& arm : table2_arms(settings)) {
    if (arm.name.rfind("learned", 0) != 0)
      continue;
    arm.name += suffix;
    if (believed != nullptr)
      arm.make = [make = arm.make, scenario = *believed](const sim::Scenario&, int uav) {
        return make(scenario, uav);
      };
    arms.push_back(std::move(arm));
  }
  return arms;
}

std::vector<sim::ExperimentArm> backend_arms(const ControlSettings& settings) {
  std::vector<sim::ExperimentArm> arms;
  const auto append = [&arms](std::vector<sim::ExperimentArm> more) {
    for (sim::ExperimentArm& arm : more)
      arms.push_back(std::move(arm));
  };
  ControlSettings monte_carlo = settings;
  monte_carlo.backend = "monte-carlo";  // as many samples as the MPCM rule has points
  monte_carlo.backend_points = settings.backend_points * settings.backend_points;
  append(learned_arms(monte_carlo, " (monte carlo " + std::to_string(monte_carlo.backend_points) + ")"));
  ControlSettings unscented = settings;
  unscented.backend = "unscented";
  append(learned_arms(unscented, " (unscented)"));
  ControlSettings paper = settings;  // the paper's tracker: the MPCM-UKF, no aim over the link
  paper.particle_filter_particles = 0;
  paper.remote_antenna = RemoteAntennaPlacement::kOptimum;
  append(learned_arms(paper, " (the paper's tracker)"));
  return arms;
}

sim::Scenario with_separation(const sim::Scenario& scenario, double metres) {
  sim::Scenario moved = scenario;
  const Eigen::Vector2d from = scenario.uavs[0].initial_state.head<2>();
  Eigen::Vector2d line = scenario.uavs[1].initial_state.head<2>() - from;
  if (!(line.norm() > 0.0))
    line = Eigen::Vector2d::UnitX();
  moved.uavs[1].initial_state.head<2>() = from + metres * line.normalized();
  return moved;
}

sim::Scenario with_believed_mobility(const sim::Scenario& scenario, const model::MobilityModel& estimated) {
  sim::Scenario believed = scenario;
  for (sim::UavConfig& uav : believed.uavs)
    uav.mobility = estimated;
  return believed;
}

}  // namespace acda::studies
