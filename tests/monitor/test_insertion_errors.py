"""Insertion tolerates hole-position errors of a few tenths of a mm (bench/insertion.py).

A fresh Cell per case, as in the bench: a reused Cell carries state from earlier cases and the
contact outcomes depend on it. What is asserted holds over every row of the table: the monitor
drives the peg to the mate depth and the released peg scores. The outcome of one trajectory
without the seating and the eased release is not asserted: it is chaotic (it changed with the
pinned library versions), so no test rests on it.
"""

from __future__ import annotations

import pytest

from iras.cell import Cell
from iras.cell.scoring import inserted
from iras.execution import faults, monitor

from .conftest import clamped_block_and_held_peg

pytestmark = pytest.mark.slow


@pytest.fixture()
def fresh():
    c = Cell()
    yield c
    c.close()


@pytest.mark.parametrize("error, direction", [
    (0.0, (1.0, 0.0, 0.0)),
    (0.0003, (0.0, -1.0, 0.0)),
    (0.0004, (1.0, 0.0, 0.0)),
    (0.0005, (-1.0, 0.0, 0.0)),
], ids=["aligned", "0.3-y", "0.4+x", "0.5-x"])
def test_offset_hole_is_inserted_and_scores(fresh, error, direction):
    mon, step = clamped_block_and_held_peg(fresh)
    out = mon.run(faults.offset_target(step, error, direction))
    assert out.ok, out.failure
    obs = out.observations
    assert obs["depth_goal"] - obs["depth_reached"] <= monitor.DEPTH_TOL
    ok, _off, _depth_err, why = inserted(fresh)
    assert ok, why
