"""Actions the execution planner adds, instantiated from the rule set's Templates (Sec. VIII, 3).

"If the object found cannot be reached with the grasp needed for the satisfaction of a
subsequent goal, generate a regrasping manipulation sequence. This would cause augmentation of
both constraint networks."

A regrasp putdown, a regrasp or recovery pickup, a re-sensing locate: each is found as the
action of the loaded rule set whose add list establishes the needed condition (e.g.
on_table(block, pos_4)) and whose preconditions require what holds (holding(block, grasp_4, _)),
by unification in the engine; its Rule's computations run there too. What comes back is the
action's name and term, its constraint terms (the kinematic and geometric lists of its goal/5
preconditions) over the planning variables given, and the label sets its member/2 constraints
give new variables. A stricter reachable written in rules/putdown.rules thus constrains the
regrasp putdowns as well. No action is named here.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from iras.execution.constraints import Constraint
from iras.logic.terms import Struct, Var, deref, list_to_python, mklist
from iras.logic.unify import rename
from iras.planning.plan import execution_terms
from iras.planning.pterm import PStruct, PVar, pvars, snapshot

MARK = "$planvar"         # an engine struct standing for a planning variable of the plan


def planvar(name: str) -> Struct:
    return Struct(MARK, (name,))


def _unmark(t):
    if isinstance(t, PStruct):
        if t.name == MARK and len(t.args) == 1:
            return PVar(str(t.args[0]))
        return PStruct(t.name, tuple(_unmark(a) for a in t.args))
    return t


@dataclass(frozen=True)
class Instance:
    """An added action as its Template gives it, over the plan's variables."""

    name: str
    term: object                                   # PTerm of the action term
    constraints: tuple[Constraint, ...]
    labels: dict[str, tuple[str, ...]] = field(default_factory=dict)  # var -> member/2 set
    execution: tuple = ()                          # the Template's primitives (PTerms)


@dataclass(frozen=True)
class Want:
    """What an added action must establish (`adds`) from what holds (`requires`)."""

    adds: Struct
    requires: tuple[Struct, ...] = ()


def _held(part: str, grasp_var: str) -> Struct:
    return Struct("holding", (part, planvar(grasp_var), Var()))


def picking(part: str, grasp_var: str, pos_var: str) -> Want:
    """An action that makes `part` held with grasp_var, taken from where it was located."""
    return Want(_held(part, grasp_var), (Struct("located", (part, planvar(pos_var))),))


def placing(part: str, grasp_var: str, pos_var: str) -> Want:
    """An action that sets `part`, held with grasp_var, on the table at pos_var."""
    return Want(Struct("on_table", (part, planvar(pos_var))), (_held(part, grasp_var),))


def sensing(part: str, pos_var: str) -> Want:
    """A sensory request that locates `part` (its pose becomes pos_var)."""
    return Want(Struct("located", (part, planvar(pos_var))))


class NoTemplate(Exception):
    """No action of the rule set establishes the condition from what holds."""


def instantiate(engine, adds: Struct, requires: tuple[Struct, ...] = (), source: str = "",
                max_inferences: int = 10**6) -> Instance:
    """Return the first action (in rule-file order) whose add list unifies with `adds`, whose
    preconditions unify with each of `requires`, and whose computations succeed."""
    rs = getattr(engine, "ruleset", None)
    if rs is None:
        raise NoTemplate("the engine has no rule set loaded")
    for a in rs.actions:
        inst = _try(engine, a, adds, requires, source, max_inferences)
        if inst is not None:
            return inst
    from iras.planning.pterm import text

    raise NoTemplate(f"no action of the rule set adds {text(snapshot(adds, lambda v: '_'))}"
                     " from the state the execution planner is in")


def bindings(engine, inst) -> dict:
    """The instance's values by the Template's variable names (the action term's), each with
    its kind (iras.dsl.argkinds): what the primitives of its execution section take."""
    from iras.dsl.argkinds import variable_kinds
    from iras.execution.steps import Value
    from iras.logic.foreign import python_from_term
    from iras.planning.pterm import to_engine

    action = next(a for a in engine.ruleset.actions if a.name == inst.name)
    kinds = variable_kinds(action, engine.ruleset)
    names = {id(v): n for n, v in action.varnames.items()}
    term = deref(action.action_term)
    out = {}
    for x, v in zip(term.args, inst.term.args, strict=True):
        name = names.get(id(deref(x)))
        if name is None or name not in kinds:
            continue
        value = python_from_term(to_engine(v, {}))
        out[name] = Value(kinds[name], np.asarray(value, dtype=float)
                          if isinstance(value, list) else value)
    return out


def _try(engine, a, adds, requires, source, max_inferences) -> Instance | None:
    m: dict = {}
    conds = [c for p in a.preconditions for c in p.conditions]
    bundle = rename(Struct("b", (mklist(list(a.add_list)), mklist(conds),
                                 mklist([c.goal for c in a.computations]),
                                 mklist([Struct("k", (mklist(list(p.kinematic)),
                                                      mklist(list(p.geometric))))
                                         for p in a.preconditions]),
                                 a.action_term)), m)
    add_l, cond_l, comp_l, pre_l, term = bundle.args
    goal: object = Struct("memberchk", (adds, add_l))
    for r in requires:
        goal = Struct(",", (goal, Struct("memberchk", (r, cond_l))))
    for c in list_to_python(comp_l) or []:
        goal = Struct(",", (goal, c))
    out = Var()
    goal = Struct(",", (goal, Struct("=", (out, Struct("r", (pre_l, term))))))
    sols = engine.query_terms(goal, {"Out": out}, max_inferences=max_inferences)
    try:
        sol = next(iter(sols), None)
    finally:
        close = getattr(sols, "close", None)
        if close:
            close()
    if sol is None:
        return None
    res = deref(sol["Out"])
    pre, term = res.args
    names: dict[int, str] = {}

    def name_of(v: Var) -> str:
        return names.setdefault(id(v), f"_{len(names)}")

    constraints: list[Constraint] = []
    labels: dict[str, tuple[str, ...]] = {}
    for k in list_to_python(pre) or []:
        kin, geo = (list_to_python(x) or [] for x in deref(k).args)
        for t, kind in [(t, "kinematic") for t in kin] + [(t, "geometric") for t in geo]:
            pt = _unmark(snapshot(t, name_of))
            if isinstance(pt, PStruct) and pt.name == "member" and len(pt.args) == 2 \
                    and isinstance(pt.args[0], PVar):
                labels[pt.args[0].name] = tuple(_items(pt.args[1]))
                continue
            vs = tuple(v for v in pvars(pt) if not v.startswith("_"))
            constraints.append(Constraint(pt, source or a.name, vs, kind))
    return Instance(a.name, _unmark(snapshot(term, name_of)), tuple(constraints), labels,
                    execution_terms(a))


def _items(t) -> list[str]:
    out = []
    while isinstance(t, PStruct) and t.name == "." and len(t.args) == 2:
        out.append(str(t.args[0]))
        t = t.args[1]
    return out
