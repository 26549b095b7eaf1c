// The whole command line of `acda`: every subcommand added to one CLI11 app.
#include "commands.hpp"

namespace acda::app {

void add_commands(CLI::App& app) {
  app.description(kProgramDescription);
  app.require_subcommand(1);
  add_config_command(app);
  add_simulate_command(app);
  add_uq_command(app);
  add_estimate_command(app);
  add_control_command(app);
  add_compare_solvers_command(app);
  add_reproduce_command(app);
  add_long_flight_command(app);
  add_network_command(app);
  add_climb_intention_command(app);
  add_list_command(app);
}

}  // namespace acda::app
