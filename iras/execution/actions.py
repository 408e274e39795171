"""The execution planner's view of a task plan: its actions with their planning variables.

The task plan (iras.planning.plan.TaskPlan) names its actions by term, e.g.
`pickup(block, grasp_2, pos_2)`; here each becomes an `ExecAction` that says which part it moves
and which planning variables stand for its grasp and poses. Actions the execution planner adds
(regrasp chains, re-sensing) are ExecActions too, with their values bound when posted.

What the data is:
  VarName = str        # a planning variable of the task plan ("grasp_2", "pos_2") or one the
                       # execution planner adds ("grasp_4", "pos_4"), as in Fig. 14(c)
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from iras.execution.steps import Call
from iras.logic.terms import deref
from iras.planning.plan import TaskPlan
from iras.planning.pterm import PStruct, PVar, text


@dataclass
class ExecAction:
    """One action to execute: its kind, the part, and the planning variables it uses."""

    id: str
    kind: str
    part: str
    grasp: str | None = None         # the grasp variable
    pos: str | None = None           # the pose the part is taken from / put at
    fpos: str | None = None          # fixture: the pose after clamping (FTm)
    holder: str | None = None        # assemble: the fixtured part
    fixture: str | None = None
    origin: str = "task plan"        # "task plan" | "regrasp" | "recovery"
    why: str = ""                    # narration: why the execution planner added it
    term: str = ""                   # the action term as text
    execution: tuple = ()            # its Template's primitives (steps.Call), by variable name
    does: str = ""                   # the planner's handler (HANDLERS, by the Template's effects)
    variables: dict = field(default_factory=dict)  # Template variable -> planning var / constant

    def describe(self, values: dict) -> str:
        def show(v: str | None) -> str:
            if v is None:
                return "_"
            val = values.get(v)
            return v if val is None or not isinstance(val, str) else f"{v}={val}"

        k, does = self.kind, self.does
        if does == "_do_sense":
            return f"{k}({self.part})"
        if does in ("_do_grasp", "_do_place"):
            return f"{k}({self.part}, {show(self.grasp)}, {self.pos})"
        if does == "_do_fix":
            return f"{k}({self.part}, {self.fixture}, {self.pos}, {self.fpos})"
        if does == "_do_unfix":
            return f"{k}({self.part}, {self.fixture})"
        if does == "_do_mate":
            return f"{k}({self.part}, {self.holder}, {show(self.grasp)})"
        return self.term or f"{k}({self.part})"


@dataclass
class ExecPlan:
    """The task plan as the execution planner keeps it: actions by id, variables, label sets."""

    actions: dict[str, ExecAction] = field(default_factory=dict)
    prior_to: list[tuple[str, str]] = field(default_factory=list)
    labels: dict[str, list[str]] = field(default_factory=dict)    # grasp variable -> names


# the kind of the variable each ExecAction field names (iras.dsl.argkinds)
ROLE_KINDS = {"part": "part", "grasp": "grasp", "pos": "pose", "fpos": "pose",
              "holder": "part", "fixture": "fixture"}


def roles(action, kinds: dict[str, str]) -> dict[str, str]:
    """The ExecAction field each of a rule-set action's variables fills, by what the variable
    is (its kind, iras.dsl.argkinds) and the fluent it fills, never by its name: the part is
    the one held (holding/3 in a precondition or a list), else the action term's part; the
    grasp the held one; a second part of the action term the holder; the poses of the part's
    fixtured/5 its placed and fixtured poses (the holder's fixtured pose: fpos; a holder that
    no fixtured/5 holds, the pose its mate_reachable/4 aims at), else the first pose of the
    action term. Return field -> Template variable name."""
    from iras.dsl.argkinds import positions

    names = {id(v): n for n, v in action.varnames.items()}
    term_vars = [names.get(id(deref(x))) for x in getattr(deref(action.action_term), "args", ())]
    term_vars = [n for n in term_vars if n is not None]

    def first(kind: str, among) -> str | None:
        return next((n for n in among if n and kinds.get(n) == kind), None)

    out: dict[str, str] = {}
    held = positions(action, ("holding", 3))
    part = next((h[0] for h in held if h[0]), None) or first("part", term_vars)
    grasp = next((h[1] for h in held if h[1]), None) or first("grasp", term_vars)
    if part:
        out["part"] = part
    if grasp:
        out["grasp"] = grasp
    holder = first("part", [n for n in term_vars if n != part])
    if holder:
        out["holder"] = holder
    fixture = first("fixture", term_vars) or first("fixture", list(kinds))
    if fixture:
        out["fixture"] = fixture
    fixed = positions(action, ("fixtured", 5))
    mine = [f for f in fixed if f[0] == part]
    if mine:
        out.update({k: v for k, v in (("pos", mine[0][3]), ("fpos", mine[0][4])) if v})
    else:
        pos = first("pose", term_vars)
        if pos:
            out["pos"] = pos
        theirs = [f for f in fixed if f[0] == holder and f[4]]
        aims = [k[1] for k in positions(action, ("mate_reachable", 4)) if k[1]]
        if theirs:
            out["fpos"] = theirs[0][4]
        elif holder and aims:   # a holder that is itself mated: the pose its mating aims at
            out["fpos"] = aims[0]
    return out


def _name(x) -> str | None:
    """The planning-variable name of a binding, or the constant's text."""
    if isinstance(x, PVar):
        return x.name
    if x is None:
        return None
    return x if isinstance(x, str) else text(x)


