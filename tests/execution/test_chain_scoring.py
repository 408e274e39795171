"""Scoring the three-part chain (goal chain3): the peg in the block, the lid on the peg; each
mate scored on its own, the lid's against the peg's true pose (its bore is the hole)."""

from __future__ import annotations

import numpy as np
import pytest

from iras.cell import Cell, scoring
from iras.geometry.assembly import mate
from iras.kb import get_kb

PARTS = ("block", "peg", "lid")


@pytest.fixture()
def cell():              # a fresh cell per case: a leaning peg must not carry over
    with Cell(get_kb(), parts=PARTS, robot=False) as c:
        yield c


def _block_pose(kb) -> np.ndarray:
    T = np.eye(4)
    T[:3, 3] = [0.80, -0.20, kb.table.height + kb.part("block").extents[2]]
    return T


def _aside(kb, part: str, y: float) -> np.ndarray:
    """A pose resting flat on the table away from the block (f6 down)."""
    T = np.eye(4)
    T[:3, 3] = [0.62, y, kb.table.height + kb.part(part).extents[2]]
    return T


def _place(cell, peg_in: bool, lid: str) -> None:
    """The block flat; the peg in its hole (or aside); the lid on the peg ("on"), on the peg
    shifted sideways by 6 mm ("shifted": resting on the peg's top, not over it), or aside."""
    kb = cell.kb
    Wb = _block_pose(kb)
    cell.place("block", Wb)
    Wp = Wb @ mate(kb, "peg_in_hole").holder_from_inserted
    if not peg_in:
        Wp = np.eye(4)
        Wp[:3, 3] = [0.62, 0.05, kb.table.height + kb.part("peg").length / 2]
    Wc = Wp @ mate(kb, "lid_on_peg").holder_from_inserted
    if lid == "peg flipped":            # the same peg frame turned end over end (its symmetry)
        Wp = Wp @ np.diag([1.0, -1.0, -1.0, 1.0])
    cell.place("peg", Wp)
    if lid == "shifted":
        Wc = Wc.copy()
        Wc[:3, 3] += [0.006, 0.0, 0.0]
    elif lid == "aside":
        Wc = _aside(kb, "lid", -0.05)
    cell.place("lid", Wc)
    cell.step(60)


CASES = [
    (True, "on", set()),
    (True, "peg flipped", set()),
    (True, "aside", {"lid"}),
    (True, "shifted", {"lid"}),
    (False, "aside", {"peg", "lid"}),
]


@pytest.mark.parametrize("peg_in,lid,out", CASES, ids=["both made", "peg flipped", "lid aside", "lid shifted",
                                                        "peg out"])
def test_each_mate_of_the_chain_is_scored(cell, peg_in, lid, out):
    _place(cell, peg_in, lid)
    s = scoring.score(cell)
    by = {m.inserted: m for m in s.mates}
    assert set(by) == {"peg", "lid"}
    assert by["lid"].holder == "peg"
    assert {p for p, m in by.items() if not m.ok} == out
    for p in out:
        assert by[p].reason.startswith(p)
    for p in set(by) - out:        # (a lid pressed on beside the axis may lean the peg a little)
        assert by[p].reason == "" and by[p].axis_offset < scoring.axis_tol(cell.kb, mate(
            cell.kb, by[p].mate))
    if not out:
        assert max(m.axis_offset for m in s.mates) < 0.5e-3
    assert s.inserted == (not out)


def test_the_cap_mate_joins_the_caps_bore_and_the_pegs_radius(cell):
    kb = cell.kb
    m = mate(kb, "lid_on_peg")
    assert scoring.hole_radius(kb, m) == pytest.approx(0.0105)
    assert scoring.pin_radius(kb, m) == pytest.approx(0.00975)
