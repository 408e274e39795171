"""A rule set's logical part as PDDL (`iras pddl export`): the STRIPS domain and a problem.

Each action becomes a PDDL action whose parameters are the variables of its Template (action
term, conditions, add and delete lists), whose precondition is its conditions and whose
effect is its add list and its deletes negated. Left out, and said so in the files'
comments: the Rule's compute steps, the geometric and kinematic constraints, the uncertainty
checks (PDDL has no counterpart; a plan of the exported domain is a plan of the logic only).
A compound argument (a list, a pose) has no PDDL form: it becomes an object named after its
text. The problem comes from the rule set's init/1 facts and a goal/2 clause.
"""

from __future__ import annotations

import re

from iras.dsl.model import RuleSet
from iras.logic.terms import Struct, Term, Var, deref, term_vars
from iras.pddl.parser import PddlError

_OK = re.compile(r"^[a-z][a-z0-9_-]*$")


class _Names:
    def __init__(self) -> None:
        self.objects: dict[str, str] = {}

    def const(self, t: Term) -> str:
        from iras.dsl.show import show

        t = deref(t)
        raw = t if isinstance(t, str) else show(t)
        name = str(raw).lower()
        if not _OK.match(name):
            name = "c_" + (re.sub(r"[^a-z0-9]+", "_", name).strip("_") or "x")
        self.objects.setdefault(name, str(raw))
        return name


def _atom(t: Term, var: dict[int, str], n: _Names) -> str:
    t = deref(t)
    if isinstance(t, str):
        return f"({t.lower()})"
    if type(t) is not Struct:
        raise PddlError(f"{t!r} is not an atom PDDL can state")
    args = []
    for a in t.args:
        a = deref(a)
        args.append(var[id(a)] if type(a) is Var else n.const(a))
    return "(" + " ".join([t.name.lower(), *args]) + ")"


def domain_text(rs: RuleSet, name: str = "iras") -> tuple[str, _Names, set]:
    """Return (the PDDL domain, the constants met, the predicate signatures)."""
    n = _Names()
    preds: dict[str, int] = {}
    out = [f"; The logical part of an iras rule set ({', '.join(rs.paths) or 'text'}).",
           "; Left out: compute steps, geometric and kinematic constraints, uncertainty checks.",
           f"(define (domain {name})", "  (:requirements :strips)"]
    acts = []
    for a in rs.actions:
        conds = [c for p in a.preconditions for c in p.conditions]
        body = Struct("t", (a.action_term, *conds, *a.add_list, *a.delete_list))
        var = {}
        for v in term_vars(body):
            var[id(v)] = "?" + (re.sub(r"[^a-z0-9]+", "-", _vname(a, v)).strip("-") or "v")
        for t in (*conds, *a.add_list, *a.delete_list):
            t = deref(t)
            key = t if isinstance(t, str) else t.name
            preds[key.lower()] = 0 if isinstance(t, str) else len(t.args)
        params = " ".join(dict.fromkeys(var.values()))
        pre = " ".join(_atom(c, var, n) for c in conds)
        eff = " ".join([_atom(t, var, n) for t in a.add_list] +
                       [f"(not {_atom(t, var, n)})" for t in a.delete_list])
        acts.append(f"  (:action {a.name.lower()}\n    :parameters ({params})\n"
                    f"    :precondition (and {pre})\n    :effect (and {eff}))")
    out.append("  (:predicates " + " ".join(
        "(" + " ".join([p, *(f"?a{i}" for i in range(k))]) + ")" for p, k in sorted(
            preds.items())) + ")")
    out += acts
    out.append(")")
    return "\n".join(out) + "\n", n, set(preds)


def _vname(a, v: Var) -> str:
    for name, x in a.varnames.items():
        if deref(x) is v or x is v:
            return name.lower().lstrip("_") or "v"
    return f"v{id(v) % 10000}"


def problem_text(rs: RuleSet, goal: str, n: _Names, domain: str = "iras") -> str:
    from iras.planning.problem import clause_facts, example_problem

    if not clause_facts(rs, "init", 1):
        raise PddlError("the rule set has no init/1 facts: no problem to export (the assembly "
                        "goals' initial state comes from the kb and the camera)")
    prob = example_problem(rs, goal)
    init = [_atom(t, {}, n) for t in prob.init]
    goals = [_atom(t, {}, n) for t in prob.goals]
    objs = " ".join(sorted(n.objects))
    return (f"(define (problem {prob.name.lower()}) (:domain {domain})\n"
            f"  (:objects {objs})\n  (:init {' '.join(init)})\n"
            f"  (:goal (and {' '.join(goals)})))\n")


def export(rs: RuleSet, goal: str | None, name: str = "iras") -> tuple[str, str | None]:
    """Return (domain text, problem text or None)."""
    dom, n, _ = domain_text(rs, name)
    prob = problem_text(rs, goal, n, name) if goal is not None else None
    return dom, prob
