"""docs/tutorial.md as a reader follows it: its config saved as my.toml, its `acda control` run, which prints
the table the page shows; its plotting script on that run's files; its Python study, which prints the command's
means. (Its C++ program is examples/tutorial/first_flight.cpp, built and run by ctest.)

The page's numbers are those of the build ./scripts/run makes (GCC, Release). Another build can round some
floating-point operations differently (another compiler, or another SIMD kernel of SLEEF's vector functions),
and the learned controllers' closed loop (a fit and an optimisation each step, and the particle filter's
resampling) carries such differences into their rows, while the oracle and GPS alignment, which learn nothing,
print the same digits. On this machine GCC and the sanitized clang build now print the same bits on every seed
(realizations.csv and steps.csv compared); the largest per-seed difference ever measured between them was
0.096 dB. So in another build the learned rows' mean RSSI is held to the page's within 0.1 dB, and the other
rows to every digit.
"""
import os
import pathlib
import re
import shlex
import subprocess
import sys

import pytest

import acda  # noqa: F401  (the module under test, as the page's Python block imports it)

TUTORIAL = pathlib.Path(__file__).resolve().parents[2] / "docs" / "tutorial.md"


def fenced_blocks():
    """The page's fenced blocks in order, as (language, text)."""
    return re.findall(r"```(\w*)\n(.*?)```", TUTORIAL.read_text(), re.S)


def block_after(blocks, marker):
    """The block that follows the first block containing `marker`."""
    for index, (_, text) in enumerate(blocks):
        if marker in text:
            return blocks[index + 1][1]
    raise AssertionError(f"docs/tutorial.md has no block with {marker!r}")


def block_with(blocks, language, marker):
    for block_language, text in blocks:
        if block_language == language and marker in text:
            return text
    raise AssertionError(f"docs/tutorial.md has no {language} block with {marker!r}")


def table_rows(text):
    """{controller: [numbers...]} of a printed Table II."""
    rows = {}
    for line in text.splitlines():
        fields = line.split()
        if fields and fields[0] in ("oracle", "learned-rssi", "learned-fused", "gps-alignment"):
            rows[fields[0]] = [float(field) for field in fields[1:] if field != "+-"]
    return rows


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    """The page's config in a fresh directory, and the printed output of the page's `acda control` there."""
    executable = os.environ.get("ACDA_EXECUTABLE")
    if not executable:
        pytest.skip("ACDA_EXECUTABLE (the acda command) not given")
    blocks = fenced_blocks()
    directory = tmp_path_factory.mktemp("tutorial")
    (directory / "my.toml").write_text(block_with(blocks, "toml", "[uav2.mobility]"))
    command = next(line for _, text in blocks for line in text.splitlines() if line.startswith("acda control"))
    environment = {key: value for key, value in os.environ.items() if key != "LD_PRELOAD"}
    printed = subprocess.run([executable, *shlex.split(command)[1:]], cwd=directory, check=True,
                             capture_output=True, text=True, env=environment).stdout
    return blocks, directory, command, printed


PAGES_BUILD = "GNU Release"
LEARNED = ("learned-rssi", "learned-fused")
ANOTHER_BUILDS_BOUND_DB = 0.1  # the largest per-seed |GCC - clang| measured (0.096 dB)


def test_the_command_prints_the_table_the_page_shows(study):
    blocks, _, command, printed = study
    shown = table_rows(block_after(blocks, command))
    assert len(shown) == 4
    rows = table_rows(printed)
    assert rows.keys() == shown.keys()
    if os.environ.get("ACDA_BUILD") == PAGES_BUILD:
        assert rows == shown
        return
    for name, numbers in shown.items():
        if name in LEARNED:
            assert abs(rows[name][0] - numbers[0]) <= ANOTHER_BUILDS_BOUND_DB, name
        else:
            assert rows[name] == numbers, name


def test_the_plotting_script_draws_the_figure_from_the_runs_files(study):
    pytest.importorskip("matplotlib")
    blocks, directory, _, _ = study
    (directory / "plot_my.py").write_text(block_with(blocks, "python", "antenna_error.png"))
    subprocess.run([sys.executable, "plot_my.py", "out/my-study"], cwd=directory, check=True)
    assert (directory / "out" / "my-study" / "antenna_error.png").stat().st_size > 0


def test_the_python_study_prints_the_commands_means(study, capsys, monkeypatch):
    blocks, directory, _, printed = study
    monkeypatch.chdir(directory)
    exec(block_with(blocks, "python", "acda.load_config"), {})
    means = {line.split()[0]: float(line.split()[1]) for line in capsys.readouterr().out.splitlines()}
    assert means == {name: numbers[0] for name, numbers in table_rows(printed).items()}
