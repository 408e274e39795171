"""The task planner's entry points: plan an assembly goal (kb/goals.pl) or an example problem.

    plan = plan_assembly("peg_in_hole")          # engine + geometry + rules/, cached on disk
    plan = plan_problem(rules, problem)          # any rule set, e.g. rules/examples/

Start-up (engine, geometry predicates, rule files) happens once per process in `context()`;
the per-plan time (TaskPlan.planning_seconds) leaves it out. A rule set whose atoms name kb
things the kb does not have (a pose class peg_upright) is refused before any planning, with
the located messages `iras check` prints (iras.dsl.kbcheck).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from iras.dsl.model import RuleSet
from iras.logic.terms import Struct, Term, Var, deref, list_to_python
from iras.planning.cache import PlanCache, plan_key
from iras.planning.errors import PlanningError
from iras.planning.extract import extract
from iras.planning.plan import TaskPlan
from iras.planning.planner import Limits, Planner, Problem, conjuncts
from iras.planning.sensing import check_goal_objects, mark_sensing
from iras.planning.solver import EngineSolver, NoSolver, Solver, goal_text


@dataclass
class Context:
    """An engine with the geometry predicates, kb facts, goals and a rule set loaded."""

    engine: Any
    rules: RuleSet
    kb_digest: str
    startup_seconds: float


_CONTEXTS: dict[str, tuple[tuple, Context]] = {}


def _fingerprint(rules_dir: str | Path | None) -> tuple:
    """Names, sizes and modification times of the rule files: a change rebuilds the context."""
    from iras.dsl.loader import default_rules_dir, rule_files

    files = rule_files(rules_dir if rules_dir is not None else default_rules_dir())
    out = []
    for f in files:
        try:
            st = f.stat()
            out.append((str(f), st.st_size, st.st_mtime_ns))
        except OSError:
            out.append((str(f), -1, -1))
    return tuple(out)


def current_kb_digest(kb_dir: str | Path | None = None) -> str:
    """The kb digest now (a kb file edit changes it, and so the plan cache key)."""
    from iras.kb.loader import kb_digest

    return kb_digest(kb_dir)


def check_kb_names(rules: RuleSet, kb_dir: str | Path | None = None) -> None:
    """Refuse a rule set whose kb-typed atoms name things the kb does not have."""
    from iras.dsl.errors import RuleSemanticError
    from iras.dsl.kbcheck import check_kb_atoms, kb_names

    kb = None
    if kb_dir is not None:
        from iras.kb.loader import get_kb

        kb = get_kb(kb_dir)
    problems = [q for q in check_kb_atoms(rules, kb_names(kb)) if q.severity == "error"]
    if problems:
        raise RuleSemanticError(problems)


def context(rules_dir: str | Path | None = None, kb_dir: str | Path | None = None) -> Context:
    """Return the (process-wide, per rules and kb folder) planning context, built on first use
    and rebuilt when a rule file changes; `kb_dir` None: the package's kb/."""
    key = (str(Path(rules_dir).resolve()) if rules_dir is not None else "") + "|" + \
        (str(Path(kb_dir).resolve()) if kb_dir is not None else "")
    fp = _fingerprint(rules_dir)
    entry = _CONTEXTS.get(key)
    ctx = entry[1] if entry is not None and entry[0] == fp else None
    if ctx is None:
        t0 = time.perf_counter()
        from iras.dsl.session import session

        engine = session(rules_dir, kb=kb_dir if kb_dir is not None else True)
        check_kb_names(engine.ruleset, kb_dir)
        ctx = Context(engine, engine.ruleset, current_kb_digest(kb_dir),
                      time.perf_counter() - t0)
        _CONTEXTS[key] = (fp, ctx)
    return ctx


def first_goal(engine) -> str:
    """Return the name of the first goal(Name, Goal) clause of kb/goals.pl."""
    for s in engine.solve(Struct("goal", (Var(), Var()))):
        return str(deref(s.args[0]))
    raise PlanningError("kb/goals.pl names no goal", reason="unknown goal")


