# SPDX-License-Identifier: GPL-3.0-or-later
"""examples/dask_sweep.py runs its sweep on a local Dask cluster; examples/kp_sweep.py runs to the end: a table, the best run, and its plot with matplotlib
(python3-matplotlib, which packaging/install-deps.sh installs); without it, a note and no plot."""
import os
import subprocess
import sys

from conftest import ROOT


def run_example(figure, env):
    done = subprocess.run([sys.executable, str(ROOT / "examples" / "kp_sweep.py"), "--points", "4", "--plot", str(figure)],
                          capture_output=True, text=True, env=env, check=False)
    assert done.returncode == 0, done.stderr
    assert done.stdout.count(" pd ") == 4 and done.stdout.count(" feedforward ") == 4
    assert "best: kp = " in done.stdout
    return done


def test_kp_sweep_example_draws_its_plot(tmp_path):
    figure = tmp_path / "kp.png"
    run_example(figure, dict(os.environ))
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_kp_sweep_example_without_matplotlib_says_so(tmp_path):
    # a matplotlib that cannot be imported, first on the path
    hidden = tmp_path / "hidden"
    hidden.mkdir()
    (hidden / "matplotlib.py").write_text("raise ImportError('hidden by the test')\n")
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(hidden), env.get("PYTHONPATH", "")])
    figure = tmp_path / "kp.png"
    done = run_example(figure, env)
    assert "no plot" in done.stderr
    assert not figure.exists()


def test_dask_sweep_example_runs_on_two_workers(scenes_dir):
    done = subprocess.run([sys.executable, str(ROOT / "examples" / "dask_sweep.py"), str(scenes_dir / "paper.json"),
                           "--points", "2", "--workers", "2"], capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr
    assert "on 2 Dask workers" in done.stdout
    assert done.stdout.count(" pd ") == 4 and done.stdout.count(" feedforward ") == 4
    assert "best: kp = " in done.stdout
