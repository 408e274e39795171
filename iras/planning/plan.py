"""The TaskPlan record: what the task planner hands the execution planner (Sec. VII, Fig. 14).

A plan family, not one plan: partially ordered actions (sensory requests included) whose
parameters are bound or are planning variables; the prior_to DAG; the label set of each
planning variable (Fig. 14(b)); the arc constraints left pending for the execution planner
(kinematic: reachable, mate_reachable); the uncertainty checks (not evaluated here, Sec. VI);
and the rationale (which action satisfied which goal; why each ordering exists).

Frozen records of frozen terms (iras.planning.pterm): it prints like Fig. 14 and round-trips
through JSON.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from typing import Any

from iras.planning.pterm import PStruct, PTerm, from_json, text, to_json


@dataclass(frozen=True)
class PlanAction:
    id: str
    name: str
    term: PTerm
    preconditions: tuple[PTerm, ...] = ()
    adds: tuple[PTerm, ...] = ()
    deletes: tuple[PTerm, ...] = ()
    sensing: bool = False
    # the Template's variables as bound in the plan, by name: {Object: block, Grasp: grasp_2,
    # Pos: pos_2} (those of the action term and of its preconditions' conditions)
    bindings: tuple[tuple[str, PTerm], ...] = ()
    # the Template's execution section: motion primitives, each naming Template variables by
    # name, e.g. move_above('Grasp', 'Pos') (the values are the bindings above)
    execution: tuple[PTerm, ...] = ()

    @property
    def text(self) -> str:
        return text(self.term)

    def binding(self, name: str, default: PTerm | None = None) -> PTerm | None:
        """The plan's value (a term or a planning variable) of Template variable `name`."""
        for n, v in self.bindings:
            if n == name:
                return v
        return default


@dataclass(frozen=True)
class PlanVariable:
    """A planning variable and its label set; values None: unknown until sensed (a pose)."""

    name: str
    values: tuple[PTerm, ...] | None
    role: str = ""          # the Rule's variable name and the action that introduced it

    def label_text(self, limit: int | None = None) -> str:
        if self.values is None:
            return "unknown until sensed"
        vals = [text(v) for v in self.values]
        more = ""
        if limit is not None and len(vals) > limit:
            vals, more = vals[:limit], ", ..."
        return "{" + ", ".join(vals) + more + "}"


@dataclass(frozen=True)
class ArcConstraint:
    """A constraint on the arcs of the variable network, pending for the execution planner."""

    term: PTerm
    kind: str               # "kinematic" (reachable, mate_reachable) | "geometric"
    source: str             # the goal id / action id that posted it
    variables: tuple[str, ...] = ()
    status: str = "pending"


@dataclass(frozen=True)
class UncertaintyEntry:
    action: str
    kind: PTerm
    args: tuple[PTerm, ...]
    status: str = "not evaluated"


@dataclass(frozen=True)
class Link:
    """Rationale: `producer` satisfies `condition` needed by `consumer` (causal link)."""

    producer: str
    condition: PTerm
    consumer: str
    goal_id: str = ""


@dataclass(frozen=True)
class Ordering:
    before: str
    after: str
    reason: str


