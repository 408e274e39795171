"""Turn a complete search node into a TaskPlan record: name the planning variables, snapshot.

Planning variables are named after the Rule's variable that introduced them, numbered in plan
order (Grasp -> grasp_1, grasp_2; Pos -> pos_1 ...), as in Fig. 14.
"""

from __future__ import annotations

from iras.logic.terms import Blob, Struct, Var, deref, term_vars
from iras.planning.node import FINISH, INIT, Node
from iras.planning.plan import (
    ArcConstraint,
    Link,
    Ordering,
    PlanAction,
    PlanVariable,
    TaskPlan,
    UncertaintyEntry,
    execution_terms,
)
from iras.planning.pterm import PStruct, pvars, snapshot, text
from iras.planning.reason import goal_id_text, ordering_text, source_text
from iras.planning.solver import goal_text


class _Namer:
    """Name each variable class after a Rule variable in it, numbered in posting order."""

    def __init__(self, node: Node) -> None:
        self.node = node
        self.base: dict[int, str] = {}
        self.where: dict[int, str] = {}
        # a variable of an action's name (pickup(Object, Grasp, Pos)) names its class before
        # a variable that only occurs in a precondition
        for in_term in (True, False):
            for s in node.steps:
                t = s.term
                literal = {id(a) for a in t.args if type(a) is Var} if type(t) is Struct else set()
                for v, name in s.varobjs:
                    r = deref(v)
                    if (type(r) is Var and id(r) not in self.base and not name.startswith("_")
                            and (id(v) in literal) == in_term):
                        self.base[id(r)] = name
                        self.where[id(r)] = s.name
        self.names: dict[int, str] = {}
        self.order: list[Var] = []
        self.counts: dict[str, int] = {}
        self.blobs: dict[int, str] = {}
        self.matrices: list[tuple[str, object]] = []
        for s in node.steps:                          # posting order, as the paper numbers
            for v, _ in s.varobjs:
                r = deref(v)
                if type(r) is Var:
                    self(r)

    def __call__(self, v: Var) -> str:
        k = id(v)
        n = self.names.get(k)
        if n is None:
            base = self.base.get(k, "v").lower().lstrip("_") or "v"
            lab = self.node.store.label(v)
            if lab and all(type(x) is Blob for x in lab.values()):
                base = "fpos"                      # a pose fixed by the geometry (Fig. 14)
                first = 0
            else:
                first = 1
            self.counts[base] = self.counts.get(base, first - 1) + 1
            n = self.names[k] = f"{base}_{self.counts[base]}"
            self.order.append(v)
        return n

    def blob(self, b: Blob) -> PStruct:
        """A pose matrix is referred to as dbtm(tm_k), the paper's database transform."""
        name = self.blobs.get(id(b.obj))
        if name is None:
            name = self.blobs[id(b.obj)] = f"tm_{len(self.blobs) + 1}"
            self.matrices.append((name, b.obj))
        return PStruct("dbtm", (name,))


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
    snap = lambda t: snapshot(t, namer, namer.blob)
    topo = topological(node)
    ids = step_ids(node, topo)
    sid = ids.__getitem__
    snap = lambda t: snapshot(t, namer, namer.blob)
    steps = [node.steps[i] for i in topo]
    # name variables in plan order: action terms first, then the rest
    for s in steps:
        for v in term_vars(s.term):
            namer(v)
    actions = tuple(PlanAction(sid(s.index), s.name, snap(s.term),
                               tuple(snap(c) for c, _ in s.preconds),
                               tuple(snap(t) for t in s.adds),
                               tuple(snap(t) for t in s.deletes), s.sensing,
                               _bindings(s, snap), _execution(s)) for s in steps)
    idx = [s.index for s in steps]
    prior_to = tuple((sid(a), sid(b)) for a, b in node.order.reduction(idx))
    reasons = []
    for (a, b), why in node.order.edges.items():
        if a in (INIT,) or b in (FINISH,):
            continue
        reasons.append(Ordering(sid(a), sid(b), ordering_text(why, sid, lambda t: text(snap(t)))))
    arcs = []
    for p in node.network.pending:
        arcs.append(ArcConstraint(snap(p.term), "kinematic", source_text(p.source, sid),
                                  tuple(pvars(snap(p.term)))))
    for p in node.network.generic + node.network.unary:
        arcs.append(ArcConstraint(snap(p.term), "geometric", source_text(p.source, sid),
                                  tuple(pvars(snap(p.term)))))
    unc = tuple(UncertaintyEntry(sid(s.index), snap(k), tuple(snap(x) for x in args))
                for s in steps for k, args in s.uncertainty)
    links = tuple(Link(sid(lk.producer), snap(lk.term), sid(lk.consumer),
                       goal_id_text(goal_text(lk.goal_id), lk.consumer, sid))
                  for lk in node.links)
    nonc = tuple((snap(a), snap(b)) for a, b, _ in node.store.noncodes)
    init = tuple(snap(t) for t in node.steps[INIT].adds)
    gt = snap(goal_term) if goal_term is not None else goal
    variables = []
    for v in namer.order:
        if type(deref(v)) is not Var:
            continue
        lab = node.store.label(v)
        role = f"{namer.base.get(id(v), '?')} of {namer.where.get(id(v), 'the initial state')}"
        values = None if lab is None else tuple(snap(x) for x in lab.values())
        variables.append(PlanVariable(namer(v), values, role))
    transforms = tuple((name, _matrix(m)) for name, m in namer.matrices)
    return TaskPlan(goal=goal, transforms=transforms, goal_term=gt, actions=actions, prior_to=prior_to,
                    variables=tuple(variables), arcs=tuple(arcs), uncertainty=unc,
                    rationale=links, orderings=tuple(reasons), noncodesignations=nonc,
                    init=init, planning_seconds=seconds, stats=dict(stats or {}),
                    rules_digest=rules_digest, kb_digest=kb_digest)


__all__ = ["extract", "text"]


def _bindings(step, snap) -> tuple:
    """The Template variables of the action term and of its preconditions' conditions, by
    name, as the plan binds them (constants or planning variables)."""
    seen = {id(deref(v)) for v in term_vars(Struct("t", (step.term,) + tuple(
        c for c, _ in step.preconds)))}
    out = []
    for v, name in step.varobjs:
        if name.startswith("_"):
            continue
        r = deref(v)
        if (type(r) is Var and id(r) in seen) or (type(r) is not Var and _occurs_bound(v, step)):
            out.append((name, snap(v)))
    return tuple(out)


def _execution(step) -> tuple:
    """The step's Template execution section (primitive calls naming Template variables)."""
    act = getattr(step.action, "action", step.action)
    return execution_terms(act) if act is not None else ()


def _occurs_bound(v, step) -> bool:
    """A Template variable bound to a constant counts when it was one in the action term or
    a condition (e.g. Object = block), not a computed output such as OkGrasps."""
    return any(v is a for a in _args(step.term)) or any(
        v is a for c, _ in step.preconds for a in _args(c))


def _args(t) -> tuple:
    return t.args if type(t) is Struct else ()


def _matrix(m) -> tuple:
    try:
        return tuple(tuple(float(x) for x in row) for row in m)
    except TypeError:
        return ()
