"""Relaxed reachability: can the goal be reached at all when delete lists are ignored?

Before the search, the planner chains forward from the initial state over the actions with
their delete lists ignored (the relaxation of the FF and HSP planners), lifted: facts are
terms, possibly with variables (a variable stands for any value), and an action applies when
each of its preconditions' conditions unifies with a reachable fact consistently. Compute
steps are not run (their outputs may be anything); a constraint is judged only when it can be
judged statically: `A = B` unifies, `A \\== B` and `dif(A, B)` fail on two equal ground terms.
So the reachable set over-approximates every real plan: a goal condition outside it has no
plan, and the planner says so at once instead of searching until a limit is hit.

    r = reachability(rules, problem)
    r.ok, r.unreachable.condition, r.unreachable.needed_by, r.message
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

from iras.dsl.model import Action, RuleSet
from iras.logic.terms import Struct, Term, Var, deref
from iras.logic.unify import Trail, can_unify, rename, undo_to, unify
from iras.planning.codesig import is_ground
from iras.planning.solver import goal_text

Key = tuple  # a term as nested tuples, variables numbered by first occurrence (variants equal)


@dataclass(frozen=True)
class Unreachable:
    """The condition no action can establish, and the chain of needs from the goal to it."""

    condition: str          # e.g. on_table(p5)
    needed_by: str          # the action (as instantiated) whose precondition it is, or "the goal"
    chain: tuple[str, ...]  # goal condition first: "mated(p5, p1) <- assemble(p5, p1)", ...
    why: str                # "no action adds on_table/1" or what its adders need first


@dataclass(frozen=True)
class Reachability:
    ok: bool                        # False: the goal is proved unreachable
    complete: bool                  # False: a limit stopped the analysis (ok is then True)
    facts: int                      # reachable facts (lifted) at the fixpoint
    unreachable: Unreachable | None = None
    reason: str = ""

    @property
    def message(self) -> str:
        u = self.unreachable
        if u is None:
            return self.reason
        return (f"no action can establish {u.condition} ({u.why}), needed by {u.needed_by}"
                + (f"; chain: {' ; '.join(u.chain)}" if len(u.chain) > 1 else ""))


def _key(t: Term) -> Key:
    nums: dict[int, int] = {}
    out: list = []
    stack = [t]
    while stack:
        x = stack.pop()
        if type(x) is tuple:                    # a closing marker
            out.append(x)
            continue
        x = deref(x)
        if type(x) is Var:
            out.append(("$v", nums.setdefault(id(x), len(nums))))
        elif type(x) is Struct:
            out.append(("$f", x.name, len(x.args)))
            stack.extend(reversed(x.args))
        else:
            out.append((type(x).__name__, x))
    return tuple(out)


def functor(t: Term) -> tuple:
    t = deref(t)
    return (t.name, len(t.args)) if type(t) is Struct else (t, 0)


def _static_ok(c: Term, trail: Trail) -> bool:
    """Judge a constraint when it can be judged without the geometry; True otherwise."""
    c = deref(c)
    if type(c) is not Struct or len(c.args) != 2:
        return True
    a, b = c.args
    if c.name == "=":
        return unify(a, b, trail)
    if c.name in ("\\==", "dif"):
        return not (is_ground(a) and is_ground(b) and _key(a) == _key(b))
    if c.name == "==" and is_ground(a) and is_ground(b):
        return _key(a) == _key(b)
    return True


def conditions(act: Action) -> list[Term]:
    return [c for p in act.preconditions for c in p.conditions]


def constraints(act: Action) -> list[Term]:
    return list(act.geometric_constraints) + [c for p in act.preconditions for c in p.geometric]


class _Facts:
    """Reachable facts by functor, deduplicated up to variable renaming."""

    def __init__(self) -> None:
        self.by_f: dict[tuple, list[Term]] = {}
        self.keys: set[Key] = set()

    def add(self, t: Term) -> bool:
        k = _key(t)
        if k in self.keys:
            return False
        self.keys.add(k)
        self.by_f.setdefault(functor(t), []).append(rename(t))
        return True

    def matching(self, t: Term) -> list[Term]:
        return self.by_f.get(functor(t), [])

    def reachable(self, t: Term) -> bool:
        return any(can_unify(f, t) for f in self.matching(t))

    def __len__(self) -> int:
        return len(self.keys)


class _Budget(Exception):
    pass


def _matches(conds: list[Term], facts: _Facts, trail: Trail, budget: list[int]
             ) -> Iterator[None]:
    """Yield once per consistent match of every condition (bindings live while suspended)."""
    stack: list[tuple[int, int, Iterator[Term]]] = []
    if not conds:
        yield None
        return
    i = 0
    stack.append((trail_len := len(trail), i, iter(facts.matching(conds[0]))))
    while stack:
        mark, i, it = stack[-1]
        undo_to(trail, mark)
        f = next(it, None)
        if f is None:
            stack.pop()
            continue
        budget[0] -= 1
        if budget[0] < 0:
            undo_to(trail, trail_len)
            raise _Budget
        if not unify(rename(f), conds[i], trail):
            continue
        if i + 1 == len(conds):
            yield None
            continue
        stack.append((len(trail), i + 1, iter(facts.matching(conds[i + 1]))))
    undo_to(trail, trail_len)


def fixpoint(rules: RuleSet, init, max_facts: int = 20_000, max_unifications: int = 2_000_000
             ) -> tuple[_Facts, bool]:
    """Return the relaxed-reachable facts and whether the fixpoint was reached within limits."""
    facts = _Facts()
    for t in init:
        facts.add(t)
    budget = [max_unifications]
    trail: Trail = []
    changed = True
    try:
        while changed:
            changed = False
            for act in rules.actions:
                m: dict = {}
                conds = [rename(c, m) for c in conditions(act)]
                cons = [rename(c, m) for c in constraints(act)]
                adds = [rename(t, m) for t in act.add_list]
                new = []
                for _ in _matches(conds, facts, trail, budget):
                    mark = len(trail)
                    if all(_static_ok(c, trail) for c in cons):
                        new.extend(rename(t) for t in adds)
                    undo_to(trail, mark)
                for t in new:
                    if facts.add(t):
                        changed = True
                        if len(facts) > max_facts:
                            return facts, False
    except _Budget:
        return facts, False
    return facts, True


def reachability(rules: RuleSet, problem, max_facts: int = 20_000) -> Reachability:
    """Check every goal condition of `problem` against the relaxed-reachable facts."""
    facts, complete = fixpoint(rules, problem.init, max_facts)
    if not complete:
        return Reachability(True, False, len(facts),
                            reason=f"relaxed reachability not decided: more than {max_facts} "
                                   f"facts or the unification budget")
    for g in problem.goals:
        if not facts.reachable(g):
            return Reachability(False, True, len(facts), _explain(rules, facts, g, problem.init),
                                reason=f"{goal_text(g)} is unreachable")
    return Reachability(True, True, len(facts))


def _explain(rules: RuleSet, facts: _Facts, goal: Term, init) -> Unreachable:
    """Walk down from an unreachable goal condition to one no action can establish: a
    condition with no adder that applies, or, where the needs close a cycle (on_table(p5)
    needs holding(p5) needs located(p5) needs on_table(p5)), the cycle's condition of a kind
    the initial state holds (on_table: the part is not on the table)."""
    walk: list[tuple[Term, str]] = [(goal, "the goal")]
    keys: list[Key] = [_key(goal)]
    cycle_at = None
    for _ in range(64):                                  # a chain longer than this: stop there
        step = _down(rules, facts, walk[-1][0], keys)
        if step is None:
            break
        if isinstance(step, int):
            cycle_at = step
            break
        act_text, cond = step
        walk.append((cond, act_text))
        keys.append(_key(cond))
    leaf = len(walk) - 1
    if cycle_at is not None:
        kinds = {functor(t) for t in init}
        held = [i for i in range(cycle_at, len(walk)) if functor(walk[i][0]) in kinds]
        leaf = held[-1] if held else leaf
    g, needed_by = walk[leaf]
    chain = tuple(f"{goal_text(walk[i][0])} <- {walk[i + 1][1]}" for i in range(leaf))
    return Unreachable(goal_text(g), needed_by, chain or (goal_text(g),),
                       _why_not(rules, g, facts))


def _adders(rules: RuleSet, g: Term) -> Iterator[tuple[Action, dict, Term]]:
    for act in rules.actions:
        for t in act.add_list:
            if functor(t) == functor(g):
                m: dict = {}
                yield act, m, rename(t, m)


def _down(rules: RuleSet, facts: _Facts, g: Term, keys: list[Key]):
    """The first adder of `g` and its unreachable condition (action text, condition); the
    index on the walk where every adder's need closes a cycle; None: no adder applies."""
    cycle = None
    for act, m, add in _adders(rules, g):
        trail: Trail = []
        if not unify(add, g, trail):
            continue
        c = _missing(rules, act, m, facts)
        if c is not None:
            k = _key(c)
            if k in keys:
                j = keys.index(k)
                cycle = j if cycle is None else min(cycle, j)
            else:
                text = goal_text(rename(act.action_term, m))
                undo_to(trail, 0)
                return text, c
        undo_to(trail, 0)
    return cycle