@dataclass(frozen=True)
class TaskPlan:
    goal: str
    goal_term: PTerm
    actions: tuple[PlanAction, ...]
    prior_to: tuple[tuple[str, str], ...]            # transitive reduction over action ids
    variables: tuple[PlanVariable, ...]
    arcs: tuple[ArcConstraint, ...] = ()
    uncertainty: tuple[UncertaintyEntry, ...] = ()
    rationale: tuple[Link, ...] = ()
    orderings: tuple[Ordering, ...] = ()              # every direct ordering with its reason
    noncodesignations: tuple[tuple[PTerm, PTerm], ...] = ()
    init: tuple[PTerm, ...] = ()
    planning_seconds: float = 0.0
    stats: dict = field(default_factory=dict, compare=False, hash=False)
    rules_digest: str = ""
    kb_digest: str = ""
    transforms: tuple[tuple[str, tuple], ...] = ()    # dbtm(name) -> 4x4 pose (rows)

    def transform(self, name: str):
        """Return the 4x4 pose a dbtm(name) stands for, as a numpy array."""
        import numpy as np

        for n, m in self.transforms:
            if n == name:
                return np.array(m)
        raise KeyError(name)

    # -- access ---------------------------------------------------------------------------
    def action(self, action_id: str) -> PlanAction:
        for a in self.actions:
            if a.id == action_id:
                return a
        raise KeyError(action_id)

    def variable(self, name: str) -> PlanVariable:
        for v in self.variables:
            if v.name == name:
                return v
        raise KeyError(name)

    def names(self) -> list[str]:
        return [a.name for a in self.actions]

    def precedes(self, a: str, b: str) -> bool:
        """Return whether prior_to(a, b) holds in the transitive closure."""
        succ: dict[str, list[str]] = {}
        for x, y in self.prior_to:
            succ.setdefault(x, []).append(y)
        seen, stack = set(), [a]
        while stack:
            for y in succ.get(stack.pop(), []):
                if y == b:
                    return True
                if y not in seen:
                    seen.add(y)
                    stack.append(y)
        return False

    def with_stats(self, **kw: Any) -> TaskPlan:
        from dataclasses import replace

        return replace(self, **kw)

    # -- printing -------------------------------------------------------------------------
    def format(self, limit: int | None = 6) -> str:
        """Return the plan as text laid out like Fig. 14 (a) and (b)."""
        out = [(f"Task plan for {self.goal}: {len(self.actions)} actions, "
               f"{len(self.prior_to)} prior_to constraints")]
        out.append("(a) planned actions and prior_to constraints")
        for a in self.actions:
            tag = "  [sensory request]" if a.sensing else ""
            out.append(f"  {a.id:<4} {a.text}{tag}")
        for x, y in self.prior_to:
            out.append(f"  prior_to({x}, {y})")
        out.append("(b) constraint network")
        w = max([len(v.name) for v in self.variables] + [8])
        out.append(f"  {'variable':<{w}}  its label set")
        for v in self.variables:
            out.append(f"  {v.name:<{w}}  {v.label_text(limit)}")
        if self.noncodesignations:
            out.append("  non-codesignations: " + ", ".join(
                f"{text(a)} \\= {text(b)}" for a, b in self.noncodesignations))
        if self.arcs:
            out.append("  arcs (pending, for the execution planner):")
            for c in self.arcs:
                out.append(f"    {text(c.term)}  [{c.kind}, from {c.source}]")
        if self.uncertainty:
            out.append("uncertainty checks:")
            for u in self.uncertainty:
                args = ", ".join(text(x) for x in u.args)
                out.append(f"  {u.action}: uncertainty_check({text(u.kind)}, [{args}])  "
                           f"{u.status}")
        return "\n".join(out)

    def __str__(self) -> str:
        return self.format()

    # -- JSON -----------------------------------------------------------------------------
    def to_dict(self) -> dict:
        return {
            "goal": self.goal,
            "goal_term": to_json(self.goal_term),
            "goal_text": text(self.goal_term),
            "actions": [{"id": a.id, "name": a.name, "text": a.text, "term": to_json(a.term),
                         "preconditions": [to_json(t) for t in a.preconditions],
                         "adds": [to_json(t) for t in a.adds],
                         "deletes": [to_json(t) for t in a.deletes],
                         "sensing": a.sensing,
                         "bindings": {n: to_json(v) for n, v in a.bindings},
                         "execution": [to_json(t) for t in a.execution]}
                        for a in self.actions],
            "prior_to": [[x, y] for x, y in self.prior_to],
            "variables": {v.name: None if v.values is None else [text(x) for x in v.values]
                          for v in self.variables},
            "variable_records": [{"name": v.name, "role": v.role,
                                  "values": None if v.values is None
                                  else [to_json(x) for x in v.values]}
                                 for v in self.variables],
            "arcs": [{"term": to_json(c.term), "text": text(c.term), "kind": c.kind,
                      "source": c.source, "variables": list(c.variables), "status": c.status}
                     for c in self.arcs],
            "uncertainty_checks": [{"action": u.action, "kind": to_json(u.kind),
                                    "args": [to_json(x) for x in u.args], "status": u.status}
                                   for u in self.uncertainty],
            "rationale": [{"producer": r.producer, "condition": to_json(r.condition),
                           "text": text(r.condition), "consumer": r.consumer,
                           "goal_id": r.goal_id} for r in self.rationale],
            "orderings": [{"before": o.before, "after": o.after, "reason": o.reason}
                          for o in self.orderings],
            "noncodesignations": [[to_json(a), to_json(b)] for a, b in self.noncodesignations],
            "init": [to_json(t) for t in self.init],
            "planning_seconds": self.planning_seconds,
            "stats": self.stats,
            "rules_digest": self.rules_digest,
            "kb_digest": self.kb_digest,
            "transforms": {n: [list(r) for r in m] for n, m in self.transforms},
        }

    def to_json(self, indent: int | None = 2) -> str:
        return json.dumps(self.to_dict(), indent=indent)

    @classmethod
    def from_dict(cls, d: dict) -> TaskPlan:
        tup = lambda xs: tuple(from_json(x) for x in xs)
        return cls(
            goal=d["goal"], goal_term=from_json(d["goal_term"]),
            actions=tuple(PlanAction(a["id"], a["name"], from_json(a["term"]),
                                     tup(a["preconditions"]), tup(a["adds"]), tup(a["deletes"]),
                                     a["sensing"],
                                     tuple((n, from_json(v))
                                           for n, v in a.get("bindings", {}).items()),
                                     tup(a.get("execution", [])))
                          for a in d["actions"]),
            prior_to=tuple((x, y) for x, y in d["prior_to"]),
            variables=tuple(PlanVariable(v["name"], None if v["values"] is None
                                         else tup(v["values"]), v["role"])
                            for v in d["variable_records"]),
            arcs=tuple(ArcConstraint(from_json(c["term"]), c["kind"], c["source"],
                                     tuple(c["variables"]), c["status"]) for c in d["arcs"]),
            uncertainty=tuple(UncertaintyEntry(u["action"], from_json(u["kind"]),
                                               tup(u["args"]), u["status"])
                              for u in d["uncertainty_checks"]),
            rationale=tuple(Link(r["producer"], from_json(r["condition"]), r["consumer"],
                                 r["goal_id"]) for r in d["rationale"]),
            orderings=tuple(Ordering(o["before"], o["after"], o["reason"])
                            for o in d["orderings"]),
            noncodesignations=tuple((from_json(a), from_json(b))
                                    for a, b in d["noncodesignations"]),
            init=tup(d["init"]), planning_seconds=d["planning_seconds"],
            stats=d.get("stats", {}), rules_digest=d.get("rules_digest", ""),
            kb_digest=d.get("kb_digest", ""),
            transforms=tuple((n, tuple(tuple(r) for r in m))
                             for n, m in d.get("transforms", {}).items()))

    @classmethod
    def from_json(cls, s: str) -> TaskPlan:
        return cls.from_dict(json.loads(s))


def execution_terms(action) -> tuple[PTerm, ...]:
    """Return a rule-set Action's execution section with each argument replaced by the name
    of the Template variable it is (a PStruct of atoms; an atom for a primitive without)."""
    from iras.logic.terms import Struct, deref

    names = {id(v): n for n, v in action.varnames.items()}
    out: list[PTerm] = []
    for t in getattr(action, "execution", ()):
        t = deref(t)
        if type(t) is Struct:
            out.append(PStruct(t.name, tuple(names.get(id(deref(x)), "_") for x in t.args)))
        else:
            out.append(str(t))
    return tuple(out)
