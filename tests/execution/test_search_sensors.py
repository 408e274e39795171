"""The fine-motion search reads noisy sensors: it tares the wrist sensor, filters its readings,
and sets its thresholds above the noise it measured; and it stops when a jam moved the part in
the grasp (the rim met elsewhere), so that the recovery takes the part again."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from iras.execution import insertion as I
from iras.execution import primitives as P
from tests.monitor.conftest import held_peg_off_the_hole


@pytest.fixture()
def cell(fresh_cell):
    return fresh_cell


@pytest.mark.slow
def test_the_search_finds_the_hole_through_a_noisy_wrist_sensor(cell):
    """F/T noise of 2 N a reading (kb level noisy) against a 1.5 N press: tared and filtered,
    the search finds a hole 1.5 mm off (where the guarded insertion jams); read raw against the fixed 1 N threshold, the noise
    itself is a rim contact and a drop."""
    from iras.cell import noise
    from iras.cell.scoring import inserted
    from iras.kb import sensing

    level = dataclasses.replace(sensing.level("ideal"), force_n=2.0, torque_nm=0.1)
    mon, step = held_peg_off_the_hole(cell, 0.0015, (-1.0, 0.0, 0.0))
    noise.install(cell, level, 3)
    out = mon.run(step)
    assert out.ok, out.failure
    assert out.observations["search"] == "over the hole"
    ok, _off, _depth, why = inserted(cell)
    assert ok, why


def test_a_rim_met_elsewhere_after_a_jam_ends_the_search(cell, monkeypatch):
    """Scripted: the first search meets the rim at 22 mm and drops, the insertion from there
    jams; the second meets the rim at 18 mm (the jam pushed the peg along the fingers): the
    step fails with that reason, and the guarded insertion is not tried on a moved grasp."""
    mon, step = held_peg_off_the_hole(cell, 0.0, (1.0, 0.0, 0.0))
    rims = iter([0.022, 0.018, 0.018])
    calls = []

    def spiral(cell, start, m, d, **kw):
        calls.append("spiral")
        return I.Search(True, "over the hole", np.zeros(3), 0.001, 10, 2.0, 1.0, next(rims))

    def insert(cell, start, m, d):
        calls.append("insert")
        return I.Insertion(False, "axial force 26.0 N at depth 5.0 mm", 0.005, 26.0, 3.0, 0.0)

    monkeypatch.setattr(I, "spiral_search", spiral)
    monkeypatch.setattr(P, "insert", insert)
    out = mon.run(step)
    assert not out.ok and out.failure.kind == "jam"
    assert "moved in the grasp" in out.failure.reason and "-4.0 mm" in out.failure.reason
    assert calls == ["spiral", "insert", "spiral"]


@pytest.mark.slow
@pytest.mark.parametrize("spike_n", [0.0, 8.0])
def test_one_outlying_reading_does_not_stop_the_insertion(cell, monkeypatch, spike_n):
    """The guarded insertion tares the wrist sensor on TARE_TICKS readings at rest: one reading
    8 N off along the mate (a spike; F/T noise is 2 N a reading at noisy) moves its reference by
    a third of a newton, and the aligned peg goes straight in. Tared on that one reading, every
    later reading is 8 N of phantom resistance, above AXIAL_SOFT: the advance stalls at the
    rim and the first attempt jams."""
    from types import SimpleNamespace

    from iras.cell import sensors
    from iras.cell.scoring import inserted

    mon, step = held_peg_off_the_hole(cell, 0.0, (1.0, 0.0, 0.0), search=False)
    m = np.asarray(step.mate_vector, dtype=float) / np.linalg.norm(step.mate_vector)
    reads = []

    def spiked(c):
        reads.append(1)
        f = sensors.wrist_force_world(c)
        return f - spike_n * m if len(reads) == 1 else f     # the first: the tare's

    monkeypatch.setattr(I, "sensors", SimpleNamespace(wrist_force_world=spiked))
    out = mon.run(step)
    assert out.ok, out.failure
    assert out.observations["attempts"] == 1
    ok, _off, _depth, why = inserted(cell)
    assert ok, why
