"""A scripted pick-transfer-place of each part in each stable pose succeeds and is sensed so."""

from __future__ import annotations

import numpy as np
import pytest

from iras.cell import scripted
from iras.cell.scoring import stable_class
from iras.cell.truth import true_pose
from iras.execution import scripted as script
from iras.execution.monitor import Monitor
from iras.execution.steps import MoveHome, Putdown
from iras.kb import get_kb

from .conftest import place

pytestmark = pytest.mark.slow

CASES = [(part, cls, face) for part in ("block", "peg")
         for cls, face in sorted(get_kb().part(part).stable_poses.items())]


@pytest.mark.parametrize("part,cls,face", CASES, ids=[c[1] for c in CASES])
def test_pick_transfer_place(cell, part, cls, face):
    cell.reset()
    other = "peg" if part == "block" else "block"
    cell.place(other, scripted.flat_pose(cell, other, "f6" if other == "block" else "side",
                                         1.05, -0.45))
    start = place(cell, part, face, 0.72, -0.22, 0.5)
    assert stable_class(cell.kb, part, start) == cls
    reg = cell.kb.table.regions
    gx, gy = np.mean(reg["putdown_x"]), np.mean(reg["putdown_y"])
    goal = scripted.flat_pose(cell, part, face, gx, gy, 0.0)
    mon = Monitor(cell)
    pick = script.pickup(cell, part, start)
    outs = mon.run_all([pick, Putdown(part, goal), MoveHome()])
    assert all(o.ok for o in outs), [o.failure for o in outs]
    assert abs(outs[0].observations["width_lifted"] - pick.width) < 0.002
    final = true_pose(cell, part)
    assert np.linalg.norm(final[:3, 3] - goal[:3, 3]) < 0.003
    assert stable_class(cell.kb, part, final) == cls
    assert mon.held is None
