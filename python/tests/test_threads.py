# SPDX-License-Identifier: GPL-3.0-or-later
"""The module's released GIL with several Python threads at once: simulate() of every controller
and a sweep with two workers of its own run side by side, and each answer equals the one run
alone. In the tsan build this file runs with ThreadSanitizer preloaded into python3
(test_python_threads_tsan, python/CMakeLists.txt), which reports any data race in the engine
code these threads share (the scene, the models, the sweep's workers)."""
import threading

import numpy as np

import posturelab

CONTROLLERS = ["open-loop", "pd", "feedforward", "computed-torque"]
VARY = {"/controller/kp": [2.0, 4.0], "/controller/kv": [0.01, 0.02]}


def test_simulations_and_a_sweep_in_threads_equal_the_sequential_ones(scenes_dir):
    # One scene object shared by every thread, as a user's script shares it.
    scene = posturelab.load_scene(scenes_dir / "paper.json")
    expected = {c: posturelab.simulate(scene, c).trace for c in CONTROLLERS}
    expected_sweep = posturelab.sweep(scene, VARY, controller="pd", jobs=1)
    results = {}
    failures = []

    def simulate(controller):
        try:
            results[controller] = posturelab.simulate(scene, controller).trace
        except Exception as error:  # noqa: BLE001 — reported by the assertion below
            failures.append(error)

    def sweep():
        try:
            results["sweep"] = posturelab.sweep(scene, VARY, controller="pd", jobs=2)
        except Exception as error:  # noqa: BLE001
            failures.append(error)

    threads = [threading.Thread(target=simulate, args=(c,)) for c in CONTROLLERS]
    threads.append(threading.Thread(target=sweep))
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert failures == []
    for c in CONTROLLERS:
        assert np.array_equal(results[c], expected[c]), c
    for column in ("run", "max_posture_error", "max_abs_torque"):
        assert np.array_equal(results["sweep"][column], expected_sweep[column]), column
