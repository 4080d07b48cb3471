# SPDX-License-Identifier: GPL-3.0-or-later
"""sweep() from Python: the table of posturelab-cli sweep as NumPy columns."""
import _thread
import csv

import numpy as np
import pytest

import posturelab


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def test_sweep_equals_the_cli_table(tmp_path, scenes_dir, cli):
    scene = posturelab.load_scene(scenes_dir / "paper.json")
    table = posturelab.sweep(scene, {"/controller/kp": "1:8:3", "/controller/kv": [0.01, 0.02]},
                             controller="all", jobs=2)
    done = cli("sweep", scenes_dir / "paper.json", "--vary", "/controller/kp=1:8:3", "--vary",
               "/controller/kv=0.01,0.02", "--controller", "all", "--jobs", 2, "--out", tmp_path)
    assert done.returncode == 0, done.stderr
    header, rows = read_csv(tmp_path / "sweep.csv")
    assert list(table) == header
    assert len(table["run"]) == len(rows) == 3 * 2 * 4
    for c, name in enumerate(header):
        if name == "sim_seconds":
            continue
        column = table[name]
        for r, row in enumerate(rows):
            cell = row[c]
            if column.dtype.kind in "fi":
                expected = float("nan") if cell == "" else float(cell)
                assert column[r] == expected or (np.isnan(column[r]) and np.isnan(expected)), (name, r)
            else:
                assert column[r] == cell, (name, r)


def test_grid_order_first_axis_slowest_controllers_fastest(scenes_dir):
    scene = posturelab.load_scene(scenes_dir / "paper.json")
    table = posturelab.sweep(scene, [("/controller/kp", [2.0, 4.0]), ("/simulation/integrator", ["euler", "rk4"])],
                             controller=["pd", "feedforward"], jobs=1)
    assert table["run"].tolist() == list(range(8))
    assert table["/controller/kp"].tolist() == [2, 2, 2, 2, 4, 4, 4, 4]
    assert table["/simulation/integrator"].tolist() == ["euler", "euler", "rk4", "rk4"] * 2
    assert table["controller"].tolist() == ["pd", "feedforward"] * 4
    # A row is the run of its scene: kp = 4, euler, feedforward is the paper run.
    paper = posturelab.simulate(scene, "feedforward").summary
    assert table["max_posture_error"][5] == paper["max_posture_error"]


def test_shard_takes_every_nth_run(scenes_dir):
    scene = posturelab.load_scene(scenes_dir / "paper.json")
    whole = posturelab.sweep(scene, {"/controller/kp": "1:4:4"}, controller="all")
    shard = posturelab.sweep(scene, {"/controller/kp": "1:4:4"}, controller="all", shard="2/3")
    assert shard["run"].tolist() == list(range(1, 16, 3))
    assert np.array_equal(shard["max_tip_error"], whole["max_tip_error"][1::3])


def test_bad_pointers_and_values_are_refused_before_running(scenes_dir):
    scene = posturelab.load_scene(scenes_dir / "paper.json")
    with pytest.raises(ValueError, match="/controller/kpp: not a key"):
        posturelab.sweep(scene, {"/controller/kpp": "1:2:2"})
    with pytest.raises(ValueError, match=r"/simulation/dt = -0.1\): /simulation/dt: "):
        posturelab.sweep(scene, {"/simulation/dt": [0.005, -0.1]})
    with pytest.raises(ValueError, match="a:b:n"):
        posturelab.sweep(scene, {"/controller/kp": "1:2"})


def test_diverged_runs_are_rows(scenes_dir):
    scene = posturelab.load_scene(scenes_dir / "paper.json")
    table = posturelab.sweep(scene, {"/simulation/integrator": "euler,semi-implicit-euler"}, controller="pd")
    assert table["status"].tolist()[1] == "diverged"
    assert table["spectral_radius"][1] > 1


def test_ctrl_c_cancels_a_sweep(scenes_dir):
    scene = posturelab.load_scene(scenes_dir / "snake-30.json")
    calls = []

    def progress(done, total):
        calls.append(done)
        _thread.interrupt_main()

    with pytest.raises(KeyboardInterrupt):
        posturelab.sweep(scene, {"/controller/kp": "1:100:400"}, controller="all", jobs=1, progress=progress)

    assert len(calls) == 1
    assert calls[0] < 1600  # interrupted on the way, not at the end
