"""Arc constraints evaluated through the engine, and arc consistency (Sec. VIII, item 2).

"Apply reachability and other such criteria to the objects located by the sensors. Invocation
of the reachability criteria will generate arc constraints, as shown already in Fig. 14(c)."

Every constraint a Template posted (TaskPlan.arcs, and those of the actions the execution
planner adds, see iras.execution.templates) is a term over planning variables, e.g.
`reachable(grasp_2, pos_2, 0.08)`. Once every variable but one is known (a pose after sensing;
a fixture pose dbtm(tm_k) of the plan; a singleton label set), the term is called through the
engine over the label set of the one left (the grasp): `Engine.filter_labels`, which uses a
foreign predicate's batch form when it has one and calls the goal once per label otherwise
(a constraint defined in Prolog in a .rules file). Nothing here knows which predicate a rule
names or which action posted it.

Arc consistency: a grasp is named in the frame of the pose it is used at, so for a symmetric
part one physical grasp has several names (iras.geometry.grasps.grasp_classes). The constraints
on the pose an action starts from keep names; the others (where the grasp is needed later)
keep classes; a name is permissible when every constraint on its variable admits it so.

What the data is:
  Values = dict[VarName, np.ndarray | str]    # poses (world_from_object) and bound grasps
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from iras.logic.terms import Blob, Struct, Var
from iras.planning.pterm import PStruct, PTerm, PVar, pvars, text


@dataclass(frozen=True)
class Constraint:
    """One arc constraint: the term the rule posted, who posted it, its variables."""

    term: PTerm
    source: str
    variables: tuple[str, ...]
    kind: str = "kinematic"

    @property
    def text(self) -> str:
        return text(self.term)


@dataclass(frozen=True)
class Arc:
    """An evaluated arc constraint of Fig. 14(c): the labels of `var` it admits."""

    var: str
    constraint: str          # the term as text
    source: str
    allowed: tuple[str, ...]
    tried: int
    variables: tuple[str, ...] = ()
    labels: tuple[str, ...] = ()     # the labels it was evaluated over


class NotReady(Exception):
    """A constraint still has more than one unknown variable."""


class ConstraintError(Exception):
    """Evaluating a constraint raised an error (the message names the constraint)."""


def _value_term(v: Any):
    if isinstance(v, np.ndarray):
        return Blob(np.asarray(v, dtype=float))
    return v


class Evaluator:
    """Evaluate constraints through an engine with the plan's fixed transforms (dbtm)."""

    def __init__(self, engine, transforms: dict[str, np.ndarray], fixed: dict[str, Any]):
        self.engine = engine
        self.transforms = transforms
        self.fixed = fixed          # variables the plan itself binds (singleton label sets)

    def known(self, name: str, values: dict) -> Any:
        if name in values:
            return values[name]
        return self.fixed.get(name)

    def to_goal(self, t: PTerm, values: dict, free: str) -> tuple[Any, Var]:
        """The engine goal of t with every variable but `free` bound; NotReady otherwise."""
        label = Var()

        def conv(x):
            if isinstance(x, PVar):
                if x.name == free:
                    return label
                v = self.known(x.name, values)
                if v is None:
                    raise NotReady(x.name)
                return conv(v) if isinstance(v, (PStruct, PVar)) else _value_term(v)
            if isinstance(x, PStruct):
                if x.name == "dbtm" and len(x.args) == 1 and x.args[0] in self.transforms:
                    return Blob(self.transforms[x.args[0]])
                return Struct(x.name, tuple(conv(a) for a in x.args))
            return x

        return conv(t), label

    def ready(self, c: Constraint, values: dict, free: str) -> bool:
        return all(v == free or self.known(v, values) is not None for v in c.variables)

    def admitted(self, c: Constraint, values: dict, free: str, labels: list[str]) -> list[str]:
        """The labels of `free` for which c holds (every other variable known)."""
        goal, var = self.to_goal(c.term, values, free)
        try:
            return [str(x) for x in self.engine.filter_labels(goal, var, list(labels))]
        except Exception as exc:   # a Prolog error, a limit, a foreign predicate's exception
            raise ConstraintError(f"constraint {c.text} (from {c.source}): "
                                  f"{type(exc).__name__}: {exc}") from exc


@dataclass(frozen=True)
class Permissible:
    """Arc consistency for one grasp variable at one action."""

    names: tuple[str, ...]           # usable now (names in the frame of the action's pose)
    here: tuple[str, ...]            # admitted by the constraints on the action's own poses
    there: tuple[str, ...]           # admitted (by class) by every later constraint
    arcs: tuple[Arc, ...]
    later: tuple[Constraint, ...]    # the constraints on where the grasp is needed


def consistent(ev: Evaluator, constraints: list[Constraint], var: str, own: set[str],
               values: dict, domain: list[str], classes: dict[str, str],
               universe: list[str] | None = None) -> Permissible:
    """Filter `domain` (names of var) by every ready constraint on var.

    Constraints that mention one of `own` (the poses the acting action uses) must admit the
    name itself; the others admit classes (the grasp is renamed where it is used). The later
    constraints are evaluated over `universe` (default: every name in the domain's classes).
    """
    on_var = [c for c in constraints if var in c.variables]
    local = [c for c in on_var if own & set(c.variables) and ev.ready(c, values, var)]
    later = [c for c in on_var if not own & set(c.variables) and ev.ready(c, values, var)]
    arcs: list[Arc] = []
    here = list(domain)
    for c in local:
        ok = ev.admitted(c, values, var, here)
        arcs.append(Arc(var, c.text, c.source, tuple(ok), len(here), c.variables, tuple(here)))
        here = ok
    dom_cls = {classes[n] for n in domain}
    wide = universe if universe is not None else [n for n in classes if classes[n] in dom_cls]
    there = list(wide)
    there_cls = {classes[n] for n in there}
    for c in later:
        ok = ev.admitted(c, values, var, there)
        arcs.append(Arc(var, c.text, c.source, tuple(ok), len(there), c.variables, tuple(there)))
        there_cls &= {classes[n] for n in ok}
        there = [n for n in there if classes[n] in there_cls]
    names = [n for n in here if classes[n] in there_cls]
    return Permissible(tuple(names), tuple(here), tuple(there), tuple(arcs), tuple(later))


def plan_constraints(task_plan) -> list[Constraint]:
    """The task plan's pending arc constraints as Constraint records."""
    return [Constraint(c.term, c.source, tuple(c.variables) or tuple(pvars(c.term)), c.kind)
            for c in task_plan.arcs]


def fixed_values(task_plan) -> dict[str, Any]:
    """Planning variables whose label set has one value: bound by the plan (fpos_0 = dbtm(tm_1))."""
    out: dict[str, Any] = {}
    for v in task_plan.variables:
        if v.values is not None and len(v.values) == 1:
            out[v.name] = v.values[0]
    return out


def transforms(task_plan) -> dict[str, np.ndarray]:
    return {n: np.array(m, dtype=float) for n, m in task_plan.transforms}


def rename(c: Constraint, mapping: dict[str, str], source: str | None = None) -> Constraint:
    """The same constraint over other planning variables (a regrasp's new grasp/pose)."""

    def ren(x):
        if isinstance(x, PVar):
            return PVar(mapping.get(x.name, x.name))
        if isinstance(x, PStruct):
            return PStruct(x.name, tuple(ren(a) for a in x.args))
        return x

    t = ren(c.term)
    return Constraint(t, source or c.source, tuple(pvars(t)), c.kind)
