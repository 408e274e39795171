"""Insertion tolerates hole-position errors of a few tenths of a mm (bench/insertion.py).

A fresh Cell per case, as in the bench: a reused Cell carries state from earlier cases and the
contact outcomes depend on it. Without seating the peg to the mate and the eased release the
aligned case and (0.4, +x) end inserted by the monitor but with the released peg kicked
0.8-1.2 mm off the hole axis.
"""

from __future__ import annotations

import pytest

from iras.cell import Cell, motion
from iras.cell.scoring import inserted
from iras.execution import faults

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
    ok, _off, _depth_err, why = inserted(fresh)
    assert ok, why


def test_without_seating_and_the_eased_release_the_peg_is_kicked(fresh, monkeypatch):
    """The control for the rows above: the aligned peg, left as soon as it is within
    DEPTH_TOL of the mate and let go at once, ends > 0.5 mm off the axis."""
    from iras.execution import monitor

    monkeypatch.setattr(monitor, "SEAT_TOL", monitor.DEPTH_TOL)
    monkeypatch.setattr(motion, "RELEASE_RELAX", 0)
    monkeypatch.setattr(motion, "RELEASE_SETTLE", 0)
    monkeypatch.setattr(motion, "RELEASE_RAMP", 0)
    mon, step = clamped_block_and_held_peg(fresh)
    out = mon.run(step)
    assert out.ok, out.failure
    ok, off, _d, _why = inserted(fresh)
    assert not ok and off > 0.0005
