"""Shared set-ups for the monitor tests: one Cell per module, reset for every scenario."""

from __future__ import annotations

import numpy as np
import pytest

from iras.cell import Cell, motion, scripted
from iras.cell.fixturing import fixtured_poses
from iras.cell.scoring import stable_class
from iras.cell.truth import true_pose
from iras.execution import scripted as script
from iras.execution.monitor import Monitor
from iras.execution.steps import Assemble
from iras.geometry.transforms import from_xyz_rpy_deg
from iras.vision.located import Located, Locating, answered


class TruthLocator:
    """A locator that reports the simulator's true pose (tests only: it stands in for vision)."""

    def __init__(self, cell):
        self.cell = cell

    def start(self, part: str) -> Locating:
        """Return a locate request answered at once with the true pose."""
        T = true_pose(self.cell, part)
        return answered(Located(T, stable_class(self.cell.kb, part, T), False, part))

    def measure(self, part: str, expected, support_z, stable_class_) -> Locating:
        """Return the true pose too (the expectation is not needed)."""
        return self.start(part)


@pytest.fixture(scope="module")
def cell():
    c = Cell()
    yield c
    c.close()


def place(cell, part: str, face: str, x: float, y: float, yaw: float = 0.0) -> np.ndarray:
    """Rest a part on a face at (x, y); return its settled true pose."""
    cell.place(part, scripted.flat_pose(cell, part, face, x, y, yaw))
    cell.step(30)
    return true_pose(cell, part)


def clamped_block_and_held_peg(cell) -> tuple[Monitor, Assemble]:
    """Reset; clamp the block at FTm; pick the upright peg; return (monitor, Assemble step)."""
    cell.reset()
    fp = fixtured_poses(cell.kb, "block")
    cell.place("peg", scripted.flat_pose(cell, "peg", "bottom", 0.55, 0.45))
    cell.place("block", fp.world_from_object_placed)
    cell.step(20)
    motion.fixture_jaws(cell, fp.fixture, True)
    peg = place(cell, "peg", "bottom", 0.80, -0.10)
    mon = Monitor(cell, TruthLocator(cell))
    out = mon.run(script.pickup(cell, "peg", peg, height=0.018))
    assert out.ok, out.failure
    m = next(m for m in cell.kb.mates.values() if (m["holder"], m["inserted"]) == ("block", "peg"))
    block = true_pose(cell, "block")
    mated = block @ from_xyz_rpy_deg(m["block_from_peg"])
    mate_vec = block[:3, :3] @ np.array(m["mate_vector"], dtype=float)
    return mon, Assemble("peg", "block", mated, mate_vec, float(m["approach_distance"]))


def held_peg_off_the_hole(cell, offset: float, direction, search: bool = True,
                          straight_first: bool = False):
    """clamped_block_and_held_peg with the Assemble's target `offset` m off along `direction`;
    with `search`, its insert is the fine-motion search (the remedy's rewrite). (monitor, step)"""
    from iras.execution import faults, remedies

    mon, step = clamped_block_and_held_peg(cell)
    step = faults.offset_target(step, offset, direction)
    return mon, remedies.with_search(step, straight_first) if search else step