def assembly_problem(goal: str | Term, engine, name: str | None = None,
                     init: list | None = None) -> Problem:
    """Return the Problem for a goal name of kb/goals.pl (or a goal term), with its initial
    state: `init` when given (a goal file's own initial_state/2), else initial_state/2 of
    kb/goals.pl (for a bare goal term, the first one: peg-in-hole's)."""
    if isinstance(goal, str):
        g = Var()
        sols = list(engine.solve(Struct("goal", (goal, g))))
        if not sols:
            known = sorted({str(deref(s.args[0])) for s in engine.solve(
                Struct("goal", (Var(), Var())))})
            raise PlanningError(f"unknown goal '{goal}' (known: {', '.join(known) or 'none'})",
                                goal=goal, reason="unknown goal")
        term, name = sols[0].args[1], goal
        state_name = goal
    else:
        term, name, state_name = goal, name or goal_text(goal), None
    if init is not None:
        return Problem(name, tuple(conjuncts(term)), tuple(init), term)
    init = []
    names = [state_name] if state_name else []
    names += [deref(s.args[0]) for s in engine.solve(Struct("initial_state", (Var(), Var())))]
    for n in names:
        sols = list(engine.solve(Struct("initial_state", (n, Var()))))
        if sols:
            init = list_to_python(sols[0].args[1]) or []
            break
    return Problem(name, tuple(conjuncts(term)), tuple(init), term)


def plan_problem(rules: RuleSet, problem: Problem, solver: Solver | None = None,
                 limits: Limits | None = None, kb_digest: str = "") -> TaskPlan:
    """Plan `problem` with `rules` (no cache) and return the TaskPlan."""
    planner = Planner(rules, solver or NoSolver(), limits)
    node = planner.search(problem)
    mark_sensing(node)
    st = planner.stats
    stats = {"nodes": st.nodes, "iterations": st.iterations, "step_bound": st.bound,
             "compute_calls": st.compute_calls}
    return extract(node, problem.name, problem.goal_term, st.seconds, stats, rules.digest,
                   kb_digest)


def plan_assembly(goal: str | Term | None = None, rules_dir: str | Path | None = None,
                  cache: PlanCache | bool | None = True, limits: Limits | None = None,
                  name: str | None = None, init: list | None = None,
                  kb_dir: str | Path | None = None) -> TaskPlan:
    """Plan an assembly goal with the shipped actions and the kb; reuse a cached plan.

    `goal` is a goal name of kb/goals.pl (default: its first goal) or a goal term (then `name`
    names it); `init` an initial state that replaces the kb's (a goal file's)."""
    ctx = context(rules_dir, kb_dir)
    if goal is None:
        goal = first_goal(ctx.engine)
    problem = assembly_problem(goal, ctx.engine, name, init)
    kb_now = current_kb_digest() if kb_dir is None else current_kb_digest(kb_dir)
    text = goal_text(problem.goal_term)
    if init is not None:             # the state is part of the question: part of the key
        text += " from " + ", ".join(goal_text(f) for f in problem.init)
    key = plan_key(text, ctx.rules.digest, kb_now)
    store = cache if isinstance(cache, PlanCache) else (PlanCache() if cache else None)
    if store is not None:
        hit = store.load(key)
        if hit is not None:
            return hit
    check_goal_objects(problem)
    plan = plan_problem(ctx.rules, problem, EngineSolver(ctx.engine), limits, kb_now)
    plan = plan.with_stats(stats={**plan.stats, "startup_seconds": ctx.startup_seconds})
    if store is not None:
        store.store(key, plan)
    return plan


def plan_example(rules: RuleSet, goal: str | Term, limits: Limits | None = None,
                 name: str | None = None, init: list | None = None) -> TaskPlan:
    """Plan a goal of an example rule file (its own init/1 and goal/2 clauses); a goal term
    is titled `name` when given, and `init` replaces the file's init/1 facts."""
    from iras.planning.problem import example_problem

    return plan_problem(rules, example_problem(rules, goal, name, init), None, limits)
