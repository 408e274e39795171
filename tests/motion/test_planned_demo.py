"""A demo that needs a planned motion: a kb post stands where the straight joint motion out of
the reserved region would sweep the arm through it; the run plans around it and succeeds, and the
cell's contact log (the simulator's truth, read here by the test) shows no arm-obstacle contact."""

import json
import shutil

import pytest

from iras.kb import load_kb

# 0.35 m tall, between the arm's home and the reserved putdown region: seed 7's regrasp leaves
# the region straight through it (found by sweeping posts against seed 7's straight motions)
POST = """
[[obstacles]]
name = "corridor_post"
shape = "post"
position = [0.50, -0.02]
radius = 0.025
height = 0.35
"""


@pytest.mark.slow
def test_post_in_the_corridor_needs_and_gets_a_planned_motion(tmp_path):
    from iras.execution.demo import run_demo

    kb = tmp_path / "kb"
    shutil.copytree(load_kb().root, kb)
    (kb / "cell.toml").write_text((kb / "cell.toml").read_text() + POST)
    out = tmp_path / "run"
    report = run_demo(7, out, quiet=True, pictures=False, kb=kb)
    assert report["success"], report["failure"]
    motion = report["motion"]
    planned = [m for m in motion["motions"] if m["kind"] == "planned"]
    assert planned and motion["refused"] == 0
    assert any("corridor_post" in m["reason"] for m in planned)   # the straight path hit it
    assert report["obstacles"]["placed"] == ["corridor_post"]
    assert report["obstacles"]["contacts"] == []
    assert json.loads((out / "report.json").read_text())["motion"]["planned"] == len(planned)
