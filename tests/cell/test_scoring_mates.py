"""Scoring per mate: which peg of the two-hole block is in its hole, and why the other is not."""

from __future__ import annotations

import numpy as np
import pytest

from iras.cell import Cell, scoring
from iras.geometry.assembly import mate
from iras.kb import get_kb

PARTS = ("large_peg", "small_peg", "twin_block")


@pytest.fixture(scope="module")
def cell():
    with Cell(get_kb(), parts=PARTS, robot=False) as c:
        yield c


def _block_pose(kb) -> np.ndarray:
    T = np.eye(4)
    T[:3, 3] = [0.80, -0.20, kb.table.height + kb.part("twin_block").extents[2]]
    return T


def _place(cell, in_hole: dict[str, bool]) -> None:
    """The block flat on the table; each peg at its mated pose (True) or lying aside (False)."""
    kb = cell.kb
    Wb = _block_pose(kb)
    cell.place("twin_block", Wb)
    for k, (peg, inside) in enumerate(sorted(in_hole.items())):
        m = next(x for x in (mate(kb, n) for n in kb.mates) if x.inserted == peg)
        if inside:
            T = Wb @ m.holder_from_inserted
        else:      # lying on the table beside the block
            T = np.eye(4)
            T[:3, :3] = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]
            T[:3, 3] = [0.65, -0.05 - 0.05 * k, kb.table.height + kb.part(peg).radius]
        cell.place(peg, T)
    cell.step(30)


CASES = [
    ({"large_peg": True, "small_peg": True}, set()),
    ({"large_peg": True, "small_peg": False}, {"small_peg"}),
    ({"large_peg": False, "small_peg": True}, {"large_peg"}),
    ({"large_peg": False, "small_peg": False}, {"large_peg", "small_peg"}),
]


@pytest.mark.parametrize("in_hole,out", CASES, ids=["both in", "small out", "large out",
                                                     "both out"])
def test_each_mate_is_scored_on_its_own(cell, in_hole, out):
    _place(cell, in_hole)
    s = scoring.score(cell)
    by_peg = {m.inserted: m for m in s.mates}
    assert set(by_peg) == {"large_peg", "small_peg"}       # only the cell's mates (not peg's)
    assert {p for p, m in by_peg.items() if not m.ok} == out
    for p in out:
        assert by_peg[p].reason.startswith(p)               # the reason names the peg that is out
        assert any(r.startswith(p) for r in s.reasons)
    for p in set(by_peg) - out:
        assert by_peg[p].reason == "" and by_peg[p].axis_offset < 0.5e-3
    assert s.inserted == (not out)
    assert not s.success          # the block is not in the clamp: never a success here


def test_the_hole_radius_is_the_mates_own(cell):
    kb = cell.kb
    radii = {m.inserted: scoring.hole_radius(kb, m) for m in scoring.cell_mates(cell)}
    assert radii == pytest.approx({"large_peg": 0.010, "small_peg": 0.00825})


def test_a_peg_in_the_other_hole_is_out(cell):
    """The small peg in the large hole is at the wrong mated pose: scored out, off its axis."""
    kb = cell.kb
    Wb = _block_pose(kb)
    cell.place("twin_block", Wb)
    big = mate(kb, "large_peg_in_hole")
    cell.place("small_peg", Wb @ big.holder_from_inserted)
    T = np.eye(4)
    T[:3, 3] = [0.65, -0.05, kb.table.height + 0.03]
    cell.place("large_peg", T)
    cell.step(30)
    small = next(m for m in scoring.score(cell).mates if m.inserted == "small_peg")
    assert not small.ok and "off the hole axis" in small.reason
    assert small.axis_offset > 0.04


def test_a_lying_peg_is_reported_by_where_it_lies(cell):
    """A peg lying on the table: its axis crosses the hole's opening plane far away (or never);
    the offset is where its origin is (a lying peg was reported 201,833 mm off the axis)."""
    _place(cell, {"large_peg": True, "small_peg": False})
    small = next(m for m in scoring.score(cell).mates if m.inserted == "small_peg")
    assert not small.ok and "lies across the axis" in small.reason
    assert 0.05 < small.axis_offset < 0.5
