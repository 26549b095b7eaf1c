#pragma once
// Table II (Section V): antenna controllers flown on the same seeds, so that their metrics are paired. The
// controllers are named from the controller registry, which holds the library's own
//   oracle          the true optimum from the true states (the upper limit)
//   learned-rssi    the learned controller, RSSI only after the learning phase (GPS-denied)
//   learned-fused   the learned controller, GPS and RSSI fused after the learning phase
//   gps-alignment   the antenna along the GPS line of sight, environment ignored
//   hold            the antenna's rate held at zero
// and any a user adds, which a Table II spec can then name beside the built-ins.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "acda/control/antenna_controller.hpp"
#include "acda/registry.hpp"
#include "acda/sim/experiment.hpp"
#include "acda/studies/control_settings.hpp"

namespace acda::studies {

/// What a controller is made with, once per UAV per realisation.
struct ControllerRequest {
  const sim::Scenario& scenario;  ///< the scenario flown
  int uav = 0;  ///< 0 or 1: whose controller (its antenna, its motor limit; the other UAV is the remote)
  const ControlSettings& settings;  ///< the learned controllers' settings
};

/// Makes one UAV's controller for one realisation.
using ControllerFactory =
    std::function<std::unique_ptr<control::AntennaController>(const ControllerRequest&)>;
/// The registry of antenna controllers.
using ControllerRegistry = Registry<ControllerFactory>;

/// The one registry of antenna controllers, with the library's own registered. A learned controller needs
/// its fitter and optimiser registered (acda::solvers::register_solvers() for the solver back-ends).
ControllerRegistry& controller_registry();

/// The rows of Table II: oracle, learned-rssi, learned-fused, gps-alignment.
const std::vector<std::string>& table2_controllers();

/// The controllers' study (Table II): which controllers, on which seeds.
struct Table2Spec {
  ControlSettings control;                                      ///< the learned controllers' settings
  std::vector<std::string> controllers = table2_controllers();  ///< registered names, one row each, in order
  std::uint64_t first_seed = 1;                                 ///< s: the seeds are s..s+R-1
  int realizations = 10;                                        ///< R, >= 1 (the paper: 10)
  int jobs = 1;  ///< threads (0: every core); the result does not depend on it
  /// Throws InvalidArgument naming "table2.<field>" or "control.<field>" (the settings for `scenario`).
  void validate(const sim::Scenario& scenario) const;
};

/// An arm per name of `controllers` (each UAV's controller made from the registry with `settings` for every
/// realisation). Throws InvalidArgument naming `field` for an unknown name or a name given twice.
std::vector<sim::ExperimentArm> controller_arms(const std::vector<std::string>& controllers,
                                                const ControlSettings& settings,
                                                const std::string& field = "table2.controllers");

/// Table II's arms with `settings`, in the order of table2_controllers().
std::vector<sim::ExperimentArm> table2_arms(const ControlSettings& settings);

/// The options of the experiment behind `spec`: its seeds, realisations and jobs, and the settings'
/// metrics_from_step.
sim::ExperimentOptions experiment_options(const Table2Spec& spec);

/// Runs every controller of `spec` on `scenario`. Validates both.
sim::ExperimentResult run_table2(const sim::Scenario& scenario, const Table2Spec& spec,
                                 const sim::ExperimentProgress& progress = {});

}  // namespace acda::studies
