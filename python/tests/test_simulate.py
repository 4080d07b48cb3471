# SPDX-License-Identifier: GPL-3.0-or-later
"""simulate() from Python gives the command line's numbers: summary to the last digit, same trace."""
import _thread
import csv
import gc
import json
import math

import numpy as np
import pytest

import posturelab

CONTROLLERS = ["open-loop", "pd", "feedforward", "computed-torque"]


def read_trace_csv(path):
    """The trace CSV as (header, float64 rows), every value read back exactly."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(v) for v in row] for row in rows[1:]], dtype=np.float64)


def cli_run(cli, scene_path, controller, out, plant=None):
    args = ["run", scene_path, "--controller", controller, "--out", out]
    if plant:
        args += ["--plant", plant]
    done = cli(*args)
    assert done.returncode in (0, 1), done.stderr  # 1: a run diverged (still written)
    summary = json.loads((out / "summary.json").read_text())
    header, trace = read_trace_csv(out / f"trace-{controller}.csv")
    return summary["runs"][0], header, trace


def assert_same_run(run, cli_summary, header, trace):
    assert run.columns == header
    assert run.trace.shape == trace.shape
    assert np.array_equal(run.trace, trace)  # bit for bit: the CSV is round-trip exact
    mine = dict(run.summary)
    theirs = dict(cli_summary)
    assert set(mine) == set(theirs)
    mine.pop("sim_seconds")
    theirs.pop("sim_seconds")
    assert mine == theirs  # every other number to the last digit


@pytest.mark.parametrize("controller", CONTROLLERS)
def test_paper_run_equals_the_cli_run(tmp_path, scenes_dir, cli, controller):
    scene = posturelab.load_scene(scenes_dir / "paper.json")
    run = posturelab.simulate(scene, controller)
    assert_same_run(run, *cli_run(cli, scenes_dir / "paper.json", controller, tmp_path))
    assert run.status == run.summary["status"]
    assert run.controller == controller


@pytest.mark.parametrize("name", ["snake-30.json", "gravity-computed-torque.json", "tight-passage.json"])
def test_other_scenes_equal_the_cli(tmp_path, scenes_dir, cli, name):
    scene = posturelab.load_scene(scenes_dir / name)
    controller = scene.to_dict()["controller"]["type"]
    run = posturelab.simulate(scene, controller)
    assert_same_run(run, *cli_run(cli, scenes_dir / name, controller, tmp_path))


def test_box2d_plant_equals_the_cli(tmp_path, scenes_dir, cli):
    scene = posturelab.load_scene(scenes_dir / "paper.json")
    run = posturelab.simulate(scene, "feedforward", plant="box2d")
    assert run.plant == "box2d"
    assert_same_run(run, *cli_run(cli, scenes_dir / "paper.json", "feedforward", tmp_path, plant="box2d"))


def test_simulating_again_and_after_edits_equals_the_cli_each_time(tmp_path, scenes_dir, cli):
    # simulate keeps the last scene's World and feedforward table per thread, and the stability
    # figures are remembered: each run of this chain must still be the one-shot CLI's run.
    paper = posturelab.load_scene(scenes_dir / "paper.json")
    stiffer = paper.to_dict()
    stiffer["controller"]["kp"] = 6.0
    finer = paper.to_dict()
    finer["simulation"]["dt"] = 0.004
    slower = paper.to_dict()
    slower["timing"]["duration"] = 10.0
    chain = [paper, posturelab.scene_from_dict(stiffer), posturelab.scene_from_dict(finer),
             posturelab.scene_from_dict(slower), paper]
    for k, scene in enumerate(chain):
        path = tmp_path / f"scene-{k}.json"
        scene.save(path)
        run = posturelab.simulate(scene, "feedforward")
        assert_same_run(run, *cli_run(cli, path, "feedforward", tmp_path / f"out-{k}"))


def test_paper_errors_follow_the_papers_ordering(scenes_dir):
    scene = posturelab.load_scene(scenes_dir / "paper.json")
    errors = {c: posturelab.simulate(scene, c).summary["max_posture_error"] for c in ["open-loop", "pd", "feedforward"]}
    assert errors["feedforward"] < errors["pd"] < errors["open-loop"]


def test_trace_is_a_read_only_view_with_the_csv_columns(scenes_dir):
    scene = posturelab.load_scene(scenes_dir / "paper.json")
    run = posturelab.simulate(scene)
    trace = run.trace
    assert trace.dtype == np.float64
    assert trace.shape == (run.steps + 1, len(run.columns))
    assert not trace.flags.owndata  # the run's own memory, not a copy
    assert not trace.flags.writeable
    with pytest.raises(ValueError):
        trace[0, 0] = 1.0
    t = trace[:, run.columns.index("t")]
    assert t[0] == 0.0 and math.isclose(t[-1], 8.0)
    expected = trace.copy()  # a copy in memory of its own
    del run, t  # the view alone keeps the run's memory alive
    gc.collect()
    # Other runs allocate what a freed trace would have given back, and write other numbers
    # into it; the view still reads the first run's rows (and ASan sees any read of freed memory).
    others = [posturelab.simulate(scene, c) for c in ("pd", "open-loop")]
    assert not np.array_equal(others[0].trace, expected)
    assert np.array_equal(trace, expected)


def test_diverged_run_is_a_status(scenes_dir):
    d = posturelab.load_scene(scenes_dir / "paper.json").to_dict()
    d["simulation"]["integrator"] = "semi-implicit-euler"
    run = posturelab.simulate(posturelab.scene_from_dict(d), "pd")
    assert run.status == "diverged"
    assert "diverged" in run.message
    assert np.isfinite(run.trace).all()
    assert run.summary["spectral_radius"] > 1


def test_bad_names_are_value_errors(scenes_dir):
    scene = posturelab.load_scene(scenes_dir / "paper.json")
    with pytest.raises(ValueError, match="unknown controller 'pid'"):
        posturelab.simulate(scene, "pid")
    with pytest.raises(ValueError, match="unknown plant 'ode'"):
        posturelab.simulate(scene, plant="ode")


def test_stability_is_the_runs_spectral_radius(scenes_dir):
    for name in ["paper.json", "snake-30.json", "gravity-computed-torque.json"]:
        scene = posturelab.load_scene(scenes_dir / name)
        for controller in CONTROLLERS:
            run = posturelab.simulate(scene, controller)
            assert posturelab.stability(scene, controller) == run.summary["spectral_radius"], (name, controller)
    paper = posturelab.load_scene(scenes_dir / "paper.json")
    assert posturelab.stability(paper) == posturelab.simulate(paper, "feedforward").summary["spectral_radius"]
    assert posturelab.stability(paper, "pd", plant="box2d") == \
        posturelab.simulate(paper, "pd", plant="box2d").summary["spectral_radius"]


def long_scene(scenes_dir):
    d = posturelab.load_scene(scenes_dir / "snake-30.json").to_dict()
    d["timing"]["duration"] = 2000.0  # 4e5 steps: many seconds unless cancelled
    d["simulation"]["dt"] = 0.005
    d["obstacles"] = []
    return posturelab.scene_from_dict(d)


def test_ctrl_c_cancels_a_simulation(scenes_dir):
    scene = long_scene(scenes_dir)
    seen = []

    def progress(step, steps):
        seen.append(step)
        if len(seen) == 1:
            _thread.interrupt_main()  # as Ctrl+C: SIGINT's Python handler is tripped

    with pytest.raises(KeyboardInterrupt):
        posturelab.simulate(scene, "pd", progress=progress)
    assert len(seen) == 1  # stopped at the next check, long before the end
    # Nothing sticks: the next run goes to the end.
    assert posturelab.simulate(posturelab.load_scene(scenes_dir / "paper.json")).steps == 1600


def test_progress_exception_stops_the_run(scenes_dir):
    scene = long_scene(scenes_dir)

    def progress(step, steps):
        raise RuntimeError(f"stop at {step} of {steps}")

    with pytest.raises(RuntimeError, match="stop at 0 of 400000"):
        posturelab.simulate(scene, "pd", progress=progress)


def test_simulations_in_threads_equal_the_sequential_ones(scenes_dir):
    """simulate releases the GIL, so threads run scenes side by side; the numbers do not change."""
    import threading

    scene = posturelab.load_scene(scenes_dir / "paper.json")
    expected = {c: posturelab.simulate(scene, c) for c in CONTROLLERS}
    results = {}

    def work(controller):
        results[controller] = posturelab.simulate(scene, controller)

    threads = [threading.Thread(target=work, args=(c,)) for c in CONTROLLERS]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    for c in CONTROLLERS:
        assert np.array_equal(results[c].trace, expected[c].trace)
