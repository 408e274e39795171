"""Planning problems: a goal term and the initial state it is planned from.

Example rule files (rules/examples/) carry their own `init(Fact).` and `goal(Name, Goal).`
clauses. The assembly goals live in kb/goals.pl as `goal(Name, Goal)`; their initial state
comes from the kb (iras.planning.sensing): parts somewhere on the table with unknown pose.
"""

from __future__ import annotations

from pathlib import Path

from iras.dsl.model import RuleSet
from iras.logic.reader import Reader
from iras.logic.terms import Struct, Term, deref
from iras.planning.errors import PlanningError
from iras.planning.planner import Problem, conjuncts
from iras.planning.solver import goal_text


def clause_facts(rules: RuleSet, name: str, arity: int) -> list[Term]:
    """Return the argument tuples of the ground facts name/arity among a rule set's clauses."""
    out = []
    for t, _span in rules.clauses:
        t = deref(t)
        if type(t) is Struct and t.name == name and len(t.args) == arity:
            out.append(t.args)
    return out


def read_goals_file(path: str | Path) -> dict[str, Term]:
    """Return name -> goal term for every goal(Name, Goal) clause of a Prolog file."""
    text = Path(path).read_text(encoding="utf-8")
    out: dict[str, Term] = {}
    for item in Reader().read_clauses(text, str(path)):
        t = deref(item.term)
        if type(t) is Struct and t.name == "goal" and len(t.args) == 2:
            name = deref(t.args[0])
            if isinstance(name, str):
                out.setdefault(name, t.args[1])
    return out


def example_problem(rules: RuleSet, goal: str | Term, name: str | None = None,
                    init: list | None = None) -> Problem:
    """Return the problem named `goal` (or the goal term itself, titled `name` when given)
    with the file's init facts (or `init`)."""
    init = tuple(init) if init is not None else \
        tuple(args[0] for args in clause_facts(rules, "init", 1))
    if isinstance(goal, str):
        goals = {deref(a[0]): a[1] for a in clause_facts(rules, "goal", 2)}
        if goal not in goals:
            known = ", ".join(sorted(str(k) for k in goals)) or "none"
            raise PlanningError(f"unknown goal '{goal}' (known: {known})", goal=goal,
                                reason="unknown goal")
        term, name = goals[goal], goal
    else:
        term, name = goal, name or goal_text(goal)
    return Problem(name, tuple(conjuncts(term)), init, term)
