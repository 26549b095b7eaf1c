// `acda simulate`: one realisation of the two UAVs under the chosen antenna controller, written as
// trajectory.csv and summary.json.
#include <array>
#include <cstdint>
#include <iostream>
#include <memory>
#include <string>

#include "acda/control/antenna_controller.hpp"
#include "acda/sim/simulator.hpp"
#include "acda/studies/table2.hpp"
#include "commands.hpp"
#include "config_file.hpp"
#include "output_directory.hpp"
#include "output_summary.hpp"
#include "output_trajectory.hpp"
#include "seed_option.hpp"

namespace acda::app {
namespace {

struct SimulateOptions {
  std::string config_file;
  std::uint64_t seed = 1;
  std::string controller = "oracle";
  std::string out_dir = "out/simulate";
};

void run_simulate(const SimulateOptions& options) {
  const Config config = load_config_or_defaults(options.config_file);
  const studies::ControllerFactory make =
      studies::controller_registry().factory("--controller", options.controller);
  OutputDirectory out(options.out_dir, "--out", "simulate");
  std::array<std::unique_ptr<control::AntennaController>, sim::kUavCount> controllers;
  std::array<control::AntennaController*, sim::kUavCount> driving{};
  for (std::size_t uav = 0; uav < sim::kUavCount; ++uav) {
    controllers[uav] = make({config.scenario, static_cast<int>(uav), config.control});
    driving[uav] = controllers[uav].get();
  }
  const sim::Realization realization = sim::simulate(config.scenario, options.seed, driving);

  const SimulationRun run{config, options.config_file, options.controller, realization};
  const SimulationMetrics metrics = sim::realization_metrics(realization);
  out.write({{"trajectory.csv", trajectory_csv(realization)},
             {"summary.json", simulation_summary_json(run, metrics).dump(2) + "\n"}});
  out.commit();
  std::cout << simulation_summary_line(run, metrics) << " -> " << options.out_dir
            << "/{trajectory.csv,summary.json}\n";
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* command = app.add_subcommand(
      "simulate",
      "Simulate one realisation of both UAVs, antennas and measurements; write trajectory.csv and "
      "summary.json");
  add_config_option(*command, options->config_file);
  add_seed_option(*command, options->seed, "Seed of the realisation; the same seed gives the same files");
  command
      ->add_option(
          "--controller", options->controller,
          "Antenna controller of both UAVs, by its registered name (`acda list controllers`): oracle (points "
          "at the true optimal heading gamma), hold (motor at rest, the antenna turns with its UAV), "
          "gps-alignment, learned-rssi, learned-fused (with the config's [control] settings)")
      ->capture_default_str();
  command->add_option("--out", options->out_dir, kOutputDirectoryHelp)
      ->type_name("DIR")
      ->capture_default_str();
  command->callback([options] { run_simulate(*options); });
}

}  // namespace acda::app
