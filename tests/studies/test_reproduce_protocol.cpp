// The protocol parts of `acda reproduce`: which arms its extra Table II runs fly, and on which scenarios.
#include <gtest/gtest.h>

#include "acda/studies/reproduce_protocol.hpp"

namespace acda::studies {
namespace {

std::vector<std::string> names_of(const std::vector<sim::ExperimentArm>& arms) {
  std::vector<std::string> names;
  for (const sim::ExperimentArm& arm : arms)
    names.push_back(arm.name);
  return names;
}

TEST(ReproduceProtocol, TheBackendRowsAreTheLearnedControllersWithEachBackendAndThePapersTracker) {
  EXPECT_EQ(names_of(backend_arms(ControlSettings{})),
            (std::vector<std::string>{"learned-rssi (monte carlo 9)", "learned-fused (monte carlo 9)",
                                      "learned-rssi (unscented)", "learned-fused (unscented)",
                                      "learned-rssi (the paper's tracker)",
                                      "learned-fused (the paper's tracker)"}));
}

TEST(ReproduceProtocol, TheLongLinkMovesOnlyUavTwoAlongTheLineOfTheStarts) {
  sim::Scenario scenario;  // UAV 2 starts 40 m along +x
  const sim::Scenario moved = with_separation(scenario, 1000.0);
  EXPECT_EQ(moved.uavs[0].initial_state, scenario.uavs[0].initial_state);
  EXPECT_NEAR((moved.uavs[1].initial_state.head<2>() - moved.uavs[0].initial_state.head<2>()).norm(), 1000.0,
              1e-9);
  EXPECT_NEAR(moved.uavs[1].initial_state.y(), scenario.uavs[1].initial_state.y(), 1e-9);
  scenario.uavs[1].initial_state.head<2>() = scenario.uavs[0].initial_state.head<2>();  // one start: +x
  EXPECT_NEAR(with_separation(scenario, 50.0).uavs[1].initial_state.x(),
              scenario.uavs[0].initial_state.x() + 50.0, 1e-12);
}

TEST(ReproduceProtocol, TheClosedLoopBelievesTheEstimatedMobilityForBothUavs) {
  model::MobilityModel estimated;
  estimated.speed_min_mps = 9.5;
  const sim::Scenario believed = with_believed_mobility(sim::Scenario{}, estimated);
  for (const sim::UavConfig& uav : believed.uavs)
    EXPECT_EQ(uav.mobility.speed_min_mps, 9.5);
}

}  // namespace
}  // namespace acda::studies
