# SPDX-License-Identifier: GPL-3.0-or-later
"""examples/kp_sweep.py runs to the end: a table, the best run, a plot when matplotlib is there."""
import importlib.util
import os
import subprocess
import sys

from conftest import ROOT


def test_kp_sweep_example_runs(tmp_path):
    figure = tmp_path / "kp.png"
    env = dict(os.environ)
    done = subprocess.run([sys.executable, str(ROOT / "examples" / "kp_sweep.py"), "--points", "4", "--plot", str(figure)],
                          capture_output=True, text=True, env=env, check=False)
    assert done.returncode == 0, done.stderr
    assert done.stdout.count(" pd ") == 4 and done.stdout.count(" feedforward ") == 4
    assert "best: kp = " in done.stdout
    if importlib.util.find_spec("matplotlib") is None:
        assert "no plot" in done.stderr
        assert not figure.exists()
    else:
        assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
