"""rules/fixture.rules reads line for line like the paper's Fig. 5 (plus the `by` calls and the
Template's `execution:` section, which names the motion primitives and is not in the paper)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "../shared/seed/000_83403fa5bee8f682.txt"


def _norm(lines):
    return [re.sub(r"\s+", "", ln) for ln in lines if ln.strip()]


def fig5_lines() -> list[str]:
    text = PAPER.read_text(encoding="utf-8")
    end = text.index("Fig. 5. Rule and template for the fixture action.")
    start = text.rindex("```\nRule:", 0, end)
    block = text[start + 4:end].rsplit("```", 1)[0]
    return block.splitlines()


def fixture_lines() -> list[str]:
    lines = (ROOT / "rules/fixture.rules").read_text(encoding="utf-8").splitlines()
    lines = lines[:next(i for i, ln in enumerate(lines) if ln.strip() == "execution:")]
    return [ln for ln in lines if not ln.lstrip().startswith(("%", "by "))]


@pytest.mark.skipif(not PAPER.exists(), reason="the paper is not beside the repository")
def test_fixture_action_is_fig5_line_for_line():
    assert _norm(fixture_lines()) == _norm(fig5_lines())


def test_every_compute_step_has_a_by_call():
    lines = (ROOT / "rules/fixture.rules").read_text(encoding="utf-8").splitlines()
    lines = lines[:next(i for i, ln in enumerate(lines) if ln.strip() == "execution:")]
    labels = [i for i, ln in enumerate(lines) if re.match(r"\s*(compute|retrieve)\b", ln)]
    assert len(labels) == 3
    for i in labels:
        assert lines[i + 2].strip().startswith("by ")


def test_fixture_action_loads_into_the_records():
    from iras.dsl import load_rules
    from iras.dsl.show import show

    a = load_rules(ROOT / "rules").action("fixture")
    v = a.varnames
    assert show(a.satisfies, v) == "fixtured(Object,Fixture,ContactFacePairs,Pos,FPos)"
    assert [show(x, v) for x in a.identifiers] == ["ActionId", "G1", "G2"]
    assert [c.label for c in a.computations] == [
        "compute the placement and fixtured pose of the object",
        "compute the valid grasps for the fixture operation",
        "retrieve the fixture's approach point"]
    assert [show(o, v) for o in a.computations[0].outputs] == ["PTm", "FTm", "Wo"]
    assert [show(g, v) for g in a.geometric_constraints] == ["same_pose(Pos,PTm)",
                                                            "same_pose(FPos,FTm)"]
    assert a.action_id is v["ActionId"]
    assert len(a.preconditions) == 2
    p1, p2 = a.preconditions
    assert p1.goal_id is v["G1"] and p1.action_id is v["ActionId"]
    assert [show(c, v) for c in p1.conditions] == ["available(Fixture,yes)"]
    assert [show(c, v) for c in p2.conditions] == ["holding(Object,Grasp,Location)"]
    assert [show(c, v) for c in p2.geometric] == ["member(Grasp,OkGrasps)"]
    assert [show(c, v) for c in p2.kinematic] == ["reachable(Grasp,Pos,ApproachPt)"]
    (u,) = a.uncertainty_checks
    assert u.kind == "fixture" and [show(x, v) for x in u.args] == ["Fixture", "Grasp", "PTm",
                                                                    "Wo"]
    assert [show(t, v) for t in a.add_list] == [
        "fixtured(Object,Fixture,ContactFacePairs,Pos,FPos)", "gripper(open)",
        "available(Fixture,no)"]
    assert [show(t, v) for t in a.delete_list] == [
        "holding(Object,Grasp,Location)", "gripper(closed)", "available(Fixture,yes)"]
    # one namespace: the Rule's OkGrasps is the Template's
    assert a.computations[1].outputs[0] is p2.geometric[0].args[1]
    assert a.span.line == 3 and p2.span.line == 26 and p2.span.end_line == 28
