"""Shared helpers of the metavol module's tests: the command line to compare against, the bundled scenes.

ctest sets PYTHONPATH to the built module and METAVOL_EXE to the built metavol (tests/CMakeLists.txt)."""
import json
import os
import subprocess

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.normpath(os.path.join(HERE, "..", "..", "data"))


def data(name):
    return os.path.join(DATA, name)


def cli(*args, expect=0):
    """Runs metavol; returns (stdout, stderr). Fails unless the exit code is `expect`."""
    exe = os.environ.get("METAVOL_EXE", "metavol")
    done = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
    assert done.returncode == expect, f"metavol {' '.join(map(str, args))}: exit {done.returncode}\n{done.stderr}"
    return done.stdout, done.stderr


def cli_json(*args):
    return json.loads(cli(*args, "--json")[0])


@pytest.fixture
def has_cli():
    if "METAVOL_EXE" not in os.environ:
        pytest.skip("METAVOL_EXE is not set: no command line to compare against")
