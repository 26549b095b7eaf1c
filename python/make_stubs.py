"""Writes the package's type stubs (.pyi) next to its modules, from the built module itself: mypy's stubgen
(Debian's mypy), then pybind11's array notation, numpy.ndarray[numpy.float64[m,1]], made plain
numpy.ndarray, pybind11's `function` made typing.Callable, and the package's submodules (attributes of
acda._core, stubbed as acda.uq, ...) imported from their own stubs. Run by the build after the module is linked:
    python3 make_stubs.py PACKAGE_PARENT_DIR
"""
import importlib
import pathlib
import re
import sys
import types

from mypy import stubgen

parent = pathlib.Path(sys.argv[1])
sys.path.insert(0, str(parent))
package = importlib.import_module("acda")
submodules = [name for name in package.__all__ if isinstance(getattr(package, name), types.ModuleType)]
modules = ["acda", "acda._core", *["acda." + name for name in submodules]]
options = stubgen.parse_options(["-q", "-o", str(parent), *[arg for module in modules for arg in ("-m", module)]])
stubgen.generate_stubs(options)
for stub in (parent / "acda").glob("*.pyi"):
    text = re.sub(r"numpy\.ndarray\[[^\]]*\]\]", "numpy.ndarray", stub.read_text())
    text = re.sub(r"numpy\.ndarray\[numpy\.\w+\]", "numpy.ndarray", text)
    if re.search(r"\bfunction\b", text):
        text = re.sub(r"\bfunction\b", "Callable[..., Any]", text)
        text = "from typing import Any, Callable\n" + text
    if stub.name == "__init__.pyi":
        names = re.search(r"from \._core import (.*)", text).group(1).split(", ")
        core = [name for name in names if name.split(" as ")[0] not in submodules]
        own = [name for name in names if name.split(" as ")[0] in submodules]
        text = re.sub(r"from \._core import .*", "from . import " + ", ".join(own) + "\nfrom ._core import " +
                      ", ".join(core), text)
    stub.write_text(text)
