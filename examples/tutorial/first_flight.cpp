// docs/tutorial.md's first program: one flight of the paper's scenario, both antennas on the oracle.
#include "acda/control/antenna_controller.hpp"
#include "acda/sim/simulator.hpp"

int main() {
  using namespace acda;
  sim::Scenario scenario;  // the paper's defaults; change any field, then validate
  scenario.validate();
  control::OracleController uav1(scenario.uavs[0].antenna.environment_shift_rad);
  control::OracleController uav2(scenario.uavs[1].antenna.environment_shift_rad);
  const sim::Realization flight = sim::simulate(scenario, /*seed=*/1, {&uav1, &uav2});
  return flight.steps.back().rssi_true_dbm < 0.0 ? 0 : 1;
}
