# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared fixtures of the posturelab module's tests: the command line beside it and the scenes.

ctest sets POSTURELAB_CLI (the posturelab-cli built with the module) and POSTURELAB_SCENES_DIR;
run by hand: PYTHONPATH=build/python POSTURELAB_CLI=build/app/posturelab-cli /usr/bin/python3 -m pytest python/tests
"""
import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def scenes_dir():
    return pathlib.Path(os.environ.get("POSTURELAB_SCENES_DIR", ROOT / "scenes"))


@pytest.fixture(scope="session")
def cli():
    """Runs posturelab-cli with arguments; returns the CompletedProcess (text)."""
    path = os.environ.get("POSTURELAB_CLI", str(ROOT / "build" / "app" / "posturelab-cli"))
    if not os.path.exists(path):
        pytest.fail(f"posturelab-cli not found at {path} (set POSTURELAB_CLI)")

    def run(*args):
        return subprocess.run([path, *map(str, args)], capture_output=True, text=True, check=False)

    return run


@pytest.fixture(scope="session")
def cli_json(cli):
    """Runs a posturelab-cli command that prints JSON; returns the parsed document."""

    def run(*args):
        done = cli(*args)
        assert done.returncode == 0, done.stderr
        return json.loads(done.stdout)

    return run
