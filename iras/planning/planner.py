"""The assembly task planner: nonlinear, constraint posting (Sec. IV and VII; SPAR; SNLP).

A node is a partial plan (iras.planning.node). Its successors come from the topmost pending
goal (a goal with zero or one way to satisfy it goes first: ZLIFO):

1. constrain an existing planned action (or the initial state) to satisfy it: codesignate one
   of its add-list entries with the goal, order it before the consumer, record the causal link;
2. or post a new action whose Rule says it satisfies goals of this type: rename its variables,
   generate its identifiers, run its compute steps through the engine, post its geometric
   constraints (label sets, arc consistency), keep its kinematic constraints pending, and push
   its preconditions onto the GoalStack.

Every new causal link and every new step is checked against the other: a step that may come
between producer and consumer and may delete the linked goal clobbers it. Declobbering posts
constraints: demotion (before the producer), promotion (after the consumer), separation (a
non-codesignation, which also prunes label sets), or white knight (the goal goes back on the
GoalStack and must be re-established by a step after the clobberer; Sec. IV: "any goal that is
undone by the new action is moved to the GoalStack so that it can be resatisfied").

The search is depth first over these choices with chronological backtracking on one trail
(bind, then undo to a mark), inside iterative deepening on the number of steps; the node and
time limits raise PlanningError saying which limit was hit.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

from iras.dsl.model import Action, RuleSet
from iras.logic.terms import Struct, Term, Var, deref, list_to_python
from iras.logic.unify import rename
from iras.planning.codesig import mgu_pairs
from iras.planning.errors import PlanningError
from iras.planning.node import FINISH, INIT, CausalLink, Node, OpenGoal, Step, Threat
from iras.planning.reason import PostedBy, ThreatResolved
from iras.planning.solver import NoSolver, Solver, goal_text

Choice = Callable[[], bool]


@dataclass(frozen=True)
class Limits:
    max_nodes: int = 200_000
    max_seconds: float = 30.0
    max_steps: int = 400
    iteration_nodes: int = 300     # node budget of one run in the first round (+20 per step)


@dataclass(frozen=True)
class Problem:
    """What to plan: the goal conditions from the initial state, with a rule set."""

    name: str
    goals: tuple[Term, ...]
    init: tuple[Term, ...]
    goal_term: Term = None


@dataclass
class Stats:
    nodes: int = 0
    iterations: int = 0
    bound: int = 0
    compute_calls: int = 0
    seconds: float = 0.0


def functor(t: Term) -> tuple[str, int]:
    t = deref(t)
    return (t.name, len(t.args)) if type(t) is Struct else (t, 0)


def conjuncts(t: Term) -> list[Term]:
    """Split a goal term: (A, B) and [A, B] are conjunctions."""
    out, stack = [], [t]
    while stack:
        x = deref(stack.pop())
        if type(x) is Struct and x.name == "," and len(x.args) == 2:
            stack.extend([x.args[1], x.args[0]])
            continue
        items = list_to_python(x) if type(x) is Struct and x.name == "." else None
        if items is not None:
            stack.extend(reversed(items))
            continue
        out.append(x)
    return out


class Planner:
    """Plan a Problem with a RuleSet; compute steps and checks go to `solver`."""

    def __init__(self, rules: RuleSet, solver: Solver | None = None,
                 limits: Limits | None = None, select: str = "zlifo") -> None:
        self.rules = rules
        self.solver = solver if solver is not None else NoSolver()
        self.limits = limits or Limits()
        self.select = select
        self.first_bound: int | None = None
        self._goals_first = True
        self.stats = Stats()
        self._by_satisfies: dict[tuple[str, int], list[Action]] = {}
        self._by_add: dict[tuple[str, int], list[Action]] = {}
        for a in rules.actions:
            self._by_satisfies.setdefault(functor(a.satisfies), []).append(a)
            for t in a.add_list:
                lst = self._by_add.setdefault(functor(t), [])
                if a not in lst:
                    lst.append(a)
        self._ids = 0
        self.failures: dict[str, int] = {}

    # -- entry ----------------------------------------------------------------------------
    def achievers(self, f: tuple[str, int]) -> list[Action]:
        """Actions whose Rule satisfies goals of this type, then the others that add it."""
        first = self._by_satisfies.get(f, [])
        return first + [a for a in self._by_add.get(f, []) if a not in first]

    def search(self, problem: Problem) -> Node:
        """Return a complete node (no pending goals, no threats) or raise PlanningError."""
        t0 = time.perf_counter()
        self._check_reachable(problem)
        self._check_relaxed(problem)
        self._problem = problem.name
        self.stats = Stats()
        self._t0 = t0
        node = self._root(problem)
        bound = max(self._h(node), self.relaxed_estimate(problem))
        if self.first_bound is not None:
            bound = self.first_bound
        # iterative deepening on the number of steps, from the size of a relaxed plan, as a
        # schedule of restarts: an iteration whose bound is just too small can be an
        # exponential complete search, and one whose bound is too loose can wander, so each
        # run gets a node budget. Round r tries the bounds floor, floor + d, ... floor +
        # (2r + 2)d, each with both tie-breaking rules of the flaw selection (goals or threats
        # first) and a budget doubling every round; a run that exhausts its space below the
        # bound raises the floor (no plan has that few steps).
        floor, rnd = bound, 0
        while True:
            d = max(1, floor // 6)
            budget = (self.limits.iteration_nodes + 20 * floor) << rnd
            for bound in range(floor, floor + (2 * rnd + 3) * d, d):
                bound = min(bound, self.limits.max_steps)
                for goals_first in (True, False):
                    self.stats.iterations += 1
                    self.stats.bound = bound
                    self._next_bound = None
                    self._over_budget = False
                    self._goals_first = goals_first
                    if self._dfs(node, bound, budget):
                        self.stats.seconds = time.perf_counter() - t0
                        return node
                    if self._over_budget:
                        continue
                    if self._next_bound is None:            # nothing was cut: no plan at all
                        self.stats.seconds = time.perf_counter() - t0
                        raise self._exhausted(problem)
                    floor = max(floor, bound + 1)
                    break
            if floor > self.limits.max_steps or (bound >= self.limits.max_steps
                                                  and rnd > 8):
                raise PlanningError(
                    f"no plan for {problem.name} within {self.limits.max_steps} steps "
                    f"(step limit hit after {self.stats.nodes} nodes)", goal=problem.name,
                    reason="step limit")
            rnd += 1

    def relaxed_estimate(self, problem: Problem, limit: int = 2000) -> int:
        """Count the steps of a relaxed plan (deletes ignored, first achiever, no compute
        steps): the first step bound of the iterative deepening."""
        from iras.logic.unify import can_unify, rename

        achieved: list[Term] = list(problem.init)
        count = 0
        todo = list(reversed(problem.goals))
        while todo and count < limit:
            g = todo.pop()
            if any(can_unify(a, g) for a in achieved):
                continue
            acts = self.achievers(functor(g))
            if not acts:
                continue
            act = acts[0]
            mapping: dict = {}
            sat = rename(act.satisfies, mapping)
            target = sat if functor(sat) == functor(g) else next(
                rename(t, mapping) for t in act.add_list if functor(t) == functor(g))
            from iras.logic.unify import unify
            unify(target, g, [])               # bindings kept: the relaxed plan's own copy
            count += 1
            achieved.extend(rename(t, mapping) for t in act.add_list)
            for p in reversed(act.preconditions):
                todo.extend(rename(c, mapping) for c in reversed(p.conditions))
        return count

    def _root(self, problem: Problem) -> Node:
        node = Node(self.solver.check)
        node.add_step(Step(INIT, "init", "init", "init", tuple(problem.init), ()))
        finish = Step(FINISH, "finish", "finish", "finish", (), (),
                      preconds=tuple((g, "goal") for g in problem.goals))
        node.add_step(finish)
        node.order_add(INIT, FINISH, "initial state first")
        for g in reversed(problem.goals):
            node.push_goal(OpenGoal(g, FINISH, "goal"))
        return node

    # -- depth-first search on the trail ----------------------------------------------------
    def _dfs(self, node: Node, bound: int, budget: int) -> bool:
        """Depth first over the refinements, chronological backtracking on the trail."""
        self._bound = bound
        base = node.mark()
        refs = self._refinements(node)
        if refs is None:
            return True
        stack = [(node.mark(), iter(refs))]
        lim = self.limits
        stop = self.stats.nodes + budget
        while stack:
            mark, it = stack[-1]
            node.store.undo(mark)
            choice = next(it, None)
            if choice is None:
                stack.pop()
                continue
            if self.stats.nodes >= stop:
                self._over_budget = True
                break
            self.stats.nodes += 1
            if self.stats.nodes >= lim.max_nodes:
                node.store.undo(base)
                raise PlanningError(f"node limit hit: {lim.max_nodes} nodes expanded without a "
                                    f"plan (step bound {bound})", reason="node limit")
            if self.stats.nodes & 15 == 0 and time.perf_counter() - self._t0 > lim.max_seconds:
                node.store.undo(base)
                raise PlanningError(f"time limit hit: {lim.max_seconds:g} s without a plan "
                                    f"({self.stats.nodes} nodes)", reason="time limit")
            if not choice():
                continue
            f = len(node.steps) - 2 + self._h(node)
            if f > bound:
                if self._next_bound is None or f < self._next_bound:
                    self._next_bound = f
                continue
            refs = self._refinements(node)
            if refs is None:
                return True
            stack.append((node.mark(), iter(refs)))
        node.store.undo(base)
        return False

    def _refinements(self, node: Node) -> list[Choice] | None:
        """Return the successor choices of a node; None when the node is a complete plan.

        Flaw selection: a threat or goal with at most one way out first (forced); then the
        topmost goal that needs a new step (this builds the plan's structure); then, among the
        remaining threats and the goals some planned step can already satisfy, the one with
        the fewest choices (linking choices are made when the steps they choose among exist).
        """
        live, best = [], None
        for t in node.threats:
            if self._threatens(node, t.link, t.step) is None:
                continue
            live.append(t)
            n = self._count_resolutions(node, t)
            if n <= 1:
                node.set("threats", tuple(x for x in node.threats if x is not t))
                return self._resolutions(node, t)
            if best is None or n < best[0]:
                best = (n, "threat", t, None)
        if len(live) != len(node.threats):
            node.set("threats", tuple(live))
        structure = None
        if self.select == "lifo" and node.goals:
            return self._take_goal(node, len(node.goals) - 1)
        for i in range(len(node.goals) - 1, -1, -1):
            g = node.goals[i]
            n = len(self.achievers(g.f))
            existing = self._count_existing(node, g, 8)
            if existing + n <= 1:
                return self._take_goal(node, i)
            if existing == 0:
                if structure is None:
                    structure = i
            elif self.select == "sweep":
                # the earliest consumer first: resources are handed on in time order
                key = node.order.before[g.consumer].bit_count() - 100
                if best is None or key < best[0]:
                    best = (key, "goal", i, None)
            elif best is None or existing + n < best[0] or (
                    self._goals_first and existing + n == best[0]):
                best = (existing + n, "goal", i, None)
        if structure is not None:
            return self._take_goal(node, structure)
        if best is None:
            return None
        if best[1] == "goal":
            return self._take_goal(node, best[2])
        t = best[2]
        node.set("threats", tuple(x for x in node.threats if x is not t))
        return self._resolutions(node, t)

    def _take_goal(self, node: Node, i: int) -> list[Choice]:
        g = node.goals[i]
        node.set("goals", node.goals[:i] + node.goals[i + 1:])
        return self._establishers(node, g)

    # -- establishment ----------------------------------------------------------------------
    def _existing(self, node: Node, g: OpenGoal) -> list[tuple[Step, Term]]:
        f = g.f
        order, out = node.order, []
        for e, a in reversed(node.adds_by_functor.get(f, ())):
            if e.index == g.consumer or order.precedes(g.consumer, e.index):
                continue
            if any(e.index == s or order.precedes(e.index, s) for s in g.after):
                continue
            if node.store.can_unify(a, g.term):
                out.append((e, a))
        # a producer whose effect no consumer uses up yet first (a resource such as the hand or
        # the clamp is handed on, not shared); newest steps first; the initial state last
        used = {(lk.producer, functor(lk.term)) for lk in node.links
                if self._consumes(node.steps[lk.consumer], lk.term)}
        if self.select == "sweep":
            # the latest producer that may precede the consumer: hand the resource on
            out.sort(key=lambda ea: ((ea[0].index, f) in used,
                                     -order.before[ea[0].index].bit_count()))
        else:
            out.sort(key=lambda ea: ((ea[0].index, f) in used, ea[0].index == INIT))
        return out

    def _h(self, node: Node) -> int:
        """Lower estimate of the steps still to post: open goals no planned step can satisfy."""
        return sum(1 for g in node.goals if not self._has_existing(node, g))

    def _has_existing(self, node: Node, g: OpenGoal) -> bool:
        f = g.f
        order = node.order
        for e, a in node.adds_by_functor.get(f, ()):
            if e.index == g.consumer or order.precedes(g.consumer, e.index):
                continue
            if any(e.index == s or order.precedes(e.index, s) for s in g.after):
                continue
            if node.store.can_unify(a, g.term):
                return True
        return False

    @staticmethod
    def _consumes(step: Step, term: Term) -> bool:
        fs = step.delete_functors
        if fs is None:
            fs = step.delete_functors = frozenset(functor(d) for d in step.deletes)
        return functor(term) in fs

    def _count_existing(self, node: Node, g: OpenGoal, cap: int) -> int:
        f = g.f
        order, n = node.order, 0
        for e, a in node.adds_by_functor.get(f, ()):
            if e.index == g.consumer or order.precedes(g.consumer, e.index):
                continue
            if any(e.index == s or order.precedes(e.index, s) for s in g.after):
                continue
            if node.store.can_unify(a, g.term):
                n += 1
                if n >= cap:
                    return n
        return n

    def _establishers(self, node: Node, g: OpenGoal) -> list[Choice]:
        out: list[Choice] = []
        for e, a in self._existing(node, g):
            out.append(lambda e=e, a=a: self._link(node, e, a, g))
        for act in self.achievers(functor(g.term)):
            out.append(lambda act=act: self._post(node, act, g))
        if not out:
            self._fail(f"nothing achieves {goal_text(g.term)}")
        return out

    def _link(self, node: Node, e: Step, a: Term, g: OpenGoal) -> bool:
        if not node.store.unify(a, g.term) or not node.network.propagate():
            return False
        if not node.order_add(e.index, g.consumer, "causal link"):
            return False
        for s in g.after:
            if not node.order_add(s, e.index, "white knight"):
                return False
        link = CausalLink(e.index, g.term, g.consumer, g.goal_id)
        node.add_link(link)
        self._new_link_threats(node, link)
        return True

    def _post(self, node: Node, act: Action, g: OpenGoal) -> bool:
        """Post a new action: rename, run its Rule, push its preconditions (Sec. IV)."""
        step = self._instantiate(node, act)
        node.add_step(step)
        k = step.index
        if not (node.order_add(INIT, k, "initial state first")
                and node.order_add(k, FINISH, "goal last")):
            return False
        target = step.action.satisfies
        if functor(target) != functor(g.term):
            target = next(a for a in step.adds if functor(a) == functor(g.term))
        if not node.store.unify(target, g.term):
            return False
        if not self._run_rule(node, step):
            return False
        if not node.order_add(k, g.consumer, "causal link"):
            return False
        for s in g.after:
            if not node.order_add(s, k, "white knight"):
                return False
        for cond, gid in reversed(step.preconds):
            node.push_goal(OpenGoal(cond, k, gid, (), g.depth + 1))
        link = CausalLink(k, g.term, g.consumer, g.goal_id)
        node.add_link(link)
        self._new_link_threats(node, link)
        self._new_step_threats(node, step)
        return True

    def _instantiate(self, node: Node, act: Action) -> Step:
        mapping: dict[int, Var] = {}
        r = lambda t: rename(t, mapping)
        term = r(act.action_term)
        pre = []
        self._pending_rule = []
        for p in act.preconditions:
            for c in p.conditions:
                pre.append((r(c), r(p.goal_id)))
        step = Step(len(node.steps), act.name, term, r(act.action_id),
                    tuple(r(t) for t in act.add_list), tuple(r(t) for t in act.delete_list),
                    tuple(pre),
                    tuple((r(u.kind), tuple(r(x) for x in u.args)) for u in act.uncertainty_checks),
                    action=act)
        step.rule = (  # type: ignore[attr-defined]
            r(act.satisfies), [r(v) for v in act.identifiers],
            [(c.label, r(c.goal)) for c in act.computations],
            [r(t) for t in act.geometric_constraints],
            [(r(p.goal_id), [r(t) for t in p.geometric], [r(t) for t in p.kinematic])
             for p in act.preconditions])
        step.action = _Renamed(act, step.rule[0])
        step.varobjs = [(mapping[id(v)], name) for name, v in act.varnames.items()
                        if id(v) in mapping]
        step.varnames = {id(mapping[id(v)]): name for name, v in act.varnames.items()
                         if id(v) in mapping}
        return step

    def _run_rule(self, node: Node, step: Step) -> bool:
        s = node.store
        _, idents, computes, geometric, pre = step.rule  # type: ignore[attr-defined]
        for j, v in enumerate(idents):
            is_action = v is deref(step.action_id) or v is step.action_id
            name = f"a{step.index - 1}" if is_action else f"g{step.index - 1}_{j}"
            if not s.unify(v, name):
                return False
        if type(deref(step.action_id)) is Var:
            s.unify(step.action_id, f"a{step.index - 1}")
        for label, goal in computes:
            self.stats.compute_calls += 1
            try:
                sol = self.solver.solve(goal)
            except PlanningError as exc:
                raise PlanningError(f"cannot achieve {self._problem}: {step.name}: cannot "
                                    f"{label or 'compute'}: {exc}", goal=self._problem,
                                    reason=exc.reason) from None
            if sol is None or not s.unify(goal, sol):
                self._fail(f"{step.name}: cannot {label or 'compute'}: {goal_text(goal)} has "
                           f"no solution")
                return False
        src = PostedBy(step.index)
        for c in geometric:
            if not node.network.post(c, src):
                self._fail(f"{step.name}: geometric constraint {goal_text(c)} is unsatisfiable")
                return False
        for gid, geo, kin in pre:
            for c in geo:
                if not node.network.post(c, PostedBy(step.index, goal_text(gid))):
                    self._fail(f"{step.name}: geometric constraint {goal_text(c)} is "
                               f"unsatisfiable")
                    return False
            for c in kin:
                node.network.post_kinematic(c, PostedBy(step.index, goal_text(gid)))
        return True

    # -- threats ----------------------------------------------------------------------------
    def _threatens(self, node: Node, link: CausalLink, k: int) -> Term | None:
        if k in (link.producer, link.consumer, INIT) or id(link) not in node.live:
            return None
        order = node.order
        if order.precedes(k, link.producer) or order.precedes(link.consumer, k):
            return None
        f = functor(link.term)
        for d in node.steps[k].deletes:
            if functor(d) == f and node.store.can_unify(d, link.term):
                return d
        return None

    def _new_link_threats(self, node: Node, link: CausalLink) -> None:
        new = []
        for s in node.steps:
            d = self._threatens(node, link, s.index)
            if d is not None:
                new.append(Threat(link, s.index, d))
        if new:
            node.set("threats", node.threats + tuple(new))

    def _new_step_threats(self, node: Node, step: Step) -> None:
        if not step.deletes:
            return
        new = []
        for link in node.links:
            d = self._threatens(node, link, step.index)
            if d is not None:
                new.append(Threat(link, step.index, d))
        if new:
            node.set("threats", node.threats + tuple(new))

    def _count_resolutions(self, node: Node, t: Threat) -> int:
        """Count the ways out of a threat, cheaply (white knights only when it matters)."""
        link, k, order = t.link, t.step, node.order
        n = (k != link.consumer and not order.precedes(k, link.consumer)) + \
            (link.producer != INIT and not order.precedes(link.producer, k))
        n += len(mgu_pairs(t.delete, link.term) or [])
        if n >= 2:
            return n
        g = OpenGoal(link.term, link.consumer, link.goal_id, (k,))
        n += sum(1 for w, _ in self._existing(node, g) if w.index != link.producer)
        return n

    def _resolutions(self, node: Node, t: Threat) -> list[Choice]:
        link, k = t.link, t.step
        why = f"{goal_text(node.steps[k].action_id)} clobbers {goal_text(link.term)}"

        def resolved(kind: str) -> ThreatResolved:
            return ThreatResolved(kind, k, link.producer, link.consumer, link.term)

        def demote() -> bool:
            ok = node.order_add(k, link.producer, resolved("demotion"))
            return ok and self._recheck(node, t)

        def promote() -> bool:
            ok = node.order_add(link.consumer, k, resolved("promotion"))
            return ok and self._recheck(node, t)

        out: list[Choice] = []
        order = node.order
        if k != link.consumer and not order.precedes(k, link.consumer):
            out.append(promote)
        if link.producer != INIT and not order.precedes(link.producer, k):
            out.append(demote)
        # try first the side the clobberer already leans to: fewer steps before it than before
        # the producer means it probably comes earlier
        if len(out) == 2 and order.before[k].bit_count() < \
                order.before[link.producer].bit_count():
            out.reverse()
        for v, val in mgu_pairs(t.delete, link.term) or []:
            def separate(v=v, val=val) -> bool:
                node.note("separation", (v, val, why))
                return node.store.separate(v, val, f"separation: {why}") and \
                    node.network.propagate() and self._recheck(node, t)
            out.append(separate)

        # white knight (TWEAK): an existing step w that asserts the condition, placed after the
        # clobberer and before the consumer, takes over the causal link
        for w, a in self._existing(node, OpenGoal(link.term, link.consumer, link.goal_id, (k,))):
            if w.index == link.producer:
                continue

            def white_knight(w=w, a=a) -> bool:
                if not node.store.unify(a, link.term) or not node.network.propagate():
                    return False
                if not (node.order_add(k, w.index, resolved("white knight"))
                        and node.order_add(w.index, link.consumer, "causal link")):
                    return False
                new = CausalLink(w.index, link.term, link.consumer, link.goal_id)
                node.remove_link(link)
                node.add_link(new)
                node.note("white knight", (link, k, w.index))
                self._new_link_threats(node, new)
                return True

            out.append(white_knight)
        return out

    def _recheck(self, node: Node, t: Threat) -> bool:
        d = self._threatens(node, t.link, t.step)
        if d is not None:
            node.set("threats", node.threats + (Threat(t.link, t.step, d),))
        return True

    # -- errors -----------------------------------------------------------------------------
    def _fail(self, reason: str) -> None:
        self.failures[reason] = self.failures.get(reason, 0) + 1

    def _exhausted(self, problem: Problem) -> PlanningError:
        if self.failures:
            reason = max(self.failures, key=self.failures.get)
            return PlanningError(f"cannot achieve {problem.name}: {reason}", goal=problem.name,
                                 reason=reason)
        return PlanningError(f"cannot achieve {problem.name}: every refinement fails "
                             f"({self.stats.nodes} nodes)", goal=problem.name,
                             reason="search space exhausted")

    def _check_relaxed(self, problem: Problem) -> None:
        """Fail at once when the goal is unreachable even with delete lists ignored."""
        from iras.planning.relaxed import reachability

        r = reachability(self.rules, problem)
        self.reachability = r
        if not r.ok:
            raise PlanningError(f"cannot achieve {problem.name}: {r.message}",
                                goal=problem.name, reason="unreachable")

    def _check_reachable(self, problem: Problem) -> None:
        """Fail early, by name, on a goal no action and no initial fact can ever achieve."""
        have = {functor(f) for f in problem.init}
        for fs in self._by_add.values():
            for a in fs:
                have.update(functor(t) for t in a.add_list)
        seen: set = set()
        todo = [(g, goal_text(g)) for g in problem.goals]
        while todo:
            g, top = todo.pop()
            f = functor(g)
            if f in seen:
                continue
            seen.add(f)
            if f not in have:
                raise PlanningError(
                    f"cannot achieve {goal_text(g)}: no action achieves {f[0]}/{f[1]}"
                    + ("" if goal_text(g) == top else f" (needed for {top})"),
                    goal=f"{f[0]}/{f[1]}", reason="no achiever")
            for a in self.achievers(f):
                for p in a.preconditions:
                    todo.extend((c, top) for c in p.conditions)


class _Renamed:
    """The posted action with its renamed satisfies pattern (the Rule's goal)."""

    def __init__(self, action: Action, satisfies: Term) -> None:
        self.action = action
        self.satisfies = satisfies
        self.name = action.name
