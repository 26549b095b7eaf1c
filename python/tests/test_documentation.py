"""The Python of the documentation runs as printed: README.md's block, and docs/python.md's blocks one after
the other (each uses the names the ones before it made), each page in a fresh interpreter, as a reader runs
it. Where a page states a result in a comment, the test checks it."""
import os
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]


def python_blocks(page):
    return [text for language, text in re.findall(r"```(\w*)\n(.*?)```", (ROOT / page).read_text(), re.S)
            if language == "python"]


def run_script(script, tmp_path):
    """Runs `script` in a fresh interpreter of this suite's environment, in `tmp_path`."""
    subprocess.run([sys.executable, "-c", script], cwd=tmp_path, check=True, env=dict(os.environ))


def test_the_readmes_python_runs(tmp_path):
    blocks = python_blocks("README.md")
    assert len(blocks) == 1
    run_script(blocks[0] + '\nassert set(table["arms"]) == {"oracle", "gps-alignment"}\n', tmp_path)


def test_the_python_guides_blocks_run_in_turn(tmp_path):
    blocks = python_blocks("docs/python.md")
    assert len(blocks) == 3
    assert '# rssi equals flight["rssi_true_dbm"]' in blocks[0]
    checks = ('assert np.allclose(rssi, flight["rssi_true_dbm"], rtol=0, atol=1e-9)\n'
              # a Python controller commanding 0 is the library's hold, seed for seed
              'assert np.array_equal(table["arms"]["py-hold"]["rssi_true_mean_dbm"],\n'
              '                      table["arms"]["hold"]["rssi_true_mean_dbm"])\n'
              # the Python process flies: one drawn speed in [10, 15] m/s, straight
              'cruise = acda.sim.simulate(cruising, seed=4)\n'
              'speeds = cruise["uav2_speed_mps"]\n'
              'assert np.all(speeds == speeds[0]) and 10.0 <= speeds[0] <= 15.0\n'
              'assert np.all(cruise["uav2_curvature_per_m"] == 0.0)\n'
              # the Python optimiser is a row of the solver comparison, 401 evaluations a call
              'row = solvers["optimizers"]["optimizer"].index("py-grid")\n'
              'assert solvers["optimizers"]["evaluations_per_call"][row] == 401\n')
    run_script("\n".join(blocks) + "\n" + checks, tmp_path)
