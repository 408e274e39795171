"""Arm motions: collision-checked, refused with the colliding links; straight lines; no teleport
while holding."""

from __future__ import annotations

import numpy as np
import pytest

from iras.cell import Cell, motion, scripted
from iras.cell.truth import true_pose
from iras.execution import scripted as script


@pytest.fixture(scope="module")
def cell():
    c = Cell()
    yield c
    c.close()


def test_motion_into_the_table_is_refused_with_the_links(cell):
    cell.reset()
    T = cell.kin.fk(motion.arm_q(cell))
    T[:3, 3] = [0.8, 0.2, cell.kb.table.height + 0.005]
    q0 = motion.arm_q(cell)
    res = motion.move_to(cell, T)
    assert not res.ok and res.kind == "collision"
    assert any(c.b == "table" and c.a.startswith("finger") for c in res.collisions)
    assert "table" in res.reason
    assert np.allclose(motion.arm_q(cell), q0, atol=1e-6)   # nothing moved


def test_unreachable_pose_is_a_record_with_a_reason(cell):
    T = np.eye(4)
    T[:3, 3] = [3.0, 0.0, 1.0]
    res = motion.move_to(cell, T)
    assert not res.ok and res.kind == "unreachable" and res.reason


def test_straight_line_keeps_the_tool_on_the_segment(cell):
    cell.reset()
    q = motion.arm_q(cell)
    T0 = cell.kin.fk(q)
    T1 = T0.copy()
    T1[:3, 3] += [0.15, 0.1, -0.2]
    path, why = motion.line_path(cell, T1)
    assert path is not None, why
    P = cell.kin.fk(path)[:, :3, 3]
    d = T1[:3, 3] - T0[:3, 3]
    s = (P - T0[:3, 3]) @ d / (d @ d)
    off = np.linalg.norm(P - T0[:3, 3] - s[:, None] * d, axis=1)
    assert off.max() < 1e-6 and np.all(np.diff(s) > 0)
    assert np.abs(np.diff(path, axis=0)).max() < motion.BRANCH_JUMP
    res = motion.move_line(cell, T1)
    assert res.ok, res.reason
    assert np.linalg.norm(cell.kin.fk(motion.arm_q(cell))[:3, 3] - T1[:3, 3]) < 5e-4


def test_teleport_is_refused_while_holding(cell):
    cell.reset()
    cell.place("block", scripted.flat_pose(cell, "block", "f6", 0.75, -0.32, 0.0))
    cell.step(30)
    pk = script.pickup(cell, "block", true_pose(cell, "block"))
    grasp = pk.world_from_object @ pk.object_from_tool
    above = grasp.copy()
    above[2, 3] += 0.08
    motion.gripper(cell, 0.07)
    assert motion.move_to(cell, above).ok
    assert motion.move_line(cell, grasp).ok
    w = motion.gripper(cell, 0.0)
    assert abs(w - 0.06) < 0.002
    assert motion.held_part(cell) == "block"
    with pytest.raises(RuntimeError, match="holds a part"):
        motion.teleport(cell, motion.home_q(cell))


@pytest.mark.parametrize("believed, collides_as", [
    (None, None),            # nothing believed held: the grasped block is parked, not checked
    ("block", "block"),      # the planned grasp: the block rides on the tool into the table
    ("peg", "peg"),          # a belief that differs from the fingers' contacts: it is followed
])
def test_the_motion_check_carries_the_believed_held_part(cell, believed, collides_as):
    from iras.cell.collide import Held, check_path

    cell.reset()
    cell.place("block", scripted.flat_pose(cell, "block", "f6", 0.75, -0.32, 0.0))
    cell.step(30)
    pk = script.pickup(cell, "block", true_pose(cell, "block"))
    grasp = pk.world_from_object @ pk.object_from_tool
    above = grasp.copy()
    above[2, 3] += 0.08
    motion.gripper(cell, 0.07)
    assert motion.move_to(cell, above).ok
    assert motion.move_line(cell, grasp).ok
    motion.gripper(cell, 0.0)
    assert motion._touching_part(cell) == "block"     # the simulator: the block is in the hand
    sunk = grasp.copy()
    sunk[2, 3] -= 0.006                                # 6 mm lower: the block into the table
    path, why = motion.line_path(cell, sunk)
    assert path is not None, why
    held = None if believed is None else Held(believed, pk.object_from_tool, 0.06)
    hits = check_path(cell, np.vstack([motion.arm_q(cell), path]), held=held)
    assert {h.a for h in hits} == (set() if collides_as is None else {collides_as}), hits
    assert all(h.b == "table" for h in hits)
    motion.gripper(cell, 0.07)
