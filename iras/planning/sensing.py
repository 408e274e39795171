"""Sensory requests and the objects a goal names (Sec. VII).

The initial poses of the parts are not given (kb/goals.pl: the parts lie somewhere on the table,
their poses unknown variables), so picking a part up needs `located(Part, Pos)`, which only
the locate action (a sensory request, executed on demand by the execution planner) achieves:
the planner inserts one locate per part it manipulates. `mark_sensing` flags those steps in the
plan; `unsensed_parts` is the check that every manipulated part is located first.

`check_goal_objects` rejects, by name, a goal that mentions a part or fixture the kb does not
know, before any search.
"""

from __future__ import annotations

from iras.logic.terms import Struct, deref
from iras.planning.errors import PlanningError
from iras.planning.node import Node
from iras.planning.plan import TaskPlan
from iras.planning.planner import Problem
from iras.planning.pterm import PStruct, text

SENSED = "located"      # the fluent a sensory request adds (rules/locate.rules)
GRASPED = "holding"     # the fluent a grasping action adds

# goal argument wrapper -> what it must name
_ROLES = {"gripper_held_object": "part", "fixtured_object": "part", "fixture": "fixture"}


def mark_sensing(node: Node) -> None:
    """Flag the sensory requests among the planned steps: those whose add list has a
    located/2 fluent (by what the action does, not by its name)."""
    for s in node.steps[2:]:
        if any(_functor(t) == SENSED for t in s.adds):
            s.sensing = True


def _functor(t) -> str | None:
    t = deref(t)
    return t.name if type(t) is Struct else None


def check_goal_objects(problem: Problem, kb=None) -> None:
    """Raise PlanningError naming an unknown part or fixture in an assembly goal."""
    from iras.kb.loader import get_kb

    kb = kb or get_kb()
    fixtures = set(kb.fixtures)
    for g in problem.goals:
        g = deref(g)
        if type(g) is not Struct:
            continue
        for arg in g.args:
            a = deref(arg)
            if type(a) is not Struct or a.name not in _ROLES or len(a.args) != 1:
                continue
            x = deref(a.args[0])
            if not isinstance(x, str):
                continue
            role = _ROLES[a.name]
            known = set(kb.parts) if role == "part" else fixtures
            if x not in known:
                raise PlanningError(
                    f"cannot achieve {problem.name}: unknown {role} '{x}' in {a.name}(...) "
                    f"(known: {', '.join(sorted(known))})", goal=problem.name,
                    reason=f"unknown {role}")


def unsensed_parts(plan: TaskPlan) -> list[str]:
    """Return the parts some action grasps from where they were located (adds holding/3,
    needs located/2) without a sensory request for them ordered before it."""
    out = []
    for a in plan.actions:
        held = [t for t in a.adds if isinstance(t, PStruct) and t.name == GRASPED]
        if not held or not any(isinstance(c, PStruct) and c.name == SENSED
                               for c in a.preconditions):
            continue
        part = held[0].args[0]
        located = any(b.sensing and isinstance(b.term, PStruct) and b.term.args[0] == part
                      and plan.precedes(b.id, a.id) for b in plan.actions)
        if not located:
            out.append(text(part))
    return out
