"""Turn a complete search node into a TaskPlan record: name the planning variables, snapshot.

Planning variables are named after the Rule's variable that introduced them, numbered in plan
order (Grasp -> grasp_1, grasp_2; Pos -> pos_1 ...), as in Fig. 14.
"""

from __future__ import annotations

from iras.logic.terms import Var, deref, term_vars
from iras.planning.node import FINISH, INIT, Node
from iras.planning.plan import (ArcConstraint, Link, Ordering, PlanAction, PlanVariable,
                                TaskPlan, UncertaintyEntry)
from iras.planning.pterm import pvars, snapshot, text
from iras.planning.solver import goal_text


class _Namer:
    def __init__(self, node: Node) -> None:
        self.base: dict[int, str] = {}
        self.where: dict[int, str] = {}
        for s in node.steps:
            for k, name in s.varnames.items():
                self.base.setdefault(k, name)
                self.where.setdefault(k, goal_text(s.action_id))
        self.names: dict[int, str] = {}
        self.order: list[Var] = []
        self.counts: dict[str, int] = {}

    def __call__(self, v: Var) -> str:
        k = id(v)
        n = self.names.get(k)
        if n is None:
            base = self.base.get(k, "v").lower().lstrip("_") or "v"
            self.counts[base] = self.counts.get(base, 0) + 1
            n = self.names[k] = f"{base}_{self.counts[base]}"
            self.order.append(v)
        return n


def topological(node: Node) -> list[int]:
    """Return the real steps in an order consistent with prior_to (earliest-posted first)."""
    order = node.order
    left = [s.index for s in node.steps[2:]]
    out: list[int] = []
    while left:
        ready = [i for i in left if not any(order.precedes(j, i) for j in left if j != i)]
        i = min(ready)
        out.append(i)
        left.remove(i)
    return out


def step_ids(node: Node, topo: list[int]) -> dict[int, str]:
    """Return the plan's action ids: a1, a2, ... in topological order; init and goal."""
    ids = {INIT: "init", FINISH: "goal"}
    ids.update({i: f"a{k + 1}" for k, i in enumerate(topo)})
    return ids


def extract(node: Node, goal: str, goal_term, seconds: float = 0.0, stats: dict | None = None,
            rules_digest: str = "", kb_digest: str = "") -> TaskPlan:
    """Return the TaskPlan of a complete node."""
    namer = _Namer(node)
    snap = lambda t: snapshot(t, namer)  # noqa: E731
    topo = topological(node)
    ids = step_ids(node, topo)
    sid = ids.__getitem__
    snap = lambda t: snapshot(t, namer)  # noqa: E731
    steps = [node.steps[i] for i in topo]
    # name variables in plan order: action terms first, then the rest
    for s in steps:
        for v in term_vars(s.term):
            namer(v)
    actions = tuple(PlanAction(sid(s.index), s.name, snap(s.term),
                               tuple(snap(c) for c, _ in s.preconds),
                               tuple(snap(t) for t in s.adds),
                               tuple(snap(t) for t in s.deletes), s.sensing) for s in steps)
    idx = [s.index for s in steps]
    prior_to = tuple((sid(a), sid(b)) for a, b in node.order.reduction(idx))
    reasons = []
    for (a, b), why in node.order.edges.items():
        if a in (INIT,) or b in (FINISH,):
            continue
        reasons.append(Ordering(sid(a), sid(b), why))
    arcs = []
    for p in node.network.pending:
        arcs.append(ArcConstraint(snap(p.term), "kinematic", p.source,
                                  tuple(pvars(snap(p.term)))))
    for p in node.network.generic + node.network.unary:
        arcs.append(ArcConstraint(snap(p.term), "geometric", p.source,
                                  tuple(pvars(snap(p.term)))))
    unc = tuple(UncertaintyEntry(sid(s.index), snap(k), tuple(snap(x) for x in args))
                for s in steps for k, args in s.uncertainty)
    links = tuple(Link(sid(lk.producer), snap(lk.term), sid(lk.consumer),
                       goal_text(lk.goal_id)) for lk in node.links)
    nonc = tuple((snap(a), snap(b)) for a, b, _ in node.store.noncodes)
    init = tuple(snap(t) for t in node.steps[INIT].adds)
    gt = snap(goal_term) if goal_term is not None else goal
    variables = []
    for v in namer.order:
        if type(deref(v)) is not Var:
            continue
        lab = node.store.label(v)
        role = f"{namer.base.get(id(v), '?')} of {namer.where.get(id(v), '?')}"
        values = None if lab is None else tuple(snap(x) for x in lab.values())
        variables.append(PlanVariable(namer(v), values, role))
    return TaskPlan(goal=goal, goal_term=gt, actions=actions, prior_to=prior_to,
                    variables=tuple(variables), arcs=tuple(arcs), uncertainty=unc,
                    rationale=links, orderings=tuple(reasons), noncodesignations=nonc,
                    init=init, planning_seconds=seconds, stats=dict(stats or {}),
                    rules_digest=rules_digest, kb_digest=kb_digest)


__all__ = ["extract", "text"]
