"""acda: directional antenna control for UAV-to-UAV links, learned online under uncertain mobility.

Configuration: Config() (the defaults, the paper's study), parse_config(text), load_config(path),
config_from_dict(keys): the keys, defaults and messages of acda's config file (acda config prints them);
Config.to_toml(), to_dict() and save(path) write it back.

Submodules:
    acda.uq       distributions, Gauss rules, the registered uncertainty backends (register_backend: one of
                  yours), expectations of Python callables
    acda.model    the gain pattern, link budget and RSSI vectorised over numpy arrays; the maneuver mappings
                  (OneStepPrediction, MultiStepPrediction) for uq.expectation; MobilityModel;
                  register_maneuver_process(name, description, factory): how a UAV of yours maneuvers
    acda.estimation  LocalFilter, remote_estimator(name, config, seed) (Table I's estimators), IntentionEstimator,
                  stepped with numpy inputs; study_inputs(config, seed): the data Table I runs them on;
                  register_remote_estimator(name, description, factory, modes): an estimator of yours
    acda.sim      simulate(config, seed, controller): trajectory.csv as a numpy record array
    acda.control  ControllerInput; register_controller(name, description, factory): a controller of yours;
                  learned_trace(config, seed, controller): the learned controller's trace
    acda.studies  table1, table2, table3, compare_solvers, compare_backends, reproduce: the commands' studies,
                  their tables as dicts of numpy columns

Invalid input raises acda.InvalidArgument (a ValueError) with the library's message: the field, the value,
what is allowed.
"""
import sys as _sys

from ._core import (Config, InvalidArgument, NumericalFailure, __version__, config_from_dict, load_config,
                    parse_config, control, estimation, model, sim, studies, uq)

_sys.modules[__name__ + ".uq"] = uq
_sys.modules[__name__ + ".model"] = model
_sys.modules[__name__ + ".estimation"] = estimation
_sys.modules[__name__ + ".sim"] = sim
_sys.modules[__name__ + ".control"] = control
_sys.modules[__name__ + ".studies"] = studies

__all__ = ["Config", "InvalidArgument", "NumericalFailure", "config_from_dict", "load_config", "parse_config",
           "control", "estimation", "model", "sim", "studies", "uq", "__version__"]
