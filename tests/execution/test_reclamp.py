"""The rules' re-clamping action in the cell: a block clamped turned (closed on turned 10 deg,
the jaws hold it at 9.7) is squared by the action's execution, open_jaws then close_jaws, run
as the execution planner runs it (iras.execution.reclamping, found by its effect)."""

from __future__ import annotations

import numpy as np
import pytest

from iras.geometry.transforms import rot


@pytest.fixture()
def cell(fresh_cell):
    return fresh_cell


@pytest.mark.slow
def test_the_reclamping_action_squares_a_turned_block(cell):
    from iras.cell import motion
    from iras.cell.fixturing import fixtured_poses
    from iras.cell.scoring import fixtured
    from iras.execution.monitor import Monitor
    from iras.execution.planner import ExecutionPlanner
    from iras.execution.reclamping import reclamp
    from iras.planning.api import plan_assembly

    fp = fixtured_poses(cell.kb, "block")
    T = np.array(fp.world_from_object_placed, dtype=float)
    T[:3, :3] = rot("z", np.radians(10.0))[:3, :3] @ T[:3, :3]
    cell.reset()
    cell.place("block", T)
    cell.step(40)
    motion.fixture_jaws(cell, fp.fixture, True)
    cell.step(60)
    ok, why = fixtured(cell, "block")
    assert not ok and "deg from the fixtured pose" in why, why     # clamped, but turned
    ep = ExecutionPlanner(plan_assembly("peg_in_hole"), Monitor(cell))
    assert reclamp(ep, "block", fp.fixture, "turned 9.7 deg")
    ok, why = fixtured(cell, "block")
    assert ok, why
    assert ep.result.reclamps[0]["ok"]