def _missing(rules: RuleSet, act: Action, m: dict, facts: _Facts):
    """A condition of `act` (bound as far as `m`) that is unreachable: one unreachable on its
    own, else one left unreachable by a match of all the others, preferring a condition some
    action can add (at(c), not road(a, d)). None when every condition can be met."""
    conds = [rename(c, m) for c in conditions(act)]
    for c in conds:
        if not facts.reachable(c):
            return rename(c)
    found = []
    trail: Trail = []
    for i, c in enumerate(conds):
        others = conds[:i] + conds[i + 1:]
        mark = len(trail)
        try:
            for _ in _matches(others, facts, trail, [10_000]):
                if not facts.reachable(c):
                    found.append(rename(c))
                break
        except _Budget:
            pass
        undo_to(trail, mark)
    derivable = [c for c in found if next(_adders(rules, c), None) is not None]
    return (derivable or found or [None])[0]


def _why_not(rules: RuleSet, g: Term, facts: _Facts) -> str:
    f = functor(g)
    adders = []
    for act, m, add in _adders(rules, g):
        trail: Trail = []
        if unify(add, g, trail):
            need = [goal_text(rename(c, m)) for c in conditions(act)
                    if not facts.reachable(rename(c, m))]
            adders.append(f"{goal_text(rename(act.action_term, m))} adds it but needs "
                          f"{', '.join(need) or 'a combination of reachable conditions'} first")
        undo_to(trail, 0)
    if not adders:
        return f"not in the initial state, and no action adds {f[0]}/{f[1]} with these arguments"
    return "not in the initial state; " + "; ".join(adders)