def calls_of(terms) -> tuple[Call, ...]:
    """Return the primitive Calls of an execution section (PTerms naming Template variables)."""
    out = []
    for t in terms:
        if isinstance(t, PStruct):
            out.append(Call(t.name, tuple(str(x) for x in t.args)))
        else:
            out.append(Call(str(t)))
    return tuple(out)


def from_task_plan(plan: TaskPlan, known: Callable[[str], str | bool | None] | None = None,
                   roles_of: Callable[[str], dict[str, str]] | None = None) -> ExecPlan:
    """Read the task plan's actions into ExecActions by their Template variables (the plan's
    bindings), each field filled by the variable `roles_of(name)` says plays it (default: the
    shipped rules' roles); the task plan itself is not changed."""
    out = ExecPlan()
    if roles_of is None:
        from iras.dsl.argkinds import predicate_kinds, variable_kinds
        from iras.dsl.loader import load_rules

        rs = load_rules(check=False)
        table = predicate_kinds(rs)

        def roles_of(name: str) -> dict[str, str]:
            act = next((x for x in rs.actions if x.name == name), None)
            return roles(act, variable_kinds(act, table=table)) if act is not None else {}
    for a in plan.actions:
        does = known(a.name) if known is not None else True
        if not does:
            raise ValueError(f"the execution planner does not know action '{a.name}' ({a.text})")
        if not a.bindings:
            raise ValueError(f"action {a.id} ({a.text}) carries no Template bindings: the task "
                             "plan was made by an older planner; plan it again")
        bound = dict(a.bindings)
        fields: dict[str, str | None] = {role: _name(bound.get(var))
                                         for role, var in roles_of(a.name).items()
                                         if var in bound}
        part = fields.pop("part", None)
        if part is None:
            raise ValueError(f"action {a.id} ({a.text}): no Template variable names the part "
                             "it acts on (a variable of kind part: the first argument of "
                             "holding/3, located/2, on_table/2 or fixtured/5)")
        out.actions[a.id] = ExecAction(a.id, a.name, part, term=a.text,
                                       execution=calls_of(a.execution),
                                       does=does if isinstance(does, str) else "",
                                       variables={n: _name(v) for n, v in bound.items()},
                                       **fields)
    out.prior_to = [tuple(p) for p in plan.prior_to]  # type: ignore[misc]
    for v in plan.variables:
        if v.values is not None:
            out.labels[v.name] = [_name(x) or "" for x in v.values]
    return out
