"""Goal chain3 (issue 14 item 4): rules/examples/assembly.rules' chain, three parts long, in the
cell's kb: the block fixtured, the peg mated into it, the lid mated onto the peg. The task plan
(no cell) and the kb geometry of a holder that is itself mated."""

from __future__ import annotations

import re

import numpy as np
import pytest

from iras.kb import get_kb


@pytest.fixture(scope="module")
def plan():
    from iras.planning.api import plan_assembly

    return plan_assembly("chain3", cache=False)


def _preceded(plan, x: str, y: str) -> bool:
    before: dict[str, set[str]] = {}
    for b, a in plan.prior_to:
        before.setdefault(a, set()).add(b)
    seen, stack = set(), [y]
    while stack:
        for b in before.get(stack.pop(), ()):
            if b == x:
                return True
            if b not in seen:
                seen.add(b)
                stack.append(b)
    return False


def test_chain3_plans_three_parts_the_cap_onto_the_peg(plan):
    kb = get_kb()
    by_part: dict[str, list] = {}
    for a in plan.actions:
        by_part.setdefault(str(dict(a.bindings).get("Inserted", "")), []).append(a)
    assert [a.name for a in plan.actions].count("pickup") == 3
    assert [a.name for a in plan.actions].count("fixture") == 1
    peg_in = next(a for a in plan.actions if dict(a.bindings).get("Inserted") == "peg")
    cap_on = next(a for a in plan.actions if dict(a.bindings).get("Inserted") == "lid")
    assert str(dict(cap_on.bindings)["Holder"]) == "peg"
    assert str(dict(peg_in.bindings)["Holder"]) == "block"
    tm = [float(x) for x in re.findall(r"-?\d+\.\d+", cap_on.text)]
    assert tm == pytest.approx(kb.mates["lid_on_peg"]["holder_from_inserted"])
    assert _preceded(plan, peg_in.id, cap_on.id)           # the lid goes on after the peg


def test_the_cap_is_picked_after_the_peg_is_released(plan):
    peg_in = next(a for a in plan.actions if dict(a.bindings).get("Inserted") == "peg")
    cap_pick = next(a for a in plan.actions if a.name == "pickup" and "lid" in a.text)
    assert _preceded(plan, peg_in.id, cap_pick.id)


def test_the_peg_stands_on_the_fixtured_block():
    from iras.geometry.assembly import chain_foot, mate

    kb = get_kb()
    c = chain_foot(kb, "peg")
    assert c.foot == "block" and c.below == ("block",)
    assert np.allclose(c.foot_from_part, mate(kb, "peg_in_hole").holder_from_inserted)
    assert chain_foot(kb, "block").foot == "block"


def test_the_cap_on_the_peg_has_grasps_clear_of_the_block():
    from iras.geometry.constraints import mate_grasps
    from iras.geometry.grasps import grasps

    ok = mate_grasps("lid", "lid_on_peg")
    assert ok and set(ok) < {g.name for g in grasps("lid")}


def test_the_execution_planner_aims_the_lid_at_the_pegs_pose(plan):
    """The lid's holder is mated, not fixtured: its pose variable (mate_reachable's second
    argument) is bound to the block's FPos x the peg's mate, and follows a measured FPos."""
    from iras.execution.planner import ExecutionPlanner
    from iras.geometry.assembly import mate

    kb = get_kb()
    ep = ExecutionPlanner(plan, None)
    lid_on = next(a for a in ep.plan.actions.values() if a.holder == "peg")
    fix = next(a for a in ep.plan.actions.values() if a.does == "_do_fix")
    assert lid_on.does == "_do_mate" and lid_on.fpos and lid_on.fpos != fix.fpos
    peg_tm = mate(kb, "peg_in_hole").holder_from_inserted
    assert np.allclose(ep.values[lid_on.fpos], ep.values[fix.fpos] @ peg_tm)
    measured = np.array(ep.values[fix.fpos], dtype=float)
    measured[:3, 3] += [0.0, 0.004, 0.0]          # the block measured 4 mm along the jaws
    ep.values[fix.fpos] = measured
    ep._bind_mated_holders()
    assert np.allclose(ep.values[lid_on.fpos], measured @ peg_tm)
