"""The monitor with the real vision locator: locate a thrown part, pick it at the SENSED pose
and put it down (no ground truth on the path; truth only checks the result)."""

from __future__ import annotations

import numpy as np
import pytest

from iras.cell.truth import true_pose
from iras.execution import scripted as script
from iras.execution.monitor import Monitor
from iras.execution.steps import Locate, MoveHome, Putdown

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def locator(cell):
    try:
        from iras.vision.locator import VisionLocator
        return VisionLocator(cell.kb)
    except Exception as exc:  # noqa: BLE001 -- the vision module or its trained data is absent
        pytest.skip(f"vision locator unavailable: {exc}")


@pytest.mark.parametrize("seed,part", [(3, "block"), (4, "peg")])
def test_locate_pick_place_from_sensed_pose(cell, locator, seed, part):
    cell.hooks.clear()
    cell.throw(seed)
    mon = Monitor(cell, locator)
    loc = mon.run(Locate(part))
    assert loc.ok, loc.failure
    sensed = loc.observations["located"].pose
    assert np.linalg.norm(sensed[:3, 3] - true_pose(cell, part)[:3, 3]) < 0.003
    # the same resting orientation in the putdown region (the grasp then stays top-down)
    reg = cell.kb.table.regions
    goal = np.array(sensed)
    goal[:2, 3] = np.mean(reg["putdown_x"]), np.mean(reg["putdown_y"])
    outs = mon.run_all([script.pickup(cell, part, sensed), Putdown(part, goal), MoveHome()])
    assert all(o.ok for o in outs), [o.failure for o in outs]
    assert np.linalg.norm(true_pose(cell, part)[:3, 3] - goal[:3, 3]) < 0.004
