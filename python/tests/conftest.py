"""The suite's shared helper: the acda command, run as the user would, for the tests that compare with it."""
import os
import subprocess

import pytest


@pytest.fixture
def run_acda():
    """Runs `acda ARGS...` ($ACDA_EXECUTABLE; the test is skipped without it) in the environment the suite
    has, less the sanitizers' preloaded runtime, which the interpreter needs and a sanitized executable of its
    own runtime refuses."""
    executable = os.environ.get("ACDA_EXECUTABLE")
    if not executable:
        pytest.skip("ACDA_EXECUTABLE (the acda command) not given")
    environment = {key: value for key, value in os.environ.items() if key != "LD_PRELOAD"}

    def run(*arguments):
        return subprocess.run([executable, *arguments], check=True, capture_output=True, env=environment)

    return run
