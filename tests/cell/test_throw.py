"""Seeded throws: settled, stable, inside the workspace, reproducible bit for bit."""

from __future__ import annotations

import time

import numpy as np
import pybullet as pb
import pytest

from iras.cell import Cell
from iras.cell import throw as throw_mod
from iras.cell.scoring import stable_class_detail
from iras.cell.truth import part_velocity, true_poses


@pytest.fixture(scope="module")
def cells():
    a, b = Cell(), Cell()
    yield a, b
    a.close()
    b.close()


def _raw_state(cell):
    return [pb.getBasePositionAndOrientation(b, physicsClientId=cell.cid)
            for _, b in sorted(cell.parts.items())]


def test_same_seed_same_scene_bit_for_bit_across_cells(cells):
    a, b = cells
    a.throw(11)
    b.throw(5)          # a different history in the other cell first
    b.throw(11)
    assert _raw_state(a) == _raw_state(b)
    a.throw(12)
    assert _raw_state(a) != _raw_state(b)


def test_settled_parts_are_at_rest_on_the_table(cells):
    a, _ = cells
    res = a.throw(3)
    assert res.steps < throw_mod.MAX_STEPS
    for name in a.parts:
        v, w = part_velocity(a, name)
        assert np.linalg.norm(v) < 0.01 and np.linalg.norm(w) < 0.1


def test_step_cap_is_a_clear_failure(cells, monkeypatch):
    a, _ = cells
    monkeypatch.setattr(throw_mod, "MAX_STEPS", 5)
    with pytest.raises(throw_mod.ThrowError, match="still moving"):
        a.throw(3)


def test_rejected_throws_are_rethrown_with_reasons(cells, monkeypatch):
    a, _ = cells
    calls = {"n": 0}
    real = throw_mod._reject_reason

    def reject_first_two(cell, touching=False):
        calls["n"] += 1
        return "peg landed on the clamp" if calls["n"] <= 2 else real(cell, touching)

    monkeypatch.setattr(throw_mod, "_reject_reason", reject_first_two)
    res = a.throw(4)
    assert res.attempts == 3
    assert res.rejected == ("peg landed on the clamp",) * 2


@pytest.mark.slow
def test_hundred_throws_settle_flat_inside_the_workspace(cells):
    a, _ = cells
    reg = a.kb.table.regions
    t0 = time.perf_counter()
    tilts, attempts = [], 0
    for seed in range(100):
        res = a.throw(seed)
        attempts += res.attempts
        for name, T in true_poses(a).items():
            x, y, z = T[:3, 3]
            assert reg["workspace_x"][0] <= x <= reg["workspace_x"][1], (seed, name)
            assert reg["workspace_y"][0] <= y <= reg["workspace_y"][1], (seed, name)
            assert z > a.kb.table.height
            tilts.append(stable_class_detail(a.kb, name, T)[1])
    wall = time.perf_counter() - t0
    flat = np.mean(np.array(tilts) < 3.0)
    assert flat >= 0.95, f"only {flat:.0%} of the settled parts lie flat"
    assert attempts < 150
    assert wall < 120
