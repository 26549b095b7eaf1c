"""acda: directional antenna control for UAV-to-UAV links, learned online under uncertain mobility.

Configuration: Config() (the defaults, the paper's study), parse_config(text), load_config(path),
config_from_dict(keys): the keys, defaults and messages of acda's config file (acda config prints them).

Submodules:
    acda.uq       distributions, Gauss rules, the registered uncertainty backends (register_backend: one of
                  yours), expectations of Python callables
    acda.sim      simulate(config, seed, controller): trajectory.csv's columns as numpy arrays
    acda.control  ControllerInput; register_controller(name, description, factory): a controller of yours
    acda.studies  table1(config, realizations, seed), table2(config, realizations, seed, controllers): Tables I
                  and II per realisation

Invalid input raises acda.InvalidArgument (a ValueError) with the library's message: the field, the value,
what is allowed.
"""
import sys as _sys

from ._core import (Config, InvalidArgument, NumericalFailure, __version__, config_from_dict, load_config,
                    parse_config, control, sim, studies, uq)

_sys.modules[__name__ + ".uq"] = uq
_sys.modules[__name__ + ".sim"] = sim
_sys.modules[__name__ + ".control"] = control
_sys.modules[__name__ + ".studies"] = studies

__all__ = ["Config", "InvalidArgument", "NumericalFailure", "config_from_dict", "load_config", "parse_config",
           "control", "sim", "studies", "uq", "__version__"]
