"""The type stubs written from the built module: every public name of each module has its stub, and mypy
checks a user's code against them (a right use passes, a wrong type is caught)."""
import ast
import importlib
import pathlib
import subprocess
import sys
import types

import pytest

import acda

package = pathlib.Path(acda.__file__).parent
if not (package / "uq.pyi").exists():
    pytest.skip("no type stubs in this build (mypy's stubgen was not found)", allow_module_level=True)


submodules = ["acda." + name for name in acda.__all__ if isinstance(getattr(acda, name), types.ModuleType)]


@pytest.mark.parametrize("module", ["acda", *submodules])
def test_every_public_name_has_its_stub(module):
    stub = package / ("__init__.pyi" if module == "acda" else module.split(".")[1] + ".pyi")
    tree = ast.parse(stub.read_text())
    stubbed = set()
    for node in tree.body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            stubbed.add(node.name)
        elif isinstance(node, ast.ImportFrom):
            stubbed.update(alias.asname or alias.name for alias in node.names)
    public = {name for name in dir(importlib.import_module(module)) if not name.startswith("_")}
    public -= {"annotations"}
    assert public <= stubbed, sorted(public - stubbed)


def mypy(tmp_path, code):
    source = tmp_path / "use.py"
    source.write_text(code)
    return subprocess.run([sys.executable, "-m", "mypy", "--no-error-summary", "--cache-dir", str(tmp_path / "cache"),
                           str(source)], capture_output=True, text=True, cwd=package.parent)


def test_mypy_checks_a_users_code_against_the_stubs(tmp_path):
    right = ("import acda, acda.uq as uq\n"
             "mean: float = uq.Normal(0.0, 1.0).mean()\n"
             "config: acda.Config = acda.config_from_dict({'duration_s': 30.0})\n"
             "table: dict = acda.studies.table2(config, realizations=2, controllers=['hold'])\n")
    assert mypy(tmp_path, right).returncode == 0, mypy(tmp_path, right).stdout
    wrong = mypy(tmp_path, right + "name: str = uq.Normal(0.0, 1.0).mean()\n")
    assert wrong.returncode != 0 and "Incompatible types in assignment" in wrong.stdout
