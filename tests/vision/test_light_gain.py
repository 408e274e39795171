"""The lighting's gain under sensor errors is measured where the background is the plain table
(the overhead view) and applied to the gripper views: a gripper view filled by the lighter
marked putdown region read as brighter light, the image was darkened and the peg's top face
fell below its threshold (realistic seeds 27 and 29: a jammed peg put down there was never
found again, the runs failed)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from iras.cell import Cell, noise
from iras.cell.scoring import true_pose
from iras.kb import sensing
from iras.kb.loader import get_kb
from iras.vision import calibration
from iras.vision.calibrate import level_calibration
from iras.vision.locator import VisionLocator
from iras.vision.rig import CellEyes, serve


@pytest.fixture(scope="module")
def kb():
    return get_kb()


def _cal(grey: float | None) -> calibration.TwoPlane:
    cal = calibration.load(get_kb())["gripper"]
    from dataclasses import replace
    return replace(cal, grey=grey)


GAINS = [    # background grey of the view, its calibration's, gain given, expected table grey
    (44, 44.0, None, 44),          # as calibrated
    (48, 40.0, None, 40),          # brighter light: brought back by its own background
    (60, 44.0, 1.0, 60),           # a lighter surface fills the view: the given gain keeps it
    (60, 44.0, 1.2, 50),           # the given gain alone decides
    (60, None, 1.2, 60),           # no grey recorded (the ideal cameras): as given
]


@pytest.mark.parametrize("value, grey, gain, expected", GAINS)
def test_normalised_by_the_given_gain(value, grey, gain, expected):
    img = np.full((40, 60, 3), value, np.uint8)
    out = _cal(grey).normalised(img, gain)
    assert int(np.median(out)) == expected


def test_gain_of_a_black_view_is_none():
    assert _cal(44.0).gain(np.zeros((40, 60, 3), np.uint8)) is None
    assert _cal(None).gain(np.full((40, 60, 3), 50, np.uint8)) is None


@pytest.mark.parametrize("seed", [27, 29])
def test_a_part_in_the_putdown_region_is_located(kb, seed):
    lv = sensing.level("realistic")
    reg = kb.table.regions
    x = 0.5 * (reg["putdown_x"][0] + reg["putdown_x"][1])
    y = 0.5 * (reg["putdown_y"][0] + reg["putdown_y"][1])
    loc = VisionLocator(kb, level_calibration(kb, lv), sensors=lv)
    with Cell(kb, parts=["block", "peg"]) as cell:
        noise.install(cell, lv, seed)
        cell.throw(seed)
        away = np.eye(4)
        away[:3, 3] = (x + 0.25, y + 0.1, kb.table.height + 0.04)
        cell.place("block", away)
        for yaw in (0.0, 50.0, 130.0):
            c, s = math.cos(math.radians(yaw)), math.sin(math.radians(yaw))
            T = np.eye(4)          # the peg on its side: its axis level, turned by yaw
            T[:3, :3] = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]) @ np.array(
                [[1, 0, 0], [0, 0, -1], [0, 1, 0]])
            T[:3, 3] = (x, y, kb.table.height + kb.part("peg").radius)
            cell.place("peg", T)
            eyes = CellEyes(cell)
            eyes.go_home()
            got = serve(loc.start("peg"), eyes)
            truth = true_pose(cell, "peg")
            assert got.stable_class == "peg_side", (yaw, got.reason)
            err = np.linalg.norm(got.world_from_object[:2, 3] - truth[:2, 3])
            assert err < got.position_bound, (yaw, err, got.position_bound)
