#include "acda/studies/table2.hpp"

#include <algorithm>

#include "acda/control/gps_alignment_controller.hpp"
#include "acda/control/learned_controller.hpp"
#include "acda/control/optimizer_registry.hpp"
#include "acda/learning/fitter_registry.hpp"
#include "acda/require.hpp"

namespace acda::studies {

namespace {

ControllerFactory learned(estimation::MeasurementMode mode) {
  return [mode](const ControllerRequest& r) -> std::unique_ptr<control::AntennaController> {
    const ControlSettings& settings = r.settings;
    require_control_phase(settings, r.scenario);
    const learning::FitSetup setup =
        fit_setup(r.scenario, r.uav, settings.environment_parameters == EnvironmentSource::kTrue);
    return std::make_unique<control::LearnedController>(
        learned_options(settings, r.scenario, r.uav, mode),
        learning::make_fitter(settings.fitter, fitter_request(settings, setup), "control.fitter"),
        control::make_optimizer(settings.optimizer, {}, "control.optimizer"));
  };
}

void register_builtin_controllers(ControllerRegistry& registry) {
  registry.add("oracle", "the true optimum from the true states (the upper limit)",
               [](const ControllerRequest& r) -> std::unique_ptr<control::AntennaController> {
                 return std::make_unique<control::OracleController>(
                     r.scenario.uavs[static_cast<std::size_t>(r.uav)].antenna.environment_shift_rad);
               });
  registry.add("learned-rssi", "the learned controller, RSSI only after the learning phase (GPS-denied)",
               learned(estimation::MeasurementMode::kRssi));
  registry.add("learned-fused", "the learned controller, GPS and RSSI fused after the learning phase",
               learned(estimation::MeasurementMode::kFused));
  registry.add("gps-alignment", "the antenna along the GPS line of sight, the environment ignored",
               [](const ControllerRequest&) -> std::unique_ptr<control::AntennaController> {
                 return std::make_unique<control::GpsAlignmentController>();
               });
  registry.add("hold", "the antenna's rate held at zero (it turns with its UAV)",
               [](const ControllerRequest&) -> std::unique_ptr<control::AntennaController> {
                 return std::make_unique<control::HoldHeadingController>();
               });
}

}  // namespace

ControllerRegistry& controller_registry() {
  static ControllerRegistry registry("antenna controller", register_builtin_controllers);
  return registry;
}

const std::vector<std::string>& table2_controllers() {
  static const std::vector<std::string> names = {"oracle", "learned-rssi", "learned-fused", "gps-alignment"};
  return names;
}

std::vector<sim::ExperimentArm> controller_arms(const std::vector<std::string>& controllers,
                                                const ControlSettings& settings, const std::string& field) {
  std::vector<sim::ExperimentArm> arms;
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    const std::string& name = controllers[i];
    if (std::find(controllers.begin(), controllers.begin() + static_cast<std::ptrdiff_t>(i), name) !=
        controllers.begin() + static_cast<std::ptrdiff_t>(i))
      throw InvalidArgument(field, "\"" + name + "\"", "must name each controller once");
    arms.push_back({name, [factory = controller_registry().factory(field, name), settings](
                              const sim::Scenario& scenario, int uav) {
                      return factory(ControllerRequest{scenario, uav, settings});
                    }});
  }
  return arms;
}

std::vector<sim::ExperimentArm> table2_arms(const ControlSettings& settings) {
  return controller_arms(table2_controllers(), settings);
}

void Table2Spec::validate(const sim::Scenario& scenario) const {
  control.validate(scenario);
  if (controllers.empty())
    throw InvalidArgument("table2.controllers", "[]", "must name at least one controller");
  controller_arms(controllers, control);
  sim::ExperimentOptions options = experiment_options(*this);
  options.validate("table2.");
  require_metrics_window(control, scenario);
}

sim::ExperimentOptions experiment_options(const Table2Spec& spec) {
  sim::ExperimentOptions options;
  options.first_seed = spec.first_seed;
  options.realizations = spec.realizations;
  options.jobs = spec.jobs;
  options.metrics_from_step = spec.control.metrics_from_step;
  return options;
}

sim::ExperimentResult run_table2(const sim::Scenario& scenario, const Table2Spec& spec,
                                 const sim::ExperimentProgress& progress) {
  spec.validate(scenario);
  return sim::run_experiment(scenario, controller_arms(spec.controllers, spec.control),
                             experiment_options(spec), progress);
}

}  // namespace acda::studies
