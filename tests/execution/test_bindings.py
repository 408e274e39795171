"""ExecActions are read from the task plan by Template variable names, not by position."""

from __future__ import annotations

from dataclasses import replace

import pytest

from iras.execution.actions import from_task_plan
from iras.planning.api import plan_assembly
from iras.planning.plan import TaskPlan
from iras.planning.pterm import PStruct, PVar, text


@pytest.fixture(scope="module")
def plan():
    return plan_assembly("peg_in_hole")


def _fields(x) -> tuple:
    return (x.kind, x.part, x.grasp, x.pos, x.fpos, x.holder, x.fixture)


def test_the_plan_carries_each_actions_template_bindings_through_json(plan):
    b = {a.name: {n: text(v) for n, v in a.bindings} for a in plan.actions}
    assert b["pickup"]["Object"] in ("block", "peg")
    fx = next(a for a in plan.actions if a.name == "fixture")
    assert fx.binding("Grasp") == PVar("grasp_2") and fx.binding("FPos") == PVar("fpos_1")
    assert fx.binding("Object") == "block" and fx.binding("Fixture") == "clamp"
    again = TaskPlan.from_json(plan.to_json())
    assert again.actions == plan.actions


def test_exec_actions_come_from_the_bindings_whatever_the_argument_order(plan):
    want = {k: _fields(v) for k, v in from_task_plan(plan).actions.items()}
    assert want["a3"] == ("fixture", "block", "grasp_2", "fpos_0", "fpos_1", None, "clamp")
    assert want["a6"][:3] == ("assemble", "peg", "grasp_1") and want["a6"][5] == "block"
    # the same plan with every action term's arguments reversed (a rule file that orders
    # them otherwise): the bindings say the same, so do the ExecActions
    turned = replace(plan, actions=tuple(
        replace(a, term=PStruct(a.term.name, tuple(reversed(a.term.args))))
        for a in plan.actions))
    assert {k: _fields(v) for k, v in from_task_plan(turned).actions.items()} == want


@pytest.mark.parametrize("edit, message", [
    (lambda a: replace(a, bindings=()), "carries no Template bindings"),
    (lambda a: replace(a, bindings=tuple((n, v) for n, v in a.bindings
                                         if n not in ("Object", "Inserted"))),
     "no Template variable names the part"),
    (lambda a: replace(a, name="flip"), "does not know action 'flip'"),
])
def test_a_plan_the_execution_planner_cannot_read_is_a_clear_error(plan, edit, message):
    bad = replace(plan, actions=(edit(plan.actions[0]),) + plan.actions[1:])
    with pytest.raises(ValueError, match=message):
        from_task_plan(bad, known=lambda name: name != "flip")
