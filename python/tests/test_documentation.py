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
              'assert set(table["arms"]) == {"hold", "py-hold", "oracle"}\n'
              'assert cruising is not None\n')
    run_script("\n".join(blocks) + "\n" + checks, tmp_path)
