# SPDX-License-Identifier: GPL-3.0-or-later
"""Scenes and results cross processes: pickle round trips give equal objects, and a pickled run
is what it was (status, message, summary, the trace's every value)."""
import pickle

import numpy as np
import pytest

import posturelab


@pytest.mark.parametrize("protocol", [2, pickle.HIGHEST_PROTOCOL])
def test_every_scene_survives_pickle(scenes_dir, protocol):
    for path in sorted(scenes_dir.glob("*.json")):
        scene = posturelab.load_scene(path)
        again = pickle.loads(pickle.dumps(scene, protocol))
        assert again == scene, path.name
        assert again.to_json() == scene.to_json(), path.name


def test_unknown_keys_go_along_with_a_pickled_scene(scenes_dir):
    d = posturelab.load_scene(scenes_dir / "paper.json").to_dict()
    d["x-notebook"] = {"cell": 3}
    scene = posturelab.scene_from_dict(d)
    assert pickle.loads(pickle.dumps(scene)).to_dict()["x-notebook"] == {"cell": 3}


def test_a_pickled_run_is_the_run(scenes_dir):
    scene = posturelab.load_scene(scenes_dir / "paper.json")
    for controller in ["feedforward", "pd"]:  # ok, and a collision with its message
        run = posturelab.simulate(scene, controller)
        again = pickle.loads(pickle.dumps(run))
        assert (again.status, again.controller, again.plant, again.steps, again.message) == \
               (run.status, run.controller, run.plant, run.steps, run.message)
        assert again.summary == run.summary
        assert again.columns == run.columns
        assert again.trace.shape == run.trace.shape
        assert np.array_equal(again.trace, run.trace)
        assert not again.trace.flags.writeable
        assert pickle.loads(pickle.dumps(again)).summary == run.summary
    assert pickle.loads(pickle.dumps(posturelab.simulate(scene, "pd"))).status == "collision"


def test_a_box2d_run_survives_pickle(scenes_dir):
    scene = posturelab.load_scene(scenes_dir / "paper.json")
    run = posturelab.simulate(scene, "feedforward", plant="box2d")
    again = pickle.loads(pickle.dumps(run))
    assert again.plant == "box2d" and np.array_equal(again.trace, run.trace)


def test_a_broken_pickle_is_a_value_error(scenes_dir):
    scene = posturelab.load_scene(scenes_dir / "paper.json")
    run = posturelab.simulate(scene, "feedforward")
    state = run.__getstate__()
    with pytest.raises(ValueError, match="Run pickle: not a posturelab.Run of this format"):
        _unpickle(posturelab.Run, state[:5])
    with pytest.raises(ValueError, match="Run pickle: the trace's bytes do not fill its rows"):
        _unpickle(posturelab.Run, state[:10] + (state[10][:-8],))
    with pytest.raises(ValueError, match="Run pickle: unknown status 7"):
        _unpickle(posturelab.Run, state[:3] + (7,) + state[4:])
    text = scene.__getstate__()[0]
    assert '"links": 10' in text
    with pytest.raises(ValueError, match="/arm/links"):
        _unpickle(posturelab.Scene, (text.replace('"links": 10', '"links": 0'),))


def _unpickle(cls, state):
    """What unpickling does with a state (here a damaged or foreign one): a new object, then
    __setstate__."""
    obj = cls.__new__(cls)
    obj.__setstate__(state)
    return obj
