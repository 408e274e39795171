"""The Template's execution: section (issue 13): read, checked against the primitive registry,
carried into the TaskPlan and back through its JSON."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from iras.dsl.check import check_path
from iras.dsl.loader import load_rules

ROOT = Path(__file__).resolve().parents[2]

# the pickup's execution line in a copy, what replaces it, the error (None: no error)
ROWS = [
    ("lift(Grasp)", None),
    ("lift(Grasp), fly(Grasp)", "fly(Grasp) is not a registered motion primitive"),
    ("lift(Grasp), release(Pos)", "release takes 0 argument(s)"),
    ("lift(Grasp), look(block)", "the arguments of look must be the action's variables"),
    ("lift(Grasp), look(Where)", "variable Where in the execution is bound by nothing"),
]


@pytest.mark.parametrize("line, error", ROWS)
def test_execution_entries_are_checked(tmp_path, line, error):
    rules = tmp_path / "rules"
    shutil.copytree(ROOT / "rules", rules, ignore=shutil.ignore_patterns("examples"))
    p = rules / "pickup.rules"
    text = p.read_text(encoding="utf-8")
    assert "    lift(Grasp)\n" in text
    p.write_text(text.replace("    lift(Grasp)\n", f"    {line}\n"), encoding="utf-8")
    problems, _ = check_path(rules)
    errors = [q for q in problems if q.severity == "error"]
    if error is None:
        assert errors == []
    else:
        assert len(errors) == 1 and error in errors[0].message, errors
        assert Path(errors[0].path).name == "pickup.rules" and errors[0].line > 1


def test_the_shipped_actions_name_their_primitives():
    for a in load_rules().actions:
        assert a.execution, f"{a.name} has no execution section"


def test_the_task_plan_carries_the_sections_through_json():
    from iras.planning.plan import TaskPlan, execution_terms
    from iras.planning.reuse import task_plan

    plan = task_plan("peg_in_hole")
    rs = load_rules()
    for a in plan.actions:
        assert a.execution == execution_terms(rs.action(a.name))
    back = TaskPlan.from_dict(plan.to_dict())
    assert [a.execution for a in back.actions] == [a.execution for a in plan.actions]
