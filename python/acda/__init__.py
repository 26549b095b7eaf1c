"""acda: directional antenna control for UAV-to-UAV links, learned online under uncertain mobility.

Submodules:
    acda.uq   distributions, Gauss rules, the registered uncertainty backends, expectations of Python callables

Invalid input raises acda.InvalidArgument (a ValueError) with the library's message: the field, the value,
what is allowed.
"""
import sys as _sys

from ._core import InvalidArgument, NumericalFailure, __version__, uq

_sys.modules[__name__ + ".uq"] = uq

__all__ = ["InvalidArgument", "NumericalFailure", "uq", "__version__"]
