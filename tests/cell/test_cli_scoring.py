"""`iras cell throw` output; stable pose classes; scoring of an assembled cell."""

from __future__ import annotations

import json

import numpy as np
import pytest

from iras.cell import Cell, cli, motion, scripted
from iras.cell.fixturing import fixtured_poses
from iras.cell.scoring import score, stable_class
from iras.geometry.transforms import from_xyz_rpy_deg, rot
from iras.kb import get_kb

KB = get_kb()


def test_cli_throw_json_is_deterministic_and_complete(capsys, tmp_path):
    png = tmp_path / "scene.png"
    assert cli.main(["throw", "--seed", "7", "--json", "--png", str(png)]) == 0
    first = json.loads(capsys.readouterr().out)
    assert cli.main(["throw", "--seed", "7", "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == first
    from iras.cell.scene import scene_parts

    # the parts scenes/cell.toml names (the kb holds more: the two_pegs assembly's)
    assert sorted(r["part"] for r in first) == scene_parts(KB)
    for r in first:
        assert len(r["position"]) == 3 and len(r["quaternion"]) == 4
        assert abs(np.linalg.norm(r["quaternion"]) - 1) < 1e-9
        assert r["stable_class"] in KB.part(r["part"]).stable_poses
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_cli_text_and_usage_errors(capsys):
    assert cli.main(["throw", "--seed", "2"]) == 0
    out = capsys.readouterr().out
    assert "block" in out and "peg" in out and "settled after" in out
    assert cli.main(["throw"]) == 2
    assert "--seed" in capsys.readouterr().err


CLASSES = [("block", face, cls) for cls, face in KB.part("block").stable_poses.items()] + [
    ("peg", "side", "peg_side"), ("peg", "bottom", "peg_up"), ("peg", "top", "peg_down")]


@pytest.mark.parametrize("part,face,cls", CLASSES)
def test_stable_class_of_a_resting_pose(part, face, cls):
    with Cell(robot=False) as c:
        for yaw in (0.0, 1.3, -2.9):
            T = scripted.flat_pose(c, part, face, 0.7, -0.2, yaw)
            assert stable_class(KB, part, T) == cls
            assert stable_class(KB, part, T @ rot("z", 0.0)) == cls


@pytest.mark.slow
def test_score_of_an_assembled_and_a_misassembled_cell():
    with Cell() as c:
        fp = fixtured_poses(KB, "block")
        c.place("block", fp.world_from_object_placed)
        c.step(20)
        motion.fixture_jaws(c, fp.fixture, True)
        m = KB.mates["peg_in_hole"]
        from iras.cell.truth import true_pose
        mated = true_pose(c, "block") @ from_xyz_rpy_deg(m["block_from_peg"])
        c.place("peg", mated)
        c.step(60)
        s = score(c)
        assert s.clamped, s.reasons
        assert s.inserted and s.success, s.reasons
        off = mated.copy()
        off[:3, 3] += [0.0, 0.0, 0.04]
        c.place("peg", off)
        c.step(2)
        s = score(c)
        assert not s.inserted and not s.success
        motion.fixture_jaws(c, fp.fixture, False)
        c.step(30)
        assert not score(c).clamped


@pytest.mark.slow
@pytest.mark.parametrize("along, ok", [
    (0.0, True), (0.010, True), (-0.015, True),
    # error rows: the clamped faces stick out past the jaws' ends
    (None, False),
])
def test_a_block_clamped_off_ftm_along_the_jaws(along, ok):
    from iras.cell.scoring import along_jaw_tolerance, fixture_offset_along_jaws, fixtured

    fp = fixtured_poses(KB, "block")
    free = along_jaw_tolerance(KB, "block", fp.world_from_object_fixtured, fp.world_from_fixture)
    assert 0.005 < free < 0.05
    shift = free + 0.006 if along is None else along
    with Cell() as c:
        P = np.array(fp.world_from_object_placed)
        P[:3, 3] += fp.world_from_fixture[:3, 1] * shift + [0.0, 0.0, 0.001]
        c.place("block", P)
        c.step(20)
        motion.fixture_jaws(c, fp.fixture, True)
        good, why = fixtured(c)
        assert abs(fixture_offset_along_jaws(c) - shift) < 0.002
        assert good == ok, why
        if not ok:
            assert "along the jaws" in why
