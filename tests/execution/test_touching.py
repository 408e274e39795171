"""Touching parts are separated by the rules' separating action (issue 13, item 4).

A --touching throw leaves the block touching the peg (seed 2: the simulator's closest points,
read here only to check); locating the block, vision flags it touching, and the execution
planner pushes it away with the action rules/separate.rules defines, found by its effect
apart/2: the parts end apart, as vision measures and as the simulator confirms. Without that
action in the rules no push runs and the parts stay touching; renamed, it runs the same.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pybullet as pb
import pytest

ROOT = Path(__file__).resolve().parents[2]
SEED = 2            # a --touching throw whose block rests against the peg


def true_gap(cell) -> float:
    b, p = cell.parts["block"], cell.parts["peg"]
    return min(c[8] for c in pb.getClosestPoints(b, p, 1.0, physicsClientId=cell.cid))


def locate_block(seed: int, rules: Path | None = None):
    """Throw (--touching), run the plan's locate of the block; return what happened."""
    from iras.cell import Cell
    from iras.execution.monitor import Monitor
    from iras.execution.planner import ExecutionPlanner
    from iras.kb import get_kb
    from iras.kb.faults import demo_goal
    from iras.planning.reuse import task_plan
    from iras.vision.locator import VisionLocator

    kb = get_kb()
    plan = task_plan(demo_goal(), rules=rules)
    with Cell(kb) as cell:
        cell.throw(seed, touching=True)
        before = true_gap(cell)
        monitor = Monitor(cell, VisionLocator(kb))
        ep = ExecutionPlanner(plan, monitor, kb, rules=rules)
        # the plan's sensory request for the block: the action that adds located/2
        acts = [a for a in ep.plan.actions.values()
                if "located" in ep._effects(a.kind)[0] and a.part == "block"]
        assert acts, [(a.kind, a.part, a.does) for a in ep.plan.actions.values()]
        out = ep._do(acts[0])
        after = true_gap(cell)
        held = ep.world.holding
    return {"before": before, "after": after, "out": out, "ep": ep,
            "primitives": list(monitor.primitives), "held": held}


@pytest.fixture(scope="module")
def shipped():
    return locate_block(SEED)


def test_touching_parts_are_pushed_apart(shipped):
    r, ep = shipped, shipped["ep"]
    assert r["before"] <= 0.001, "the throw should leave the block touching the peg"
    assert ep.result.touching == ["block"]
    seps = ep.result.separations
    assert seps, ep.result.log
    last = seps[-1]
    assert last["part"] == "block" and last["other"] == "peg" and last["apart"], seps
    assert last["action"] == "push"
    assert len(last["start"]) == 2 and np.linalg.norm(last["direction"]) == pytest.approx(
        1.0, abs=1e-3)
    assert 0 < last["distance_mm"] <= 130
    assert last["gap_mm"] >= 10.0                    # vision, after the push
    assert r["after"] >= 0.008, r["after"]           # the simulator agrees: apart
    assert "push(Start, Dir, Dist)" in r["primitives"]
    assert r["out"].ok and r["held"] is None
    # the planner goes on with the block's pose measured after the push
    block = ep.world.belief("block")
    assert block.state == "on_table" and block.pose is not None
    assert len(seps) <= 3


def without_separation(dst: Path) -> Path:
    shutil.copytree(ROOT / "rules", dst, ignore=shutil.ignore_patterns("examples"))
    (dst / "separate.rules").unlink()
    return dst


def renamed_separation(dst: Path) -> Path:
    shutil.copytree(ROOT / "rules", dst, ignore=shutil.ignore_patterns("examples"))
    f = dst / "separate.rules"
    f.write_text(f.read_text().replace("push(Object, Other,", "nudge_aside(Object, Other,"))
    return dst


def test_without_the_rules_action_nothing_separates_them(tmp_path):
    r = locate_block(SEED, without_separation(tmp_path / "r"))
    ep = r["ep"]
    assert ep.result.touching == ["block"]
    assert ep.result.separations == []
    assert any("no separating action" in line for line in ep.result.log), ep.result.log
    assert r["after"] <= 0.001                       # still touching
    assert not any(p.startswith("push(") for p in r["primitives"])


def test_the_separating_action_is_found_by_its_effect_not_its_name(tmp_path):
    r = locate_block(SEED, renamed_separation(tmp_path / "r"))
    seps = r["ep"].result.separations
    assert seps and seps[-1]["action"] == "nudge_aside" and seps[-1]["apart"], seps
    assert r["after"] >= 0.008
