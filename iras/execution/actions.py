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

    def describe(self, values: dict) -> str:
        def show(v: str | None) -> str:
            if v is None:
                return "_"
            val = values.get(v)
            return v if val is None or not isinstance(val, str) else f"{v}={val}"

        k, does = self.kind, self.does or f"_do_{self.kind}"
        if does == "_do_locate":
            return f"{k}({self.part})"
        if does in ("_do_pickup", "_do_putdown"):
            return f"{k}({self.part}, {show(self.grasp)}, {self.pos})"
        if does == "_do_fixture":
            return f"{k}({self.part}, {self.fixture}, {self.pos}, {self.fpos})"
        if does == "_do_unfixture":
            return f"{k}({self.part}, {self.fixture})"
        return f"{k}({self.part}, {self.holder}, {show(self.grasp)})"


@dataclass
class ExecPlan:
    """The task plan as the execution planner keeps it: actions by id, variables, label sets."""

    actions: dict[str, ExecAction] = field(default_factory=dict)
    prior_to: list[tuple[str, str]] = field(default_factory=list)
    labels: dict[str, list[str]] = field(default_factory=dict)    # grasp variable -> names


# the ExecAction field a Template variable fills, by the variable names the rule files use
ROLES = {"Object": "part", "Inserted": "part", "Grasp": "grasp", "Pos": "pos", "FPos": "fpos",
         "Holder": "holder", "Fixture": "fixture"}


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


def from_task_plan(plan: TaskPlan, known: Callable[[str], str | bool | None] | None = None) -> ExecPlan:
    """Read the task plan's actions into ExecActions by their Template variables' names (the
    plan's bindings); the task plan itself is not changed."""
    out = ExecPlan()
    for a in plan.actions:
        does = known(a.name) if known is not None else True
        if not does:
            raise ValueError(f"the execution planner does not know action '{a.name}' ({a.text})")
        if not a.bindings:
            raise ValueError(f"action {a.id} ({a.text}) carries no Template bindings: the task "
                             "plan was made by an older planner; plan it again")
        fields: dict[str, str | None] = {}
        for var, value in a.bindings:
            role = ROLES.get(var)
            if role is not None and role not in fields:
                fields[role] = _name(value)
        part = fields.pop("part", None)
        if part is None:
            raise ValueError(f"action {a.id} ({a.text}): no Template variable names the part "
                             f"it acts on (one of {', '.join(k for k, r in ROLES.items() if r == 'part')})")
        out.actions[a.id] = ExecAction(a.id, a.name, part, term=a.text,
                                       execution=calls_of(a.execution),
                                       does=does if isinstance(does, str) else "", **fields)
    out.prior_to = [tuple(p) for p in plan.prior_to]  # type: ignore[misc]
    for v in plan.variables:
        if v.values is not None:
            out.labels[v.name] = [_name(x) or "" for x in v.values]
    return out
