"""PDDL in and out: plan a PDDL problem with the IRAS planner, print the IPC plan, check it.

    plan, names = plan_pddl("domain.pddl", "p01.pddl")
    print(ipc_text(plan, names))                     # (pick-up a) ... ; cost = 6 (unit cost)
    simulate(domain, problem, steps)                 # None when the plan reaches the goal
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from iras.pddl.model import Atom, Domain, Problem
from iras.pddl.parser import PddlError, read_domain, read_problem
from iras.pddl.torules import Names, translate


@dataclass(frozen=True)
class Imported:
    rules_text: str           # the domain's actions (.rules)
    problem_text: str         # init/1 facts and the goal/2 clause (.rules)
    names: Names
    domain: Domain
    problem: Problem


def import_pddl(domain_path: str | Path, problem_path: str | Path) -> Imported:
    d, p = read_domain(domain_path), read_problem(problem_path)
    if p.domain and p.domain != d.name:
        raise PddlError(f"the problem is for domain {p.domain}, not {d.name}", str(problem_path),
                        1, 1)
    dom, prob, names = translate(d, p)
    return Imported(dom, prob, names, d, p)


def ruleset_of(imp: Imported):
    """The RuleSet of an import: init/goal clauses first (Prolog clauses open a file)."""
    from iras.dsl.loader import load_rules

    return load_rules(text=imp.problem_text + "\n" + imp.rules_text,
                      name=imp.domain.path or "<pddl>", check=False)


def plan_pddl(domain_path: str | Path, problem_path: str | Path, limits=None):
    """Plan a PDDL problem with the IRAS planner: (TaskPlan, Names)."""
    from iras.planning.api import plan_example

    imp = import_pddl(domain_path, problem_path)
    plan = plan_example(ruleset_of(imp), imp.names.atom(imp.problem.name), limits)
    return plan, imp.names


def steps_of(plan, names: Names) -> list[tuple[str, ...]]:
    """The plan linearised (its actions are numbered in a topological order) in PDDL names."""
    from iras.planning.pterm import PStruct, PVar

    out = []
    for a in plan.actions:
        t = a.term
        args = t.args if isinstance(t, PStruct) else ()
        if any(isinstance(x, PVar) for x in args):
            raise PddlError(f"the plan leaves a parameter of {a.text} open (no IPC plan)")
        name = t.name if isinstance(t, PStruct) else str(t)
        out.append((names.pddl_of(name), *(names.pddl_of(str(x)) for x in args)))
    return out


def ipc_text(plan, names: Names) -> str:
    """The IPC plan format: one (action args) a line, then the cost comment."""
    steps = steps_of(plan, names)
    lines = ["(" + " ".join(s) + ")" for s in steps]
    lines.append(f"; cost = {len(steps)} (unit cost)")
    return "\n".join(lines) + "\n"


def simulate(domain: Domain, problem: Problem, steps: list[tuple[str, ...]]) -> str | None:
    """Apply ground steps from the initial state (PDDL semantics: delete, then add); return
    why the plan is invalid, or None when every precondition holds and the goal is reached."""
    state = set(problem.init)
    acts = {a.name: a for a in domain.actions}
    for k, step in enumerate(steps, 1):
        act = acts.get(step[0])
        if act is None or len(act.parameters) != len(step) - 1:
            return f"step {k} {step}: no such action"
        sub = {v: o for (v, _), o in zip(act.parameters, step[1:], strict=True)}
        g = lambda a, s=sub: Atom(a.predicate, tuple(s.get(x, x) for x in a.args))
        pre = act.precondition
        for a in pre.positive:
            if g(a) not in state:
                return f"step {k} ({' '.join(step)}): {g(a).text()} does not hold"
        for a in pre.negative:
            if g(a) in state:
                return f"step {k} ({' '.join(step)}): {g(a).text()} holds (negated)"
        for e in pre.equalities:
            if (sub.get(e.left, e.left) == sub.get(e.right, e.right)) != e.positive:
                return f"step {k} ({' '.join(step)}): an (in)equality fails"
        state -= {g(a) for a in act.delete}
        state |= {g(a) for a in act.add}
    for a in problem.goal.positive:
        if a not in state:
            return f"the goal {a.text()} does not hold at the end"
    for a in problem.goal.negative:
        if a in state:
            return f"the goal (not {a.text()}) does not hold at the end"
    return None
