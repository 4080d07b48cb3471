# SPDX-License-Identifier: GPL-3.0-or-later
"""plan() from Python: the scene posturelab-cli plan --out writes, seeded and reproducible."""
import pytest

import posturelab


def test_plan_to_a_posture_equals_the_cli(tmp_path, scenes_dir, cli):
    scene = posturelab.load_scene(scenes_dir / "paper.json")
    goal = (0.9, -0.4, 0.9)
    planned = posturelab.plan(scene, goal_posture=goal, seed=3, time_limit=20.0)
    waypoints = planned.to_dict()["path"]["waypoints"]
    assert waypoints[0] == scene.to_dict()["path"]["waypoints"][0]
    assert waypoints[-1] == pytest.approx(list(goal), abs=1e-12)
    out = tmp_path / "planned.json"
    done = cli("plan", scenes_dir / "paper.json", "--goal-posture", *goal, "--seed", 3, "--time-limit", 20, "--out", out)
    assert done.returncode == 0, done.stderr
    assert posturelab.load_scene(out) == planned
    # The planned path is collision-free when run.
    assert posturelab.simulate(planned, "feedforward").status == "ok"


def test_plan_needs_exactly_one_goal(scenes_dir):
    scene = posturelab.load_scene(scenes_dir / "paper.json")
    with pytest.raises(ValueError, match="exactly one"):
        posturelab.plan(scene)
    with pytest.raises(ValueError, match="exactly one"):
        posturelab.plan(scene, goal_tip=(0.3, 0.3), goal_posture=(0, 0, 0))


def test_unreachable_tip_is_a_value_error(scenes_dir):
    scene = posturelab.load_scene(scenes_dir / "paper.json")
    with pytest.raises(ValueError, match="plan"):
        posturelab.plan(scene, goal_tip=(5.0, 0.0), time_limit=1.0)
