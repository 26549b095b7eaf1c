#pragma once
// Each subcommand of `acda` is one file, command_<name>.cpp, which adds itself to the CLI11 app here.
// A subcommand's callback does the work; errors of user input are thrown as acda::InvalidArgument (or
// acda::app::UsageError) and printed once by main().
#include <CLI/CLI.hpp>

namespace acda::app {

inline constexpr const char* kProgramDescription =
    "acda: directional antenna control for UAV-to-UAV links (Liu et al., IEEE TVT 2020)";

/// Sets the program's description and adds every subcommand below to `app` (main() and the generated
/// reference docs/cli.md build the same app).
void add_commands(CLI::App& app);

// (add_<name>_command declarations are added here by each subcommand's file)
void add_config_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_uq_command(CLI::App& app);
void add_estimate_command(CLI::App& app);
void add_control_command(CLI::App& app);
void add_compare_solvers_command(CLI::App& app);
void add_reproduce_command(CLI::App& app);
void add_long_flight_command(CLI::App& app);
void add_network_command(CLI::App& app);
void add_climb_intention_command(CLI::App& app);
void add_list_command(CLI::App& app);

}  // namespace acda::app
