# SPDX-License-Identifier: GPL-3.0-or-later
"""Scenes from Python: the file reader's validation and messages, round trips, atomic saves."""
import copy
import gc
import json
import re

import numpy as np
import pytest

import posturelab
from conftest import ROOT


def test_version_is_the_projects(cli):
    """The version of project() in CMakeLists.txt, as posturelab-cli --version prints it."""
    text = (ROOT / "CMakeLists.txt").read_text()
    project = re.search(r"^project\(PostureLab VERSION ([0-9]+\.[0-9]+\.[0-9]+)", text, re.MULTILINE)
    assert project is not None
    assert posturelab.__version__ == project.group(1)
    done = cli("--version")
    assert done.returncode == 0
    assert done.stdout.split() == ["posturelab-cli", posturelab.__version__]


def test_load_scene_reads_the_paper_scene(scenes_dir):
    scene = posturelab.load_scene(scenes_dir / "paper.json")
    assert scene.links == 10
    assert scene.name == "Paper scenario"
    d = scene.to_dict()
    assert d["arm"]["link_length"] == 0.08
    assert d["controller"]["kp"] == 4.0
    assert len(d["obstacles"]) == 3


def test_dict_round_trip_gives_an_equal_scene(scenes_dir):
    for path in sorted(scenes_dir.glob("*.json")):
        scene = posturelab.load_scene(path)
        again = posturelab.scene_from_dict(scene.to_dict())
        assert again == scene, path.name
        assert again.to_dict() == scene.to_dict()


def test_unknown_keys_survive_dict_and_file_round_trips(tmp_path, scenes_dir):
    d = posturelab.load_scene(scenes_dir / "paper.json").to_dict()
    d["x-editor"] = {"zoom": 2}
    d["obstacles"][1]["x-colour"] = "blue"
    scene = posturelab.scene_from_dict(d)
    assert scene.to_dict()["x-editor"] == {"zoom": 2}
    assert scene.to_dict()["obstacles"][1]["x-colour"] == "blue"
    path = tmp_path / "kept.plab.json"
    scene.save(path)
    again = posturelab.load_scene(path)
    assert again == scene
    assert again.to_dict()["obstacles"][1]["x-colour"] == "blue"
    # The same scene without the keys is a different file.
    del d["x-editor"]
    assert posturelab.scene_from_dict(d) != scene


def test_scene_from_dict_accepts_numpy_values(scenes_dir):
    d = posturelab.load_scene(scenes_dir / "paper.json").to_dict()
    d["path"]["waypoints"] = np.array(d["path"]["waypoints"])
    d["controller"]["kp"] = np.float64(5.0)
    scene = posturelab.scene_from_dict(d)
    assert scene.to_dict()["controller"]["kp"] == 5.0


def test_bad_values_are_refused_with_the_json_pointer_as_the_cli_does(tmp_path, scenes_dir, cli):
    d = posturelab.load_scene(scenes_dir / "paper.json").to_dict()
    bad = copy.deepcopy(d)
    bad["obstacles"][0]["radius"] = -0.1
    with pytest.raises(ValueError) as refused:
        posturelab.scene_from_dict(bad)
    assert str(refused.value).startswith("/obstacles/0/radius: ")
    # The same message as posturelab-cli validate (which prefixes the path).
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(bad))
    done = cli("validate", path)
    assert done.returncode == 2
    assert str(refused.value) in done.stderr
    with pytest.raises(ValueError) as from_file:
        posturelab.load_scene(path)
    assert str(from_file.value) == f"{path}: {refused.value}"


def test_missing_and_mistyped_keys_name_their_pointer(scenes_dir):
    d = posturelab.load_scene(scenes_dir / "paper.json").to_dict()
    no_waypoints = copy.deepcopy(d)
    del no_waypoints["path"]["waypoints"]
    with pytest.raises(ValueError, match=r"^/path(/waypoints)?: "):
        posturelab.scene_from_dict(no_waypoints)
    text_links = copy.deepcopy(d)
    text_links["arm"]["links"] = "ten"
    with pytest.raises(ValueError, match=r"^/arm/links: "):
        posturelab.scene_from_dict(text_links)
    with pytest.raises(ValueError):
        posturelab.scene_from_dict({"format": "posturelab-scene", "version": 1, "arm": {}, "path": {"waypoints": [[0, 0, float("nan")]]}})


def test_missing_file_is_a_value_error(tmp_path):
    with pytest.raises(ValueError, match="nope.json"):
        posturelab.load_scene(tmp_path / "nope.json")


def test_save_writes_a_file_that_loads_back_equal(tmp_path, scenes_dir):
    scene = posturelab.load_scene(scenes_dir / "snake-30.json")
    path = tmp_path / "copy.plab.json"
    scene.save(path)
    assert posturelab.load_scene(path) == scene
    assert json.loads(path.read_text()) == scene.to_dict()
    assert [p.name for p in tmp_path.iterdir()] == ["copy.plab.json"]  # no temporary left


def test_save_into_a_missing_folder_fails_and_writes_nothing(tmp_path, scenes_dir):
    scene = posturelab.load_scene(scenes_dir / "paper.json")
    with pytest.raises(ValueError):
        scene.save(tmp_path / "missing" / "x.json")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("make_copy", [copy.copy, copy.deepcopy])
def test_copy_gives_an_independent_equal_scene(scenes_dir, make_copy):
    scene = posturelab.load_scene(scenes_dir / "paper.json")
    expected = scene.to_json()
    duplicate = make_copy(scene)
    assert duplicate == scene
    assert duplicate is not scene
    assert "Paper scenario" in repr(scene)
    # Scenes are immutable from Python: independence is the copy outliving its original with
    # its own content (a copy sharing the original's C++ object would read freed memory here,
    # which the ASan run of these tests reports), and an equal scene of other content unequal.
    del scene
    gc.collect()
    posturelab.scene_from_dict(json.loads(expected))  # reuses what the original freed
    assert duplicate.to_json() == expected
    other = json.loads(expected)
    other["arm"]["link_length"] = 0.09
    assert make_copy(posturelab.scene_from_dict(other)) != duplicate


def test_retime_gives_the_time_optimal_scene_and_saturation_fields():
    """retime() writes the time-optimal timing; a run of it reports duration and the saturation fields."""
    paper = json.loads((ROOT / "scenes" / "paper.json").read_text())
    with pytest.raises(ValueError, match="torque"):
        posturelab.retime(posturelab.scene_from_dict(paper))
    paper["arm"]["torque_limit"] = 0.3
    scene = posturelab.retime(posturelab.scene_from_dict(paper), torque_fraction=0.8)
    timing = scene.to_dict()["timing"]
    assert timing["profile"] == "time-optimal"
    assert timing["torque_fraction"] == 0.8
    assert 0 < timing["duration"] < 8
    run = posturelab.simulate(scene, "feedforward")
    assert run.summary["duration"] == timing["duration"]
    assert run.summary["saturated_steps"] == 0
    assert 0.8 <= run.summary["max_torque_ratio"] < 0.9
    assert run.columns[-1] == "saturated"
