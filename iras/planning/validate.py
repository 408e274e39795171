"""Check a TaskPlan by simulating EVERY linearisation of its partial order (STRIPS semantics).

Facts are frozen terms; a planning variable is a symbol standing for any value of its label
set. A precondition must be in the state exactly (the planner codesignated it with the fact
that establishes it). A delete is applied conservatively: it removes every fact it could
match under some instantiation of its variables that the label sets and non-codesignations
allow, so a plan is accepted only if every member of the plan family works. The goal must hold
at the end of every linearisation.

Linearisations are enumerated depth first over (executed set, state) with memoisation: two
prefixes with the same executed actions and the same state have the same futures.
"""

from __future__ import annotations

from dataclasses import dataclass

from iras.planning.plan import TaskPlan
from iras.planning.pterm import PStruct, PVar, text


@dataclass(frozen=True)
class Validation:
    ok: bool
    linearisations: int           # linearisations of the partial order (all checked)
    reason: str = ""
    states: int = 0


def conjunct_terms(t) -> list:
    out, stack = [], [t]
    while stack:
        x = stack.pop()
        if isinstance(x, PStruct) and x.name == "," and len(x.args) == 2:
            stack.extend([x.args[1], x.args[0]])
        elif isinstance(x, PStruct) and x.name == "." and len(x.args) == 2:
            items = []
            while isinstance(x, PStruct) and x.name == ".":
                items.append(x.args[0])
                x = x.args[1]
            stack.extend(reversed(items))
        else:
            out.append(x)
    return out


class _Matcher:
    def __init__(self, plan: TaskPlan) -> None:
        self.labels = {v.name: (None if v.values is None else set(v.values))
                       for v in plan.variables}
        self.nonc = set()
        for a, b in plan.noncodesignations:
            self.nonc.add((a, b))
            self.nonc.add((b, a))

    def may_match(self, pattern, fact, env: dict) -> bool:
        """Could `pattern` (variables free) equal `fact` under an allowed instantiation?"""
        stack = [(pattern, fact)]
        while stack:
            p, f = stack.pop()
            if isinstance(p, PVar):
                if p.name in env:
                    if env[p.name] != f:
                        return False
                    continue
                if isinstance(f, PVar):
                    if f == p or (p, f) not in self.nonc:
                        env[p.name] = f
                        continue
                    return False
                lab = self.labels.get(p.name)
                if (lab is not None and f not in lab) or (p, f) in self.nonc:
                    return False
                env[p.name] = f
                continue
            if isinstance(f, PVar):
                lab = self.labels.get(f.name)
                if (lab is not None and p not in lab) or (f, p) in self.nonc:
                    return False
                if isinstance(p, PStruct):
                    return False            # a compound never equals a variable's value here
                continue
            if isinstance(p, PStruct):
                if not isinstance(f, PStruct) or p.name != f.name or len(p.args) != len(f.args):
                    return False
                stack.extend(zip(p.args, f.args))
                continue
            if p != f:
                return False
        return True


def validate(plan: TaskPlan, max_states: int = 200_000) -> Validation:
    """Simulate every linearisation of `plan` from its initial state; report the first failure."""
    m = _Matcher(plan)
    acts = {a.id: a for a in plan.actions}
    preds: dict[str, set[str]] = {a.id: set() for a in plan.actions}
    for x, y in plan.prior_to:
        if x in preds and y in preds:
            preds[y].add(x)
    goals = conjunct_terms(plan.goal_term)
    start = frozenset(plan.init)
    seen: dict[tuple, int] = {}
    states = 0

    def apply(state: frozenset, a) -> frozenset | str:
        for p in a.preconditions:
            if p not in state:
                return f"{a.id} {a.text}: precondition {text(p)} does not hold"
        new = set(state)
        for d in a.deletes:
            for f in list(new):
                if m.may_match(d, f, {}):
                    new.discard(f)
        new.update(a.adds)
        return frozenset(new)

    # explicit stack: (done, state, prefix)
    stack = [(frozenset(), start, ())]
    count = count_linearisations(plan)
    while stack:
        done, state, prefix = stack.pop()
        key = (done, state)
        if key in seen:
            continue
        seen[key] = 1
        states += 1
        if states > max_states:
            return Validation(False, count, f"more than {max_states} states: too many to check",
                              states)
        if len(done) == len(acts):
            for g in goals:
                if g not in state:
                    order = " ".join(prefix)
                    return Validation(False, count, f"goal {text(g)} does not hold after {order}",
                                      states)
            continue
        for aid, a in acts.items():
            if aid in done or not preds[aid] <= done:
                continue
            nxt = apply(state, a)
            if isinstance(nxt, str):
                return Validation(False, count, f"after {' '.join(prefix) or 'the start'}: {nxt}",
                                  states)
            stack.append((done | {aid}, nxt, prefix + (aid,)))
    return Validation(True, count, "", states)


def count_linearisations(plan: TaskPlan, cap: int = 10**9) -> int:
    """Return the number of linearisations of the partial order (by dynamic programming)."""
    ids = [a.id for a in plan.actions]
    index = {a: i for i, a in enumerate(ids)}
    preds = [0] * len(ids)
    for x, y in plan.prior_to:
        if x in index and y in index:
            preds[index[y]] |= 1 << index[x]
    memo: dict[int, int] = {(1 << len(ids)) - 1: 1}

    def ways(done: int) -> int:
        # iterative over subsets reachable from `done` would be nicer; sizes here are small
        if done in memo:
            return memo[done]
        total = 0
        for i in range(len(ids)):
            if not (done >> i) & 1 and preds[i] & ~done == 0:
                total += ways(done | (1 << i))
                if total >= cap:
                    break
        memo[done] = min(total, cap)
        return memo[done]

    return ways(0)
