"""A demo that needs a planned motion: a kb post stands where the straight joint motion out of
the reserved region would sweep the arm through it; the run plans around it and succeeds, and the
cell's contact log (the simulator's truth, read here by the test) shows no arm-obstacle contact."""

import json
import shutil

import numpy as np
import pytest

from iras.kb import load_kb

# 0.45 m tall, between the arm's home and the reserved putdown region: seed 7's straight joint
# motions into and out of the region sweep the palm, a finger and the held peg through it (found
# by sweeping posts against seed 7's straight motions, ends clear by 50 mm)
POST = """
[[obstacles]]
name = "corridor_post"
shape = "post"
position = [0.48, -0.06]
radius = 0.035
height = 0.45
"""


def _kb(tmp_path):
    kb = tmp_path / "kb"
    shutil.copytree(load_kb().root, kb)
    (kb / "cell.toml").write_text((kb / "cell.toml").read_text() + POST)
    return kb


@pytest.mark.slow
@pytest.mark.parametrize("planner", ["rrtconnect", "ompl_rrtconnect"])
def test_post_in_the_corridor_needs_and_gets_a_planned_motion(tmp_path, planner):
    from iras.execution.demo import run_demo

    out = tmp_path / "run"
    report = run_demo(7, out, quiet=True, pictures=False, kb=_kb(tmp_path), planner=planner)
    assert report["success"], report["failure"]
    motion = report["motion"]
    assert motion["planner"] == planner
    planned = [m for m in motion["motions"] if m["kind"] == "planned"]
    assert planned and motion["refused"] == 0
    assert any("corridor_post" in m["reason"] for m in planned)   # the straight path hit it
    assert report["obstacles"]["placed"] == ["corridor_post"]
    assert report["obstacles"]["contacts"] == []
    assert json.loads((out / "report.json").read_text())["motion"]["planned"] == len(planned)


@pytest.mark.slow
def test_straight_motions_would_hit_the_post(tmp_path, monkeypatch):
    """The counterfactual: every motion straight, the arm touches the post (it is needed)."""
    from iras.execution.demo import run_demo
    from iras.motion import arm
    from iras.motion import plan as P

    def straight(scene, q0, q1, *a, **k):
        path = np.vstack([q0, q1])
        return P.MotionPlan(True, path, "straight", length=P.path_length(path))

    monkeypatch.setattr(arm.P, "plan_motion", straight)
    report = run_demo(7, None, quiet=True, pictures=False, kb=_kb(tmp_path))
    touched = {c["body"] for c in report["obstacles"]["contacts"]}
    assert touched and {c["obstacle"] for c in report["obstacles"]["contacts"]} == {"corridor_post"}
